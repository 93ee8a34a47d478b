// Benchmark (not a test): the two tracer backends side by side in one run. For the demo scene and
// a generated scene of --triangles triangles, per backend (Embree on --threads threads, and the
// OpenCL backend on the devices --devices names, PoCL's CPU devices here):
//   photons_per_s, segments_per_s: photon passes of --photons photons into a SegmentBatch on the
//                    host (what every consumer reads today);
//   probe_answer_ms: a --probe-photons photon answer for a sphere probe at the scene's centre
//                    (trace and gather, both on the host side of the batch).
// Prints one JSON document; medians over --repeats runs. The OpenCL backend's first pass of a
// run builds or loads its kernels and is not timed.
#include "device/tracer_backend.h"
#include "inspect/probe.h"
#include "scene/demo_scenes.h"
#include "support/statistics.h"
#include "support/test_scenes.h"
#include "support/trace_fixture.h"

#ifdef LIGHTSCOPE_HAVE_OPENCL
#include "device/opencl_devices.h"
#endif

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

namespace ls {
namespace {

using test::median;

template <class F> double seconds(F&& f) {
    const auto start = std::chrono::steady_clock::now();
    f();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

struct BenchOptions {
    unsigned threads = 2;
    int repeats = 5;
    uint64_t photons = 200000;
    uint64_t probePhotons = 300000;
    size_t triangles = 1000000;
    std::string devices = "all";
};

std::string benchBackend(const Accel& accel, ThreadPool& pool, const DeviceSpec& spec,
                         const BenchOptions& o) {
    const TracerBackend backend = makePhotonTracer(accel, pool, {}, spec);
    if (!backend.fallbackReason.empty()) {
        return "{\"backend\": \"opencl\", \"error\": \"unavailable (see the log)\"}";
    }
    std::vector<double> photonRate, segmentRate, probeMs;
    SegmentBatch batch;
    backend.tracer->trace(1000, o.photons, batch); // warm-up: kernels, memory
    const Scene& scene = accel.scene();
    for (int r = 0; r < o.repeats; ++r) {
        const double t = seconds([&] { backend.tracer->trace(uint32_t(r), o.photons, batch); });
        photonRate.push_back(double(batch.photonCount) / t);
        segmentRate.push_back(double(batch.segmentCount()) / t);
        Probe probe(SphereProbe{scene.bounds.centre(), 0.05f * scene.bounds.diagonal()},
                    Selection{});
        probeMs.push_back(1e3 * seconds([&] {
                              backend.tracer->trace(uint32_t(100 + r), o.probePhotons, batch);
                              probe.consume(batch, pool);
                          }));
    }
    char json[1024];
    std::snprintf(json, sizeof json,
                  "{\"backend\": \"%s\", \"photons_per_s\": %.0f, \"segments_per_s\": %.0f, "
                  "\"probe_answer_ms\": %.1f}",
                  spec.usesOpenCl() ? "opencl" : "embree", median(photonRate), median(segmentRate),
                  median(probeMs));
    return json;
}

std::string benchScene(const std::string& name, const Scene& scene, const BenchOptions& o) {
    ThreadPool pool(o.threads);
    const Accel accel(scene);
    const std::string embree = benchBackend(accel, pool, DeviceSpec{}, o);
    const std::string opencl = benchBackend(accel, pool, parseDeviceSpec(o.devices), o);
    return "{\"scene\": \"" + name + "\", \"triangles\": " + std::to_string(scene.triangleCount()) +
           ", \"photons_per_pass\": " + std::to_string(o.photons) +
           ", \"probe_photons\": " + std::to_string(o.probePhotons) + ", \"backends\": [" + embree +
           ", " + opencl + "]}";
}

// The machine's OpenCL devices as JSON (empty without OpenCL), for scripts that look for a GPU.
std::string deviceList() {
    std::string json = "{\"opencl_devices\": [";
#ifdef LIGHTSCOPE_HAVE_OPENCL
    for (const OpenClDevice& d : enumerateOpenClDevices()) {
        char entry[512];
        std::snprintf(entry, sizeof entry,
                      "%s{\"index\": %d, \"name\": \"%s\", \"platform\": \"%s\", \"gpu\": %s, "
                      "\"memory_bytes\": %llu, \"compute_units\": %u}",
                      d.index ? ", " : "", d.index, d.name.c_str(), d.platformName.c_str(),
                      d.gpu ? "true" : "false",
                      static_cast<unsigned long long>(d.globalMemoryBytes), d.computeUnits);
        json += entry;
    }
#endif
    return json + "]}";
}

} // namespace
} // namespace ls

int main(int argc, char** argv) {
    CLI::App app{"Tracer backends side by side: prints JSON with medians (photons/s, "
                 "segments/s, probe answer time) for Embree and OpenCL"};
    ls::BenchOptions o;
    app.add_option("-j,--threads", o.threads, "Embree threads (each pinned to a core)")
        ->capture_default_str();
    app.add_option("-r,--repeats", o.repeats, "Runs per measurement; medians are reported")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    app.add_option("-p,--photons", o.photons, "Photons per traced pass")->capture_default_str();
    app.add_option("--probe-photons", o.probePhotons, "Photons of one probe answer")
        ->capture_default_str();
    app.add_option("--triangles", o.triangles, "Triangles of the generated large scene")
        ->capture_default_str();
    app.add_option("--devices", o.devices, "OpenCL devices: gpu, all or opencl:N[,N...]")
        ->capture_default_str();
    bool listDevices = false;
    app.add_flag("--list-devices", listDevices, "Print the OpenCL devices as JSON and exit");
    CLI11_PARSE(app, argc, argv);

    using namespace ls;
    if (listDevices) {
        std::printf("%s\n", deviceList().c_str());
        return 0;
    }
    try {
        parseDeviceSpec(o.devices);
    } catch (const std::invalid_argument& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 2;
    }
    const Scene demo =
        test::loadBuilt(makeCornellBox(CornellLight::Area), "demo (cornell, area light)");
    const Scene large =
        test::loadBuilt(test::largeTriangleScene(o.triangles), "generated large scene");
    std::printf(
        "{\"benchmark\": \"backends\", \"devices\": \"%s\", \"results\": [\n  %s,\n  %s\n]}\n",
        o.devices.c_str(), benchScene("demo", demo, o).c_str(),
        benchScene("large", large, o).c_str());
    return 0;
}
