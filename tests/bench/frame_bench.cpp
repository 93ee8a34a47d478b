// Benchmark (not a test): one interactive frame of the paper's tools. A pass of 16,000 photons
// feeds the SPPM image, a 64^3 volume and 1,000 particles, on the given threads, for the demo
// scene and a generated scene of about 1 M triangles. Prints JSON with the median time of each
// part over --frames frames, the tools' share of the pass (trace + SPPM) and the frame time
// against the goals (tools < 20 % of the pass, frame < 33 ms on the demo).
#include "inspect/particles.h"
#include "inspect/volume.h"
#include "scene/demo_scenes.h"
#include "sppm/render_job.h"
#include "support/statistics.h"
#include "support/test_scenes.h"
#include "support/trace_fixture.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>

namespace ls {
namespace {

using test::median;

template <class F> double millis(F&& f) {
    const auto start = std::chrono::steady_clock::now();
    f();
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
}

std::string benchFrame(const std::string& name, const Scene& scene, unsigned threads, int frames,
                       int imageSize, uint64_t photons) {
    test::TracedScene traced(scene, threads);
    SppmSettings sppmSettings;
    sppmSettings.width = sppmSettings.height = imageSize;
    sppmSettings.photonsPerPass = photons;
    SppmRenderer sppm(traced.accel, defaultCamera(traced.scene), sppmSettings);
    VolumeBox box;
    box.centre = traced.scene.bounds.centre();
    box.halfExtent = traced.scene.bounds.extent() * 0.5f;
    Volume volume(box, {64, 1.0f}, Selection());
    ParticleEmitter emitter;
    emitter.centre = box.centre;
    emitter.radius = 0.25f * std::min({box.halfExtent.x, box.halfExtent.y, box.halfExtent.z});
    emitter.spawnPerStep = 1000;
    emitter.maxParticles = 1000;
    emitter.lifetime = 1000;
    emitter.particleRadius = 0.02f * traced.scene.bounds.diagonal();
    emitter.speed = 0.002f * traced.scene.bounds.diagonal();
    ParticleField particles(traced.accel, emitter, Selection());
    std::vector<double> trace, image, vol, part, frame;
    SegmentBatch batch;
    for (int f = 0; f < frames + 2; ++f) { // two warm-up frames
        const double t = millis([&] { traced.tracer.trace(uint32_t(f), photons, batch); });
        const double s = millis([&] { sppm.consume(batch, traced.pool); });
        const double v = millis([&] { volume.consume(batch, traced.pool); });
        const double p = millis([&] {
            particles.consume(batch, traced.pool);
            particles.step();
        });
        if (f >= 2) {
            trace.push_back(t), image.push_back(s), vol.push_back(v), part.push_back(p);
            frame.push_back(t + s + v + p);
        }
    }
    const double pass = median(trace) + median(image);
    const double tools = median(vol) + median(part);
    char json[1024];
    std::snprintf(
        json, sizeof json,
        "{\"scene\": \"%s\", \"triangles\": %zu, \"threads\": %u, \"photons\": %llu, "
        "\"image\": %d, \"particles\": %zu, \"trace_ms\": %.2f, \"sppm_ms\": %.2f, "
        "\"volume64_ms\": %.2f, \"particles_ms\": %.2f, \"frame_ms\": %.2f, "
        "\"tools_share_of_pass\": %.3f, \"goal_tools_share\": 0.2, \"goal_frame_ms\": 33}",
        name.c_str(), traced.scene.triangleCount(), traced.pool.size(),
        static_cast<unsigned long long>(photons), imageSize, particles.particles().size(),
        median(trace), median(image), median(vol), median(part), median(frame), tools / pass);
    return json;
}

} // namespace
} // namespace ls

int main(int argc, char** argv) {
    CLI::App app{"Interactive frame benchmark: photon pass + SPPM + 64^3 volume + 1,000 particles "
                 "(JSON, medians)"};
    unsigned threads = 2;
    int frames = 15, image = 256;
    uint64_t photons = 16000;
    size_t triangles = 1000000;
    app.add_option("-j,--threads", threads, "Threads")->capture_default_str();
    app.add_option("-f,--frames", frames, "Frames measured (after two warm-up frames)")
        ->capture_default_str();
    app.add_option("--image", image, "SPPM image size (pixels, square)")->capture_default_str();
    app.add_option("-p,--photons", photons, "Photons per frame")->capture_default_str();
    app.add_option("--triangles", triangles, "Triangles of the generated large scene")
        ->capture_default_str();
    CLI11_PARSE(app, argc, argv);
    using namespace ls;
    const Scene demo = test::loadBuilt(makeCornellBox(CornellLight::Area), "demo");
    const Scene large = test::loadBuilt(test::largeTriangleScene(triangles), "large");
    std::printf("{\"benchmark\": \"frame\", \"results\": [\n  %s,\n  %s\n]}\n",
                benchFrame("demo", demo, threads, frames, image, photons).c_str(),
                benchFrame("large", large, threads, frames, image, photons).c_str());
    return 0;
}
