// Reproducibility: the same seed gives the same photon paths and the same SPPM image bit for bit,
// for the same thread count and (by construction, since every photon and pixel owns its random
// stream) for different thread counts too. A different seed gives a different image.
#include "scene/demo_scenes.h"
#include "sppm/render_job.h"
#include "support/trace_fixture.h"

#include <cstring>
#include <gtest/gtest.h>

namespace ls {
namespace {

Image renderDemo(const Scene& scene, unsigned threads, uint64_t seed) {
    ThreadPool pool(threads);
    const RenderSettings settings = test::smallRenderSettings(48, 20000, seed);
    RenderJob job(scene, settings, pool);
    for (int i = 0; i < 4; ++i) {
        job.iterate();
    }
    return job.image();
}

bool bitIdentical(const Image& a, const Image& b) {
    return a.data.size() == b.data.size() &&
           std::memcmp(a.data.data(), b.data.data(), a.data.size() * sizeof(float)) == 0;
}

TEST(Determinism, SameSeedSameImageBitForBit) {
    const Scene scene = test::loadBuilt(makeCornellBox(CornellLight::Area, 32, 16), "cornell");
    const Image a = renderDemo(scene, 2, 7);
    const Image b = renderDemo(scene, 2, 7);
    EXPECT_TRUE(bitIdentical(a, b));
    EXPECT_TRUE(bitIdentical(a, renderDemo(scene, 1, 7))) << "thread count changed the image";
    EXPECT_FALSE(bitIdentical(a, renderDemo(scene, 2, 8))) << "the seed had no effect";
}

TEST(Determinism, SameSeedSamePhotonPaths) {
    const Scene scene = test::loadBuilt(makeCornellBox(CornellLight::Area, 32, 16), "cornell");
    test::TracedScene one(scene, 1), two(scene, 2);
    SegmentBatch a, b;
    one.tracer.trace(3, 10000, a);
    two.tracer.trace(3, 10000, b);
    ASSERT_EQ(a.blocks.size(), b.blocks.size());
    for (size_t i = 0; i < a.blocks.size(); ++i) {
        const auto& va = a.blocks[i].vertices;
        const auto& vb = b.blocks[i].vertices;
        ASSERT_EQ(va.size(), vb.size());
        for (size_t k = 0; k < va.size(); ++k) {
            ASSERT_EQ(std::memcmp(&va[k].position, &vb[k].position, sizeof(Vec3)), 0);
            ASSERT_EQ(std::memcmp(&va[k].flux, &vb[k].flux, sizeof(Vec3)), 0);
            ASSERT_EQ(va[k].history, vb[k].history);
            ASSERT_EQ(va[k].object, vb[k].object);
        }
    }
}

} // namespace
} // namespace ls
