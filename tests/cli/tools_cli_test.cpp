// `lightscope volume` and `lightscope particles` as a user runs them: real processes, real
// files. The volume's JSON numbers agree with its raw grid, direct plus indirect light deposits
// what all the light does, and bad boxes or resolutions fail with one clear line; particles
// write the promised fields within their limits and drift with the direct light (down from the
// ceiling lamp), or against it in attract mode.
#include "cli/cli_process.h"
#include "core/units.h"
#include "image/image_io.h"

#include <bit>
#include <cmath>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace ls {
namespace {

using test::lightscope;
using test::readText;
using test::tempDir;

constexpr const char* kSmallVolume = "volume demo --res 32 --photons 40000 --passes 2 -j 2 ";

// Runs a small volume of the demo (box rotated 45 degrees about +Z) and returns its JSON.
nlohmann::json runVolume(const std::string& name, const std::string& extra) {
    const std::string prefix = (tempDir() / name).string();
    const test::CommandResult run = lightscope(
        std::string(kSmallVolume) + "--box 0,1,0,0.9,0.9,0.9,1,1,0,-1,1,0 --preview 64x48 -o " +
        prefix + " " + extra);
    EXPECT_EQ(run.status, 0) << run.output;
    EXPECT_NE(run.output.find("W/(m^2 sr m)"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find(" W per pass"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("segments through the box"), std::string::npos) << run.output;
    return nlohmann::json::parse(readText(prefix + ".json"));
}

TEST(ToolsCli, VolumeWritesFilesWhoseSidecarAgreesWithTheRawGrid) {
    const nlohmann::json json = runVolume("all", "");
    const auto dir = tempDir();
    const std::string raw = readText(dir / "all.raw");
    constexpr size_t kVoxels = 32 * 32 * 32;
    ASSERT_EQ(raw.size(), kVoxels * 3 * 4) << "float32 RGB per voxel";
    double sum[3] = {};
    double peak = 0;
    for (size_t v = 0; v < kVoxels; ++v) {
        float rgb[3];
        for (int c = 0; c < 3; ++c) {
            uint32_t bits = 0;
            for (int b = 3; b >= 0; --b) {
                bits = (bits << 8) | uint8_t(raw[12 * v + 4 * size_t(c) + size_t(b)]);
            }
            rgb[c] = std::bit_cast<float>(bits);
            ASSERT_TRUE(std::isfinite(rgb[c]) && rgb[c] >= 0);
            sum[c] += rgb[c];
        }
        peak = std::max(peak, double(luminance({rgb[0], rgb[1], rgb[2]})));
    }
    EXPECT_EQ(json["file"], "all.raw");
    EXPECT_EQ(json["passes"], 2);
    EXPECT_EQ(json["photons"], 80000);
    EXPECT_EQ(json["units"]["radiance"], "W/(m^2 sr m)");
    EXPECT_NEAR(json["box"]["axes"][0][0].get<double>(), std::sqrt(0.5), 1e-6) << "normalised";
    // Deposit per pass = radiance x 4 pi x voxel volume, summed; voxels are 1.8/32 m wide.
    const double voxelVolume = std::pow(1.8 / 32, 3);
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(json["deposited_W_per_pass"][c].get<double>() /
                        (sum[c] * 4 * double(kPi) * voxelVolume),
                    1.0, 1e-4);
    }
    EXPECT_GT(sum[1], 0.0);
    EXPECT_NEAR(json["peak_radiance"].get<double>() / peak, 1.0, 1e-6);
    const std::string vdb = readText(dir / "all.vdb");
    ASSERT_GE(vdb.size(), 8u);
    EXPECT_EQ(vdb.substr(0, 4), std::string(" BDV")) << "OpenVDB magic 0x56444220";
    const Image preview = readImage((dir / "all-preview.png").string());
    EXPECT_EQ(preview.width, 64);
    EXPECT_EQ(preview.height, 48);
}

TEST(ToolsCli, DirectPlusIndirectLightDepositsWhatAllTheLightDoes) {
    const nlohmann::json all = runVolume("sum-all", "");
    const nlohmann::json direct = runVolume("sum-direct", "--select direct");
    const nlohmann::json indirect = runVolume("sum-indirect", "--select indirect");
    for (int c = 0; c < 3; ++c) {
        const double a = all["deposited_W_per_pass"][c], d = direct["deposited_W_per_pass"][c],
                     i = indirect["deposited_W_per_pass"][c];
        EXPECT_GT(d, 0.0);
        EXPECT_GT(i, 0.0);
        EXPECT_NEAR((d + i) / a, 1.0, 1e-4) << "the same photons, split by the selection";
    }
}

TEST(ToolsCli, VolumeRefusesBadResolutionsAndBoxesWithOneClearLine) {
    const std::string out = " -o " + (tempDir() / "bad").string();
    const test::CommandResult res = lightscope("volume demo --res 8" + out);
    EXPECT_EQ(res.status, 1);
    EXPECT_NE(res.output.find("resolution 8 is outside [32, 256]"), std::string::npos)
        << res.output;
    const test::CommandResult count = lightscope("volume demo --box 0,1,0,1,1" + out);
    EXPECT_EQ(count.status, 1);
    EXPECT_NE(count.output.find("--box: expected 6 or 12 numbers, got 5"), std::string::npos)
        << count.output;
    const test::CommandResult flat = lightscope("volume demo --box 0,1,0,1,0,1" + out);
    EXPECT_EQ(flat.status, 1);
    EXPECT_NE(flat.output.find("positive half extents"), std::string::npos) << flat.output;
    const test::CommandResult skew = lightscope("volume demo --box 0,1,0,1,1,1,1,0,0,1,1,0" + out);
    EXPECT_EQ(skew.status, 1);
    EXPECT_NE(skew.output.find("orthonormal"), std::string::npos) << skew.output;
    for (const auto* run : {&res, &count, &flat, &skew}) {
        EXPECT_EQ(std::count(run->output.begin(), run->output.end(), '\n'), 1) << run->output;
    }
    const test::CommandResult help = lightscope("volume --help");
    for (const char* text : {"metres", "1/m", "pixels", "512x512", "32 to 256", "250000"}) {
        EXPECT_NE(help.output.find(text), std::string::npos) << "missing '" << text << "'";
    }
}

// Particles of the demo in its centre following the direct light; returns the JSON.
nlohmann::json runParticles(const std::string& name, const std::string& extra) {
    const std::string prefix = (tempDir() / name).string();
    const test::CommandResult run = lightscope(
        "particles demo --emitter 0,1,0,0.2 --steps 12 --photons-per-step 16000 --spawn-rate 8 "
        "--max-particles 60 --trail 5 --particle-radius 0.1 --select direct --preview 48x48 "
        "--background-iterations 1 -j 2 -o " +
        prefix + " " + extra);
    EXPECT_EQ(run.status, 0) << run.output;
    EXPECT_NE(run.output.find("m/step"), std::string::npos) << run.output;
    const Image preview = readImage(prefix + "-preview.png");
    EXPECT_EQ(preview.width, 48);
    return nlohmann::json::parse(readText(prefix + ".json"));
}

TEST(ToolsCli, ParticlesWriteTheirStateWithinLimitsAndDriftWithTheLight) {
    for (const bool attract : {false, true}) {
        const nlohmann::json json =
            runParticles(attract ? "attract" : "follow", attract ? "--attract" : "");
        EXPECT_EQ(json["units"]["position"], "m");
        EXPECT_EQ(json["units"]["velocity"], "m/step");
        EXPECT_EQ(json["history"].size(), 12u);
        const auto& particles = json["particles"];
        ASSERT_GT(particles.size(), 10u);
        EXPECT_LE(particles.size(), 60u);
        EXPECT_EQ(json["alive"], particles.size());
        EXPECT_GE(json["spawned"].get<size_t>(), particles.size());
        int moving = 0;
        for (const auto& p : particles) {
            for (const char* field : {"id", "position", "velocity", "age", "trail"}) {
                ASSERT_TRUE(p.contains(field)) << field;
            }
            ASSERT_GE(p["trail"].size(), 1u);
            ASSERT_LE(p["trail"].size(), 5u);
            EXPECT_EQ(p["trail"].back(), p["position"]) << "the trail ends at the particle";
            const double vx = p["velocity"][0], vy = p["velocity"][1], vz = p["velocity"][2];
            const double speed = std::sqrt(vx * vx + vy * vy + vz * vz);
            if (speed > 0) {
                ++moving;
                EXPECT_NEAR(speed, 0.02, 1e-6) << "the default speed, m/step";
                // Direct light in the box's centre comes down from the ceiling lamp.
                EXPECT_TRUE(attract ? vy > 0 : vy < 0) << "vy " << vy;
            }
        }
        EXPECT_GT(moving, 10);
    }
    const test::CommandResult missing = lightscope("particles demo");
    EXPECT_NE(missing.status, 0);
    EXPECT_NE(missing.output.find("--emitter"), std::string::npos) << missing.output;
    const test::CommandResult help = lightscope("particles --help");
    for (const char* text : {"m/step", "metres", "Steps", "16000", "1000"}) {
        EXPECT_NE(help.output.find(text), std::string::npos) << "missing '" << text << "'";
    }
}

} // namespace
} // namespace ls
