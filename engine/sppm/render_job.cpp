// RenderJob: one iteration = trace a photon pass, then gather it; see render_job.h.
#include "sppm/render_job.h"

#include <chrono>

namespace ls {

namespace {

SppmSettings withPhotonCount(SppmSettings s, uint64_t photons) {
    s.photonsPerPass = photons;
    return s;
}

double secondsSince(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

} // namespace

RenderJob::RenderJob(const Scene& scene, RenderSettings settings, ThreadPool& pool)
    : settings_(settings), pool_(pool), accel_(scene),
      tracer_(makePhotonTracer(accel_, pool, settings.trace, settings.devices)),
      renderer_(accel_, settings.camera ? *settings.camera : defaultCamera(scene),
                withPhotonCount(settings.sppm, settings.photonsPerIteration)) {}

IterationStats RenderJob::iterate() {
    IterationStats stats;
    const auto start = std::chrono::steady_clock::now();
    tracer_.tracer->trace(static_cast<uint32_t>(renderer_.iterations()),
                          settings_.photonsPerIteration, batch_);
    const SegmentBatch& batch = batch_;
    stats.traceSeconds = secondsSince(start);
    stats.photons = batch.photonCount;
    stats.segments = batch.segmentCount();
    stats.radius = renderer_.currentRadius();
    const auto gatherStart = std::chrono::steady_clock::now();
    renderer_.consume(batch, pool_);
    stats.gatherSeconds = secondsSince(gatherStart);
    return stats;
}

} // namespace ls
