// Views and exposure on the command line, as a user runs them (real processes, real files): the
// default view of a scene without a camera (direction and elevation, and a flat floor seen from
// above, not edge-on), scene cameras by name (orthographic ones included, their aspect ratio
// sizing the image), a --look-from view that reproduces a scene camera, automatic exposure's
// stated rule and --exposure 0's photometric meaning, and the false-colour legend beside the image.
#include "cli/cli_process.h"
#include "core/units.h"
#include "falsecolour/legend_image.h"
#include "image/image_io.h"
#include "scene/gltf_builder.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace ls {
namespace {

using test::CommandResult;
using test::lightscope;
using test::tempDir;

constexpr float kAlbedo = 0.8f;
constexpr float kSunLux = 1000.0f;

// A white 2 x 2 m floor at y = 0 under a 1000 lx sun from straight above; no camera. With
// `plan`, an orthographic camera 2 m above the centre looking down, 1 m x 0.5 m (xmag 0.5,
// ymag 0.25: aspect ratio 2).
std::string floorScene(const std::string& name, bool plan) {
    GltfBuilder b("floor");
    const int white = b.addMaterial(MaterialDesc::lambert("white", {kAlbedo, kAlbedo, kAlbedo}));
    b.addMeshNode("floor", mesh::quad({-1, 0, 1}, {2, 0, 0}, {0, 0, -2}), white);
    b.addDirectionalLight("sun", {0, -1, 0}, kSunLux);
    nlohmann::json gltf = nlohmann::json::parse(b.toGltfJson());
    if (plan) {
        gltf["cameras"] = {
            {{"name", "plan"},
             {"type", "orthographic"},
             {"orthographic", {{"xmag", 0.5}, {"ymag", 0.25}, {"znear", 0.01}, {"zfar", 10}}}}};
        gltf["nodes"].push_back({{"name", "plan"},
                                 {"camera", 0},
                                 {"translation", {0, 2, 0}},
                                 {"rotation", {-std::sqrt(0.5), 0, 0, std::sqrt(0.5)}}});
        gltf["scenes"][0]["nodes"].push_back(gltf["nodes"].size() - 1);
    }
    const std::string path = (tempDir() / name).string();
    std::FILE* out = std::fopen(path.c_str(), "w");
    const std::string text = gltf.dump();
    std::fwrite(text.data(), 1, text.size(), out);
    std::fclose(out);
    return path;
}

// The three numbers after `key` in the output's "view:" line, e.g. "looking along (".
Vec3 numbersAfter(const std::string& output, const std::string& key) {
    const auto at = output.find(key, output.find("view: "));
    Vec3 v{NAN, NAN, NAN};
    if (at != std::string::npos) {
        std::sscanf(output.c_str() + at + key.size(), "%f, %f, %f", &v.x, &v.y, &v.z);
    }
    return v;
}

double luminanceSum(const Image& image) {
    double sum = 0;
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            sum += luminance(image.at(x, y));
        }
    }
    return sum;
}

TEST(ViewCli, ASceneWithoutACameraIsSeenFromTheFrontRaised30Degrees) {
    const std::string scene = floorScene("floor.gltf", false);
    const std::string exr = (tempDir() / "default-view.exr").string();
    const CommandResult run =
        lightscope("render " + scene + " -W 32 -H 32 -n 2 -p 20000 -j 2 -o " + exr);
    ASSERT_EQ(run.status, 0) << run.output;
    EXPECT_NE(run.output.find("the scene has no camera: default view"), std::string::npos)
        << run.output;
    // Looking at the centre of the bounds from +Z, 30 degrees above the horizon.
    const Vec3 forward = numbersAfter(run.output, "looking along (");
    EXPECT_NEAR(forward.x, 0.0f, 1e-3f) << run.output;
    EXPECT_NEAR(forward.y, -std::sin(30.0f * kPi / 180.0f), 1e-3f) << run.output;
    EXPECT_NEAR(forward.z, -std::cos(30.0f * kPi / 180.0f), 1e-3f) << run.output;
    EXPECT_NE(run.output.find("30.0 degrees below the horizon"), std::string::npos);
    // Far enough that the bounding sphere (radius sqrt 2 m) fits the 40-degree view.
    const Vec3 position = numbersAfter(run.output, "at (");
    const float distance = std::sqrt(2.0f) / std::sin(20.0f * kPi / 180.0f);
    EXPECT_NEAR(length(position), distance, 0.01f * distance) << run.output;
    EXPECT_NEAR(dot(normalize(position), forward), -1.0f, 1e-3f) << "it looks at the centre";
    // The flat floor is seen from above: a good part of the image, not an edge-on line.
    const Image image = readImage(exr);
    int lit = 0;
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            lit += luminance(image.at(x, y)) > 0 ? 1 : 0;
        }
    }
    EXPECT_GT(lit, image.width * image.height / 10) << lit << " floor pixels";
}

TEST(ViewCli, AnOrthographicCameraIsRenderedAtItsAspectRatio) {
    const std::string scene = floorScene("plan.gltf", true);
    const std::string exr = (tempDir() / "plan.exr").string();
    const CommandResult run =
        lightscope("render " + scene + " --camera plan -W 32 -n 4 -p 50000 -j 2 -o " + exr);
    ASSERT_EQ(run.status, 0) << run.output;
    EXPECT_NE(run.output.find("scene camera 0 'plan'"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("orthographic, 0.5 m high"), std::string::npos) << run.output;
    const Image image = readImage(exr);
    EXPECT_EQ(image.width, 32);
    EXPECT_EQ(image.height, 16) << "xmag / ymag = 2 sets the height from -W";
    // Every pixel sees the lit floor (the view, 1 m x 0.5 m, lies inside it), whose luminance
    // under E lx is rho E / pi cd/m^2; the mean over the pixels within 10 % (photon noise).
    for (float v : image.data) {
        ASSERT_GT(v, 0.0f) << "a pixel missed the floor";
    }
    const double mean = kLumensPerWatt * luminanceSum(image) / (image.width * image.height);
    const double expected = kAlbedo * kSunLux / kPi;
    EXPECT_NEAR(mean, expected, 0.1 * expected);

    const CommandResult missing =
        lightscope("render " + scene + " --camera nosuch -W 8 -n 1 -p 100 -o " + exr);
    EXPECT_EQ(missing.status, 1);
    EXPECT_NE(missing.output.find("--camera: the scene has no camera 'nosuch'"), std::string::npos)
        << missing.output;
    EXPECT_NE(missing.output.find("0 'plan'"), std::string::npos) << "names the cameras there are";
}

TEST(ViewCli, ALookFromViewReproducesTheSceneCamera) {
    // The demo's camera: at (0, 1, 3.8) looking at (0, 1, 0), 40 degrees.
    const std::string a = (tempDir() / "camera.exr").string();
    const std::string b = (tempDir() / "look.exr").string();
    const std::string common = "render demo -W 24 -H 24 -n 2 -p 20000 -j 2 -o ";
    const CommandResult camera = lightscope(common + a);
    ASSERT_EQ(camera.status, 0) << camera.output;
    EXPECT_NE(camera.output.find("the scene's first camera"), std::string::npos) << camera.output;
    const CommandResult look =
        lightscope(common + b + " --look-from 0,1,3.8 --look-at 0,1,0 --fov 40");
    ASSERT_EQ(look.status, 0) << look.output;
    EXPECT_NE(look.output.find("view from 0,1,3.8 looking at 0,1,0"), std::string::npos);
    const double sa = luminanceSum(readImage(a)), sb = luminanceSum(readImage(b));
    EXPECT_NEAR(sb, sa, 1e-3 * sa) << "the same view (only the near distance differs)";

    const std::string tiny = "render demo -W 8 -H 8 -n 1 -p 100 -o " + b;
    EXPECT_NE(lightscope(tiny + " --look-from 0,1,3.8").status, 0) << "needs --look-at";
    const CommandResult same = lightscope(tiny + " --look-from 1,1,1 --look-at 1,1,1");
    EXPECT_EQ(same.status, 1);
    EXPECT_NE(same.output.find("must differ"), std::string::npos) << same.output;
    const CommandResult up = lightscope(tiny + " --look-from 0,2,0 --look-at 0,0,0");
    EXPECT_EQ(up.status, 1) << "up (0, 1, 0) lies along the view";
    EXPECT_NE(up.output.find("--up"), std::string::npos) << up.output;
    EXPECT_NE(lightscope(tiny + " --camera 0 --look-from 0,1,3 --look-at 0,1,0").status, 0);
}

float srgb(float linear) {
    linear = std::clamp(linear, 0.0f, 1.0f);
    return linear <= 0.0031308f ? 12.92f * linear : 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
}

TEST(ViewCli, AutomaticExposureMapsThe99thPercentileTo90PercentWhite) {
    const std::string exr = (tempDir() / "auto.exr").string();
    const std::string png = (tempDir() / "auto.png").string();
    const CommandResult run =
        lightscope("render demo -W 24 -H 24 -n 2 -p 20000 -j 2 -o " + exr + " -o " + png);
    ASSERT_EQ(run.status, 0) << run.output;
    const auto at = run.output.find("exposure ", run.output.find("wrote " + png));
    float ev = NAN;
    ASSERT_EQ(std::sscanf(run.output.c_str() + at, "exposure %f EV, auto", &ev), 1) << run.output;
    const Image image = readImage(exr);
    std::vector<float> nits;
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            nits.push_back(kLumensPerWatt * luminance(image.at(x, y)));
        }
    }
    const size_t k = size_t(0.99 * double(nits.size()));
    std::nth_element(nits.begin(), nits.begin() + std::ptrdiff_t(k), nits.end());
    EXPECT_NEAR(ev, std::log2(0.9f / nits[k]), 0.006) << "printed with two decimals";

    // --exposure 0: 1 cd/m^2 is white, each channel sRGB-encoded from 683 x its radiance.
    const CommandResult fixed =
        lightscope("render demo -W 24 -H 24 -n 2 -p 20000 -j 2 -e 0 -o " + exr + " -o " + png);
    ASSERT_EQ(fixed.status, 0) << fixed.output;
    EXPECT_NE(fixed.output.find("exposure +0.00 EV)"), std::string::npos) << fixed.output;
    const Image linear = readImage(exr), display = readImage(png);
    ASSERT_EQ(display.data.size(), linear.data.size());
    for (size_t i = 0; i < linear.data.size(); ++i) {
        ASSERT_NEAR(display.data[i], srgb(kLumensPerWatt * linear.data[i]), 0.6f / 255.0f) << i;
    }
}

TEST(ViewCli, TheFalseColourLegendGoesBesideTheImage) {
    const std::string out = (tempDir() / "beside.png").string();
    const CommandResult run =
        lightscope("falsecolor demo -W 64 -H 80 -n 1 -p 20000 -j 2 --legend beside -o " + out);
    ASSERT_EQ(run.status, 0) << run.output;
    const Image image = readImage(out);
    EXPECT_EQ(image.width, 64 + kBesideLegendWidth);
    EXPECT_EQ(image.height, 80);
    // Right of the bar (4 + 32 px in) the panel holds the tick values: white text on black.
    int text = 0;
    for (int y = 0; y < image.height; ++y) {
        for (int x = 64 + 40; x < image.width; ++x) {
            text += image.at(x, y).y > 0.5f ? 1 : 0;
        }
    }
    EXPECT_GT(text, 20) << "values written beside the bar";
    const Image legend = readImage((tempDir() / "beside-legend.png").string());
    EXPECT_EQ(legend.width, 512);
    EXPECT_EQ(legend.height, kLegendHeight);
}

} // namespace
} // namespace ls
