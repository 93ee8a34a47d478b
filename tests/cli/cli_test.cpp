// The `lightscope` command as a user runs it: a real process, real files. Renders write images
// whose metadata and pixels make sense; bad input gives one clear error and a failing status.
#include "cli/cli_process.h"
#include "image/image_io.h"
#include "scene/gltf_loader.h"

#include <cmath>
#include <gtest/gtest.h>

namespace ls {
namespace {

using test::CommandResult;
using test::lightscope;
using test::readText;
using test::tempDir;

TEST(Cli, RendersTheDemoToExrAndPngAndReportsThroughput) {
    const auto dir = tempDir();
    const std::string exr = (dir / "demo.exr").string(), png = (dir / "demo.png").string();
    const CommandResult run =
        lightscope("render demo -W 32 -H 32 -n 3 -p 20000 -j 2 -o " + exr + " -o " + png);
    ASSERT_EQ(run.status, 0) << run.output;
    EXPECT_NE(run.output.find("photons/s"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("segments/s"), std::string::npos) << run.output;
    const Image image = readImage(exr);
    ASSERT_EQ(image.width, 32);
    double sum = 0;
    for (float v : image.data) {
        ASSERT_TRUE(std::isfinite(v));
        ASSERT_GE(v, 0.0f);
        sum += v;
    }
    EXPECT_GT(sum, 0.0) << "the demo is lit";
    EXPECT_EQ(readImage(png).width, 32);
}

TEST(Cli, HelpNamesUnitsAndDefaults) {
    const CommandResult run = lightscope("render --help");
    ASSERT_EQ(run.status, 0);
    for (const char* text : {"pixels", "seconds", "metres", "EV", "W/(m^2 sr)", "512", "200000"}) {
        EXPECT_NE(run.output.find(text), std::string::npos) << "missing '" << text << "'";
    }
}

TEST(Cli, BadSceneFileGivesOneClearErrorAndFails) {
    const auto bad = tempDir() / "broken.gltf";
    std::ofstream(bad) << "{ \"asset\": {\"version\": \"2.0\"}, \"meshes\": [ ";
    const CommandResult run =
        lightscope("render " + bad.string() + " -o " + (tempDir() / "x.png").string());
    EXPECT_EQ(run.status, 1);
    EXPECT_NE(run.output.find("broken.gltf"), std::string::npos) << run.output;
    const CommandResult missing = lightscope("render /nonexistent/scene.glb");
    EXPECT_EQ(missing.status, 1);
    EXPECT_NE(missing.output.find("/nonexistent/scene.glb"), std::string::npos) << missing.output;
}

TEST(Cli, BadOptionValuesAreRefused) {
    EXPECT_NE(lightscope("render demo --width 0").status, 0);
    const CommandResult exposure = lightscope(
        "render demo -W 8 -H 8 -n 1 -p 100 --exposure bright -o " + (tempDir() / "e.png").string());
    EXPECT_EQ(exposure.status, 1);
    EXPECT_NE(exposure.output.find("--exposure"), std::string::npos) << exposure.output;
}

TEST(Cli, DevicesPicksTheTracerAndSaysWhichOneRuns) {
    const std::string render =
        "render demo -W 16 -H 16 -n 1 -p 2000 -j 1 -o " + (tempDir() / "d.png").string();
    const CommandResult cpu = lightscope(render + " --devices cpu");
    ASSERT_EQ(cpu.status, 0) << cpu.output;
    EXPECT_EQ(cpu.output.find("OpenCL"), std::string::npos) << cpu.output;
    // No machine has OpenCL device 200: OpenCL is asked for and cannot run, so Embree traces
    // and the log says why; the same for the probe command.
    const std::string probe =
        "probe demo --sphere 0,0.5,0,0.1 -p 2000 -j 1 -o " + (tempDir() / "p").string();
    for (const std::string& command : {render, probe}) {
        const CommandResult fallback = lightscope(command + " --devices opencl:200");
        ASSERT_EQ(fallback.status, 0) << fallback.output;
        EXPECT_NE(fallback.output.find("OpenCL backend unavailable, tracing on Embree: "),
                  std::string::npos)
            << fallback.output;
    }
    const CommandResult bad = lightscope(render + " --devices tpu");
    EXPECT_NE(bad.status, 0);
    EXPECT_NE(bad.output.find("opencl:"), std::string::npos) << bad.output;
}

TEST(Cli, ProbeInTheCausticNamesTheGlassSphereAndWritesItsFiles) {
    const auto prefix = (tempDir() / "caustic").string();
    const CommandResult run = lightscope(
        "probe demo --sphere 0.53,0.03,0.40,0.05 --photons 1000000 --resolution 32 -o " + prefix);
    ASSERT_EQ(run.status, 0) << run.output;
    EXPECT_NE(run.output.find("lx"), std::string::npos) << "irradiance in lux";
    EXPECT_NE(run.output.find("area_light → glass_sphere (T) → glass_sphere (T) → probe"),
              std::string::npos)
        << run.output;
    const Image cross = readImage(prefix + "-cubemap.exr");
    EXPECT_EQ(cross.width, 4 * 32);
    EXPECT_EQ(cross.height, 3 * 32);
    const std::string text = readText(prefix + "-paths.json");
    EXPECT_NE(text.find("\"light_name\": \"area_light\""), std::string::npos)
        << text.substr(0, 400);
    // The plot (default geodesic level 4) and the arrows are glTF the engine's own loader reads.
    const Scene plot = loadGltfFile(prefix + "-plot.glb");
    EXPECT_EQ(plot.triangleCount(), 20u * 256u);
    const Scene arrows = loadGltfFile(prefix + "-paths.glb");
    EXPECT_GE(arrows.objects.size(), 3u) << "at least the caustic path's three segments";
}

TEST(Cli, ProbeRefusesBadShapesAndExpressions) {
    const CommandResult noShape = lightscope("probe demo");
    EXPECT_EQ(noShape.status, 1);
    EXPECT_NE(noShape.output.find("--sphere"), std::string::npos) << noShape.output;
    const CommandResult badNumber = lightscope("probe demo --sphere 0,1,nan,0.1");
    EXPECT_EQ(badNumber.status, 1);
    EXPECT_NE(badNumber.output.find("not a finite number"), std::string::npos) << badNumber.output;
    const CommandResult badRadius = lightscope("probe demo --sphere 0,1,0,-2");
    EXPECT_EQ(badRadius.status, 1);
    EXPECT_NE(badRadius.output.find("radius"), std::string::npos) << badRadius.output;
    const CommandResult badLpe = lightscope("probe demo --sphere 0,1,0,0.1 --lpe 'L (S D'");
    EXPECT_EQ(badLpe.status, 1);
    EXPECT_NE(badLpe.output.find("position"), std::string::npos) << badLpe.output;
}

TEST(Cli, FalseColourWritesTheImageAndALegendInLux) {
    const auto out = (tempDir() / "fc.png").string();
    const CommandResult run =
        lightscope("falsecolor demo -W 32 -H 32 -n 2 -p 20000 --bands 4 --map "
                   "heated-body -o " +
                   out);
    ASSERT_EQ(run.status, 0) << run.output;
    EXPECT_NE(run.output.find("illuminance lx"), std::string::npos) << run.output;
    EXPECT_EQ(readImage(out).width, 32);
    EXPECT_EQ(readImage((tempDir() / "fc-legend.png").string()).width, 512);
    const std::string text = readText(tempDir() / "fc-legend.json");
    EXPECT_NE(text.find("\"unit\": \"lx\""), std::string::npos) << text;
    EXPECT_NE(text.find("heated-body"), std::string::npos) << text;
    const CommandResult bad = lightscope("falsecolor demo -W 8 -H 8 -n 1 --map jet -o " + out);
    EXPECT_EQ(bad.status, 1);
    EXPECT_NE(bad.output.find("viridis"), std::string::npos)
        << "lists the valid maps: " << bad.output;
}

TEST(Cli, DemoSceneWritesAGltfThatRendersToo) {
    const auto glb = tempDir() / "cornell.glb";
    ASSERT_EQ(lightscope("demo-scene --light point -o " + glb.string()).status, 0);
    const CommandResult run =
        lightscope("render " + glb.string() + " -W 16 -H 16 -n 1 -p 5000 -o " +
                   (tempDir() / "p.exr").string());
    EXPECT_EQ(run.status, 0) << run.output;
}

} // namespace
} // namespace ls
