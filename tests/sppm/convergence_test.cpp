// Convergence of the demo scene: the RMS error against a long reference run (another seed) falls
// as iterations grow.
#include "scene/demo_scenes.h"
#include "sppm/render_job.h"
#include "support/trace_fixture.h"

#include <gtest/gtest.h>

namespace ls {
namespace {

double rmsError(const Image& a, const Image& b) {
    double s = 0;
    for (size_t i = 0; i < a.data.size(); ++i) {
        const double d = double(a.data[i]) - double(b.data[i]);
        s += d * d;
    }
    return std::sqrt(s / double(a.data.size()));
}

TEST(SppmConvergence, ErrorAgainstALongRunFallsWithIterations) {
    const Scene scene = test::loadBuilt(makeCornellBox(CornellLight::Area, 32, 16), "cornell");
    ThreadPool pool(2);
    RenderJob reference(scene, test::smallRenderSettings(32, 25000, 1), pool);
    for (int i = 0; i < 512; ++i) {
        reference.iterate();
    }
    const Image ref = reference.image();

    RenderJob run(scene, test::smallRenderSettings(32, 25000, 2), pool);
    std::vector<double> errors;
    for (int i = 1; i <= 64; ++i) {
        run.iterate();
        if (i == 4 || i == 16 || i == 64) {
            errors.push_back(rmsError(run.image(), ref));
        }
    }
    EXPECT_LT(errors[1], errors[0]);
    EXPECT_LT(errors[2], errors[1]);
    EXPECT_LT(errors[2], 0.6 * errors[0]) << errors[0] << " " << errors[1] << " " << errors[2];
}

} // namespace
} // namespace ls
