// `--environment` on the command line, round trip through real renders: a scene without lights
// gets the automatic white environment with a note, `none` leaves it black, a colour and an EXR
// map (with strength and rotation) show in every pixel that looks past the scene, and bad values
// give one clear error.
#include "cli/cli_process.h"
#include "core/units.h"
#include "image/image_io.h"
#include "support/test_scenes.h"

#include <gtest/gtest.h>

namespace ls {
namespace {

using test::CommandResult;
using test::lightscope;
using test::tempDir;

// A speck of geometry far off to the side and a narrow camera at the origin looking along -Z:
// every pixel sees the environment.
std::string sceneWithoutLights() {
    GltfBuilder b("no lights");
    const int grey = b.addMaterial(MaterialDesc::lambert("grey", {0.5f, 0.5f, 0.5f}));
    b.addMeshNode("speck", mesh::quad({10, 10, 10}, {0.01f, 0, 0}, {0, 0.01f, 0}), grey);
    b.addCameraNode({"camera", 0.2f}, {0, 0, 0}, {0, 0, -1});
    return test::writeTemp(b, "no-lights.glb").string();
}

// Renders `arguments` on the scene to an EXR and returns the centre pixel in cd/m^2.
Rgb centrePixel(const std::string& arguments, CommandResult& run) {
    const std::string exr = (tempDir() / "environment.exr").string();
    std::filesystem::remove(exr);
    run = lightscope("render " + sceneWithoutLights() + " -W 8 -H 8 -n 1 -p 2000 -j 1 -o " + exr +
                     " " + arguments);
    if (run.status != 0) {
        return {-1, -1, -1};
    }
    return readImage(exr).at(4, 4) * kLumensPerWatt;
}

TEST(EnvironmentCli, ASceneWithoutLightsIsLitByDefaultWithANote) {
    CommandResult run;
    const Rgb pixel = centrePixel("", run);
    ASSERT_EQ(run.status, 0) << run.output;
    EXPECT_NE(run.output.find("uniform white environment"), std::string::npos) << run.output;
    EXPECT_NEAR(pixel.x, 1.0f, 1e-4f);
    EXPECT_NEAR(pixel.z, 1.0f, 1e-4f);
    const Rgb none = centrePixel("--environment none", run);
    ASSERT_EQ(run.status, 0) << run.output;
    EXPECT_EQ(run.output.find("uniform white environment"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("black"), std::string::npos) << run.output;
    EXPECT_EQ(none.y, 0.0f);
}

TEST(EnvironmentCli, ColourAndStrengthAreCandelasPerSquareMetre) {
    CommandResult run;
    const Rgb pixel = centrePixel("--environment 0.5,1,2 --environment-strength 3", run);
    ASSERT_EQ(run.status, 0) << run.output;
    EXPECT_NEAR(pixel.x, 1.5f, 1e-4f);
    EXPECT_NEAR(pixel.y, 3.0f, 1e-4f);
    EXPECT_NEAR(pixel.z, 6.0f, 1e-4f);
    EXPECT_NEAR(centrePixel("--environment 0.25", run).y, 0.25f, 1e-5f) << run.output;
}

TEST(EnvironmentCli, AnExrMapShowsWhereTheCameraLooksAndTurns) {
    // Left half red, right half blue: -Z is a quarter across the map (the red half); turned by
    // 180 degrees the camera sees the blue half.
    Image map(2, 1);
    map.data = {4, 0, 0, 0, 0, 2};
    const std::string file = (tempDir() / "halves.exr").string();
    writeImage(file, map, {});
    CommandResult run;
    const Rgb red = centrePixel("--environment " + file, run);
    ASSERT_EQ(run.status, 0) << run.output;
    EXPECT_NEAR(red.x, 4.0f, 1e-4f);
    EXPECT_EQ(red.z, 0.0f);
    const Rgb blue = centrePixel("--environment " + file + " --environment-rotation 180", run);
    ASSERT_EQ(run.status, 0) << run.output;
    EXPECT_EQ(blue.x, 0.0f);
    EXPECT_NEAR(blue.z, 2.0f, 1e-4f);
}

TEST(EnvironmentCli, BadValuesGiveOneClearError) {
    CommandResult run;
    centrePixel("--environment 1,2", run);
    EXPECT_EQ(run.status, 1);
    EXPECT_NE(run.output.find("--environment"), std::string::npos) << run.output;
    centrePixel("--environment /nonexistent/sky.hdr", run);
    EXPECT_EQ(run.status, 1);
    EXPECT_NE(run.output.find("/nonexistent/sky.hdr"), std::string::npos) << run.output;
    centrePixel("--environment sky.png", run);
    EXPECT_EQ(run.status, 1);
    EXPECT_NE(run.output.find(".hdr or .exr"), std::string::npos) << run.output;
    centrePixel("--environment-strength -1", run);
    EXPECT_NE(run.status, 0);
}

} // namespace
} // namespace ls
