// Benchmark (not a test): photon tracer throughput against the bare Embree ray rate.
// For the demo scene and a generated scene of about 1 M triangles, on the same threads:
//   raw_rays_per_s:  rtcIntersect1 on pre-generated random incoherent rays (origins uniform in the
//                    scene bounds, directions uniform on the sphere), no shading;
//   raw_rays_per_s_on_photon_rays: the same on the rays the tracer itself cast (segment starts
//                    and directions of one pass), which separates ray-distribution effects from
//                    the tracer's own cost;
//   photons_per_s, segments_per_s: CpuPhotonTracer passes (emission, intersection, shading,
//                    scattering, Russian roulette, SegmentBatch output).
// Prints one JSON object; medians over --repeats runs. Goal: segments_per_s >= 0.7 x raw.
#include "core/rng.h"
#include "core/sampling.h"
#include "scene/demo_scenes.h"
#include "support/statistics.h"
#include "support/test_scenes.h"
#include "support/trace_fixture.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <embree3/rtcore.h>
#include <string>
#include <vector>

namespace ls {
namespace {

using test::median;

double seconds(std::chrono::steady_clock::time_point since) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

std::vector<Ray> randomRays(const Scene& scene, size_t count) {
    std::vector<Ray> rays(count);
    Rng rng(12345, 1);
    const Vec3 lo = scene.bounds.lo, ext = scene.bounds.extent();
    for (Ray& r : rays) {
        r.origin = lo + Vec3{rng.uniform() * ext.x, rng.uniform() * ext.y, rng.uniform() * ext.z};
        r.direction = sampleUniformSphere(rng.uniform(), rng.uniform());
    }
    return rays;
}

// The rays the tracer cast in a batch (segment start and direction), for the bare rate on the
// tracer's own ray distribution.
std::vector<Ray> photonRays(const SegmentBatch& batch, size_t limit) {
    std::vector<Ray> rays;
    batch.forEachSegment([&](const Segment& s) {
        if (rays.size() < limit) {
            rays.push_back(Ray{s.start(), normalize(s.end() - s.start())});
        }
    });
    return rays;
}

// Bare rtcIntersect1 over the rays, split into chunks across the pool; rays per second.
double rawRayRate(const Accel& accel, ThreadPool& pool, const std::vector<Ray>& rays) {
    constexpr size_t kChunk = 4096;
    const size_t chunks = (rays.size() + kChunk - 1) / kChunk;
    auto* scene = static_cast<RTCScene>(accel.embreeScene());
    std::atomic<uint64_t> hits{0};
    const auto start = std::chrono::steady_clock::now();
    pool.parallelFor(chunks, [&](size_t c, unsigned) {
        uint64_t local = 0;
        RTCIntersectContext context;
        rtcInitIntersectContext(&context);
        for (size_t i = c * kChunk; i < std::min(rays.size(), (c + 1) * kChunk); ++i) {
            RTCRayHit rh{};
            rh.ray.org_x = rays[i].origin.x, rh.ray.org_y = rays[i].origin.y,
            rh.ray.org_z = rays[i].origin.z;
            rh.ray.dir_x = rays[i].direction.x, rh.ray.dir_y = rays[i].direction.y,
            rh.ray.dir_z = rays[i].direction.z;
            rh.ray.tnear = 1e-4f, rh.ray.tfar = INFINITY, rh.ray.mask = 0xFFFFFFFFu;
            rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
            rtcIntersect1(scene, &context, &rh);
            local += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
        }
        hits += local;
    });
    const double t = seconds(start);
    if (hits.load() == 0) {
        std::fprintf(stderr, "warning: no random ray hit the scene\n");
    }
    return double(rays.size()) / t;
}

std::string benchScene(const std::string& name, const Scene& scene, unsigned threads, int repeats,
                       uint64_t photons, size_t rays) {
    test::TracedScene traced(scene, threads);
    const std::vector<Ray> rayList = randomRays(traced.scene, rays);
    std::vector<double> raw, rawPhotonRays, photonRate, segmentRate;
    SegmentBatch batch;
    traced.tracer.trace(1000, photons, batch); // warm-up: the batch's memory is then reused
    rawRayRate(traced.accel, traced.pool, rayList);
    const std::vector<Ray> tracerRays = photonRays(batch, rays);
    for (int r = 0; r < repeats; ++r) {
        raw.push_back(rawRayRate(traced.accel, traced.pool, rayList));
        rawPhotonRays.push_back(rawRayRate(traced.accel, traced.pool, tracerRays));
        const auto start = std::chrono::steady_clock::now();
        traced.tracer.trace(static_cast<uint32_t>(r), photons, batch);
        const double t = seconds(start);
        photonRate.push_back(double(batch.photonCount) / t);
        segmentRate.push_back(double(batch.segmentCount()) / t);
    }
    const double ratio = median(segmentRate) / median(raw);
    char json[1024];
    std::snprintf(json, sizeof json,
                  "{\"scene\": \"%s\", \"triangles\": %zu, \"threads\": %u, \"repeats\": %d, "
                  "\"photons_per_pass\": %llu, \"raw_rays_per_s\": %.0f, "
                  "\"raw_rays_per_s_on_photon_rays\": %.0f, \"photons_per_s\": %.0f, "
                  "\"segments_per_s\": %.0f, \"segments_per_photon\": %.3f, "
                  "\"ratio_segments_to_raw\": %.3f, \"goal_ratio\": 0.7, \"meets_goal\": %s}",
                  name.c_str(), traced.scene.triangleCount(), traced.pool.size(), repeats,
                  static_cast<unsigned long long>(photons), median(raw), median(rawPhotonRays),
                  median(photonRate), median(segmentRate), median(segmentRate) / median(photonRate),
                  ratio, ratio >= 0.7 ? "true" : "false");
    return json;
}

} // namespace
} // namespace ls

int main(int argc, char** argv) {
    CLI::App app{
        "Photon tracer benchmark: prints JSON with medians (rays/s, photons/s, segments/s)"};
    unsigned threads = 2;
    int repeats = 5;
    uint64_t photons = 500000;
    size_t rays = 2000000;
    size_t triangles = 1000000;
    app.add_option("-j,--threads", threads, "Threads (each pinned to a core)")
        ->capture_default_str();
    app.add_option("-r,--repeats", repeats, "Runs per measurement; medians are reported")
        ->capture_default_str();
    app.add_option("-p,--photons", photons, "Photons per traced pass")->capture_default_str();
    app.add_option("--rays", rays, "Random rays per raw-rate run")->capture_default_str();
    app.add_option("--triangles", triangles, "Triangles of the generated large scene")
        ->capture_default_str();
    CLI11_PARSE(app, argc, argv);

    using namespace ls;
    const Scene demo =
        test::loadBuilt(makeCornellBox(CornellLight::Area), "demo (cornell, area light)");
    const Scene large =
        test::loadBuilt(test::largeTriangleScene(triangles), "generated large scene");
    std::printf("{\"benchmark\": \"trace\", \"results\": [\n  %s,\n  %s\n]}\n",
                benchScene("demo", demo, threads, repeats, photons, rays).c_str(),
                benchScene("large", large, threads, repeats, photons, rays).c_str());
    return 0;
}
