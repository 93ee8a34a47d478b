// The OpenCL tracer on PoCL: exact energy bookkeeping, paths that are the same bit for bit for
// any work-group size and for one or two devices (counter-based random numbers), and the enriched
// state of every vertex. PoCL shows two CPU devices here (POCL_DEVICES="pthread pthread").
#include "core/units.h"
#include "device/opencl_devices.h"
#include "device/program_cache.h"
#include "scene/demo_scenes.h"
#include "support/trace_fixture.h"
#include "trace/opencl/opencl_photon_tracer.h"

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <gtest/gtest.h>
#include <unistd.h>

namespace ls {
namespace {

// Before the first OpenCL call of the process; an explicit setting wins.
const bool kTwoPoclDevices = setenv("POCL_DEVICES", "pthread pthread", 0) == 0;

std::vector<OpenClDevice> devices(size_t count) {
    std::vector<OpenClDevice> all = enumerateOpenClDevices();
    if (all.size() < count) {
        ADD_FAILURE() << "need " << count << " OpenCL devices, found " << all.size();
        return {};
    }
    all.resize(count);
    return all;
}

const Scene& cornell() {
    static const Scene scene = test::loadBuilt(makeCornellBox(CornellLight::Area, 32, 16), "c");
    return scene;
}

bool samePaths(const SegmentBatch& a, const SegmentBatch& b) {
    if (a.blocks.size() != b.blocks.size()) {
        return false;
    }
    for (size_t i = 0; i < a.blocks.size(); ++i) {
        const auto& va = a.blocks[i].vertices;
        const auto& vb = b.blocks[i].vertices;
        if (va.size() != vb.size() ||
            std::memcmp(va.data(), vb.data(), va.size() * sizeof(PathVertex)) != 0) {
            return false;
        }
    }
    return true;
}

TEST(OpenClDevices, PoclIsListedWithNameMemoryAndComputeUnitsGpusFirst) {
    ASSERT_TRUE(kTwoPoclDevices);
    const std::vector<OpenClDevice> all = enumerateOpenClDevices();
    ASSERT_FALSE(all.empty()) << "no OpenCL device: is pocl-opencl-icd installed?";
    bool seenNonGpu = false;
    for (size_t i = 0; i < all.size(); ++i) {
        const OpenClDevice& d = all[i];
        EXPECT_EQ(d.index, static_cast<int>(i));
        EXPECT_FALSE(d.name.empty());
        EXPECT_GT(d.globalMemoryBytes, 0u);
        EXPECT_GT(d.computeUnits, 0u);
        EXPECT_FALSE(d.gpu && seenNonGpu) << "a GPU listed after a non-GPU device";
        seenNonGpu = seenNonGpu || !d.gpu;
        EXPECT_NE(d.describe().find("opencl:" + std::to_string(i)), std::string::npos);
    }
    EXPECT_THROW(selectOpenClDevices(parseDeviceSpec("opencl:99"), all), std::invalid_argument);
    EXPECT_EQ(selectOpenClDevices(parseDeviceSpec("all"), all).size(), all.size());
    EXPECT_TRUE(selectOpenClDevices(parseDeviceSpec("cpu"), all).empty());
}

TEST(ProgramCache, KeepsOneBinaryPerSourceAndDeviceAndReportsBuildLogs) {
    const std::filesystem::path folder =
        std::filesystem::temp_directory_path() / ("ls-kernels-" + std::to_string(::getpid()));
    std::filesystem::remove_all(folder);
    ASSERT_EQ(setenv("LIGHTSCOPE_KERNEL_CACHE", folder.c_str(), 1), 0);
    const std::vector<OpenClDevice> d = devices(1);
    ASSERT_FALSE(d.empty());
    const cl::Context context(d[0].device);
    const std::string source = "__kernel void twice(__global float* x) { x[0] *= 2.0f; }";
    const auto binaries = [&] {
        return std::distance(std::filesystem::directory_iterator(folder),
                             std::filesystem::directory_iterator());
    };
    buildProgram(context, d[0], source, "");
    EXPECT_EQ(binaries(), 1);
    const cl::Program cached = buildProgram(context, d[0], source, "");
    EXPECT_EQ(binaries(), 1) << "the second build came from the cache";
    EXPECT_NO_THROW(cl::Kernel(cached, "twice"));
    buildProgram(context, d[0], source, "-DOTHER=1");
    EXPECT_EQ(binaries(), 2) << "other options, another binary";
    try {
        buildProgram(context, d[0], "__kernel void broken(__global float* x) { x[0] = y; }", "");
        ADD_FAILURE() << "a broken program built";
    } catch (const ProgramBuildError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(d[0].name), std::string::npos) << what;
        EXPECT_NE(what.find("error"), std::string::npos) << "the driver's log: " << what;
    }
    unsetenv("LIGHTSCOPE_KERNEL_CACHE");
    std::filesystem::remove_all(folder);
}

TEST(OpenClTracer, EnergyIsBookkeptExactlyAndEmittedEqualsTheLightPower) {
    TraceSettings settings;
    settings.maxDepth = 64;
    OpenClPhotonTracer tracer(cornell(), settings, devices(1));
    SegmentBatch batch;
    tracer.trace(0, 100'000, batch);
    ASSERT_EQ(batch.photonCount, 100'000u);
    const EnergyTally& e = batch.energy;
    const double power = kCornellFlux / kLumensPerWatt;
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(e.emitted[c] / power, 1.0, 1e-4) << "channel " << c;
        const double bookkept = e.absorbed[c] + e.escaped[c] + e.truncated[c] + e.roulette[c];
        EXPECT_NEAR(bookkept / e.emitted[c], 1.0, 1e-5) << "channel " << c;
        EXPECT_GT(e.escaped[c] / e.emitted[c], 0.05) << "the open side lets light out";
    }
}

TEST(OpenClTracer, PathsDoNotDependOnWorkGroupSizeOrDeviceCount) {
    TraceSettings settings;
    settings.photonsPerBlock = 512;
    OpenClPhotonTracer one(cornell(), settings, devices(1), {.workGroupSize = 8});
    OpenClPhotonTracer wide(cornell(), settings, devices(1), {.workGroupSize = 64});
    OpenClPhotonTracer two(cornell(), settings, devices(2));
    SegmentBatch a, b, c;
    one.trace(3, 20'000, a);
    wide.trace(3, 20'000, b);
    two.trace(3, 20'000, c);
    EXPECT_TRUE(samePaths(a, b)) << "work-group size changed the paths";
    EXPECT_TRUE(samePaths(a, c)) << "two devices changed the paths";
    const std::vector<uint64_t> split = two.lastSplit();
    ASSERT_EQ(split.size(), 2u);
    EXPECT_EQ(split[0] + split[1], 20'000u);
    EXPECT_GT(split[1], 0u) << "the second device took part";
    for (int ch = 0; ch < 3; ++ch) {
        EXPECT_EQ(a.energy.absorbed[ch], c.energy.absorbed[ch]);
    }
    SegmentBatch other;
    one.trace(4, 20'000, other);
    EXPECT_FALSE(samePaths(a, other)) << "the pass index had no effect";
}

TEST(OpenClTracer, ASceneOverTheDeviceBudgetIsRefusedNamingDeviceAndSizes) {
    const std::vector<OpenClDevice> d = devices(1);
    ASSERT_FALSE(d.empty());
    try {
        OpenClPhotonTracer tracer(cornell(), {}, d, {.memoryBudgetBytes = 1 << 20});
        ADD_FAILURE() << "a scene of " << DeviceScene(cornell()).bytes() << " bytes fit 1 MiB";
    } catch (const DeviceMemoryError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(d[0].name), std::string::npos) << what;
        EXPECT_NE(what.find("1 MiB usable"), std::string::npos) << what;
    }
}

TEST(OpenClTracer, EveryPathIsAChainOfEnrichedVertices) {
    OpenClPhotonTracer tracer(cornell(), {}, devices(1));
    SegmentBatch batch;
    tracer.trace(0, 5'000, batch);
    const ObjectId light = test::objectNamed(cornell(), "area_light");
    size_t paths = 0;
    for (const PhotonBlock& block : batch.blocks) {
        uint32_t photon = block.firstPhoton;
        for (size_t i = 0; i < block.vertices.size(); ++i) {
            const PathVertex& v = block.vertices[i];
            if (v.depth == 0) {
                ++paths;
                EXPECT_EQ(v.photon, photon++);
                EXPECT_EQ(v.object, light);
                EXPECT_EQ(v.history.toString(), "L");
                EXPECT_EQ(v.light, 0u);
                continue;
            }
            const PathVertex& prev = block.vertices[i - 1];
            EXPECT_EQ(v.depth, prev.depth + 1);
            EXPECT_EQ(prev.end, kPathContinues);
            EXPECT_EQ(v.photon, prev.photon);
            EXPECT_EQ(v.history.length(), prev.history.length() + (v.end == kPathEscaped ? 0 : 1));
            if (v.end != kPathEscaped) {
                EXPECT_NE(v.object, kNoId);
            }
        }
        EXPECT_NE(block.vertices.back().end, kPathContinues);
    }
    EXPECT_EQ(paths, 5'000u);
}

} // namespace
} // namespace ls
