// The environment in the SPPM image: camera paths that miss the scene show the environment
// exactly, and a white Lambertian ball under a uniform environment disappears into it (white
// furnace: the ball reflects exactly the radiance L it receives, so every pixel shows L).
#include "core/units.h"
#include "scene/scene_environment.h"
#include "sppm/render_job.h"
#include "support/trace_fixture.h"

#include <gtest/gtest.h>

namespace ls {
namespace {

TEST(EnvironmentRender, WhiteBallDisappearsInAUniformEnvironment) {
    constexpr float kNits = 3.0f;
    GltfBuilder b("white ball");
    const int white = b.addMaterial(MaterialDesc::lambert("white", {1, 1, 1}));
    b.addMeshNode("ball", mesh::uvSphere(1.0f, 96, 48), white);
    b.addCameraNode({"camera"}, {0, 0, 4}, {0, 0, 0});
    Scene scene = test::loadBuilt(b, "white ball");
    Environment environment;
    environment.map = constantEnvironmentMap({kNits, kNits, kNits});
    setEnvironment(scene, environment);
    ThreadPool pool(2);
    RenderSettings settings = test::smallRenderSettings(32, 200000);
    settings.trace.maxDepth = 64;
    // A wide gather disc: on a sphere the disc of chord radius r has area pi r^2 exactly, so it
    // adds no bias and keeps the noise down (about 1 % per pixel).
    settings.sppm.initialRadius = 0.1f;
    RenderJob job(scene, settings, pool);
    for (int i = 0; i < 8; ++i) {
        job.iterate();
    }
    const Image image = job.image();
    const double expected = kNits / kLumensPerWatt;
    // The ball (radius 1 at 4 m, yfov 40 degrees) covers a disc of about 10 pixels' radius
    // around the centre. Its inner 6 pixels' radius, away from the silhouette where the gather
    // disc reaches over the edge:
    double ball = 0;
    int n = 0;
    for (int y = 0; y < 32; ++y) {
        for (int x = 0; x < 32; ++x) {
            const float dx = float(x) + 0.5f - 16, dy = float(y) + 0.5f - 16;
            const Rgb pixel = image.at(x, y);
            if (dx * dx + dy * dy < 36) {
                ball += luminance(pixel), ++n;
            } else if (dx * dx + dy * dy > 196) {
                // Beyond the ball: the camera sees the environment itself, exactly.
                EXPECT_NEAR(pixel.y / expected, 1.0, 1e-5) << x << " " << y;
            }
        }
    }
    EXPECT_NEAR(ball / n / expected, 1.0, 0.03);
}

TEST(EnvironmentRender, MissesShowTheMapTexelTheyLookAt) {
    // Left half of the map red, right half blue; the camera looks along -Z (u = 1/4, red) and,
    // with the map turned by 180 degrees, at the blue half.
    auto map = std::make_shared<EnvironmentMap>();
    map->width = 2, map->height = 1;
    map->radiance = {{4, 0, 0}, {0, 0, 2}};
    GltfBuilder b("tiny");
    const int grey = b.addMaterial(MaterialDesc::lambert("grey", {0.5f, 0.5f, 0.5f}));
    b.addMeshNode("speck", mesh::quad({10, 10, 10}, {0.01f, 0, 0}, {0, 0.01f, 0}), grey);
    b.addCameraNode({"camera", 0.2f}, {0, 0, 0}, {0, 0, -1});
    for (const float turn : {0.0f, kPi}) {
        Scene scene = test::loadBuilt(b, "tiny");
        Environment environment;
        environment.map = map;
        environment.rotation = turn;
        environment.strength = 2;
        setEnvironment(scene, environment);
        ThreadPool pool(1);
        RenderJob job(scene, test::smallRenderSettings(8, 1000), pool);
        job.iterate();
        const Rgb expected = (turn == 0 ? Rgb{8, 0, 0} : Rgb{0, 0, 4}) / kLumensPerWatt;
        for (int y = 0; y < 8; ++y) {
            for (int x = 0; x < 8; ++x) {
                const Rgb pixel = job.image().at(x, y);
                EXPECT_FLOAT_EQ(pixel.x, expected.x) << x << " " << y;
                EXPECT_FLOAT_EQ(pixel.z, expected.z) << x << " " << y;
            }
        }
    }
}

} // namespace
} // namespace ls
