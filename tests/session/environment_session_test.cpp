// The live session's lighting settings and edits: a scene without lights gets the automatic white
// environment (and renders), `none` leaves it dark, the environment keeps its light id when it
// is switched off, and a material edit that gives an object emission makes it a light that
// emits photons, with the irradiance of a Lambertian square emitter in closed form. Map files
// that cannot be read are bad input named as the user gave them; an image over a reader's pixel
// limit is refused from its header.
#include "image/image_io.h"
#include "scene/scene_environment.h"
#include "session/environment_setting.h"
#include "session/live_session.h"
#include "support/test_scenes.h"
#include "support/trace_fixture.h"
#include "trace/light_sampler.h"

#include <fstream>
#include <gtest/gtest.h>

namespace ls {
namespace {

// A 1 m x 1 m grey plate at y = 0 facing up ("plate", material "plate") and a camera looking
// down at it from 1 m (the plate fills the view); optionally a faint point light far above.
Scene plateScene(bool withLamp) {
    GltfBuilder b("plate");
    const int plate = b.addMaterial(MaterialDesc::lambert("plate", {0.5f, 0.5f, 0.5f}));
    b.addMeshNode("plate", mesh::quad({-0.5f, 0, 0.5f}, {1, 0, 0}, {0, 0, -1}), plate);
    b.addCameraNode({"camera"}, {0, 1, 0.01f}, {0, 0, 0});
    if (withLamp) {
        b.addPointLight("lamp", {0, 10, 0}, 0.01f);
    }
    return test::loadBuilt(b, "plate");
}

RenderSettings small() {
    RenderSettings settings = test::smallRenderSettings(16, 20000);
    return settings;
}

double imageSum(const Image& image) {
    double sum = 0;
    for (float v : image.data) {
        sum += v;
    }
    return sum;
}

void run(LiveSession& live, int passes) {
    for (int i = 0; i < passes; ++i) {
        live.trace();
        live.consume();
    }
}

TEST(SessionEnvironment, ASceneWithoutLightsGetsAWhiteEnvironmentByDefault) {
    ThreadPool pool(2);
    LiveSession live(plateScene(false), small(), std::nullopt, pool);
    ASSERT_EQ(live.scene().lights.size(), 1u);
    EXPECT_EQ(live.scene().lights[0].name, "Environment");
    run(live, 2);
    const Image image = live.renderer().image();
    // The plate (albedo 0.5) under 1 cd/m^2 from above shows about 0.5 cd/m^2; the camera sees
    // the plate in every pixel.
    const double mean = imageSum(image) / double(image.data.size()) * kLumensPerWatt;
    EXPECT_NEAR(mean, 0.5, 0.1);

    // Switched off, the light keeps its id and emits nothing: the image goes black.
    RenderSettings off = small();
    off.environment.kind = EnvironmentSetting::Kind::None;
    live.replace(LiveSession::buildPipeline(live.scene(), off, live.camera(), pool), off);
    ASSERT_EQ(live.scene().lights.size(), 1u);
    EXPECT_FALSE(live.scene().environment.enabled());
    run(live, 1);
    EXPECT_EQ(imageSum(live.renderer().image()), 0.0);
}

TEST(SessionEnvironment, NoneLeavesALightlessSceneDark) {
    ThreadPool pool(2);
    RenderSettings settings = small();
    settings.environment.kind = EnvironmentSetting::Kind::None;
    LiveSession live(plateScene(false), settings, std::nullopt, pool);
    EXPECT_TRUE(live.scene().lights.empty());
    run(live, 1);
    EXPECT_EQ(imageSum(live.renderer().image()), 0.0);
}

TEST(SessionEnvironment, ASceneWithALightGetsNoAutomaticEnvironment) {
    ThreadPool pool(2);
    LiveSession live(plateScene(true), small(), std::nullopt, pool);
    EXPECT_EQ(environmentLight(live.scene()), kNoId);
}

TEST(SessionEdits, EmissionGivenByAnEditEmitsPhotons) {
    constexpr float kNits = 20.0f;
    ThreadPool pool(2);
    RenderSettings settings = small();
    settings.photonsPerIteration = 200000;
    const Scene scene = plateScene(true);
    LiveSession live(scene, settings, std::nullopt, pool);
    // A disc probe 0.1 m over the plate's centre, gathering what comes up from below.
    const uint32_t probe = live.addTool(
        ProbeDefinition{DiscProbe{{0, 0.1f, 0}, {0, 1, 0}, 0.05f, DiscSide::Back}, Selection(), 8});
    MaterialEdit glow;
    glow.material = 0;
    glow.emission = Rgb{kNits, kNits, kNits};
    SceneEdits edits;
    edits.materials = {glow};
    const Scene edited = editedScene(live.scene(), edits);
    ASSERT_EQ(edited.lights.size(), 2u) << "the plate became a light";
    EXPECT_EQ(edited.lights[1].type, LightType::Emissive);
    EXPECT_EQ(edited.lights[1].name, "plate");
    EXPECT_EQ(edited.objects[0].light, 1u);
    EXPECT_EQ(editedScene(edited, edits).lights.size(), 2u) << "editing again adds no light";
    live.replace(LiveSession::buildPipeline(edited, settings, live.camera(), pool), settings);
    // Power pi L A / 683 (one side, A = 1 m^2).
    const LightSampler sampler(live.scene());
    EXPECT_NEAR(sampler.lightPower(1).y / (kPi * kNits / kLumensPerWatt), 1.0, 1e-5);
    run(live, 8);
    // Irradiance over the centre of a square of half side b at height h, X = b / h:
    // E = 4 L X / sqrt(1 + X^2) atan(X / sqrt(1 + X^2)); the disc catches about 12,000 photons.
    const double x = 0.5 / 0.1, s = x / std::sqrt(1 + x * x);
    const double expected = 4 * kNits / kLumensPerWatt * s * std::atan(s);
    EXPECT_NEAR(live.probe(probe)->irradiance().y / expected, 1.0, 0.03);
}

TEST(SessionEnvironment, UnreadableMapsAreBadInputNamedAsGiven) {
    const std::string junk = test::tempPath("junk.exr");
    std::ofstream(junk) << "not an image";
    EnvironmentSetting setting;
    setting.kind = EnvironmentSetting::Kind::File;
    setting.file = junk;
    setting.fileName = "uploads/sky.exr";
    Scene scene = plateScene(false);
    try {
        applyEnvironment(scene, setting);
        ADD_FAILURE() << "a junk map was accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_STREQ(e.what(), "environment map uploads/sky.exr cannot be read (missing, "
                               "damaged or not .hdr/.exr)");
    }
    setting.file = test::tempPath("missing.exr");
    EXPECT_THROW(applyEnvironment(scene, setting), std::invalid_argument);
}

TEST(ImageRead, MoreThanTheAllowedPixelsIsRefusedFromTheHeader) {
    const std::string path = test::tempPath("eight_by_four.exr");
    writeImage(path, Image(8, 4), ToneMap{});
    EXPECT_EQ(readImage(path, 32).width, 8);
    EXPECT_THROW(readImage(path, 31), ImageTooLarge);
}

} // namespace
} // namespace ls
