// One progressive render of a scene: the accelerator, the photon tracer and the SPPM renderer
// wired together, advanced one iteration (one photon pass) at a time.
#pragma once

#include "device/tracer_backend.h"
#include "sppm/sppm_renderer.h"

#include <memory>
#include <optional>

namespace ls {

struct RenderSettings {
    SppmSettings sppm;
    TraceSettings trace;
    uint64_t photonsPerIteration = 200000;
    std::optional<Camera> camera;   // nothing: the scene's default camera (defaultCamera)
    DeviceSpec devices;             // tracer backend: Embree (cpu) or OpenCL devices
    EnvironmentSetting environment; // applied by a live session to its scene (RenderJob: the
                                    // scene comes with its environment)
};

struct IterationStats {
    uint64_t photons = 0;
    uint64_t segments = 0;
    double traceSeconds = 0;  // photon tracing
    double gatherSeconds = 0; // camera paths and gather
    float radius = 0;         // gather radius used (m)
};

class RenderJob {
public:
    // The scene must outlive the job.
    RenderJob(const Scene& scene, RenderSettings settings, ThreadPool& pool);

    IterationStats iterate();
    const SppmRenderer& renderer() const { return renderer_; }
    const TracerBackend& tracer() const { return tracer_; }
    Image image() const { return renderer_.image(); }

private:
    RenderSettings settings_;
    ThreadPool& pool_;
    Accel accel_;
    TracerBackend tracer_;
    SppmRenderer renderer_;
    SegmentBatch batch_; // reused by every iteration
};

} // namespace ls
