// Test fixture pieces for tracer and SPPM tests: a scene loaded from a GltfBuilder through the
// real GLB loader, with its accelerator, a thread pool and the photon tracer of the test backend
// (support/test_backend.h: Embree unless LIGHTSCOPE_TEST_DEVICES names OpenCL devices).
#pragma once

#include "accel/accel.h"
#include "core/thread_pool.h"
#include "scene/gltf_builder.h"
#include "scene/scene.h"
#include "sppm/render_job.h"
#include "support/test_backend.h"

#include <functional>
#include <memory>

namespace ls::test {

// Writes the builder as GLB in memory and loads it with loadGltfMemory.
Scene loadBuilt(const GltfBuilder& builder, const std::string& name);

// The object id of the object named `name`; fails the test when there is none.
ObjectId objectNamed(const Scene& scene, const std::string& name);

// Settings for small test renders: size x size pixels, `photons` per iteration, one seed for the
// camera and the photons, on the test backend.
RenderSettings smallRenderSettings(int size, uint64_t photons, uint64_t seed = 1);

// Renders `iterations` SPPM iterations of the scene's first camera and returns the mean of the
// pixels' channel averages over the image without a margin of `margin` pixels on each side.
double renderedMean(const Scene& scene, const RenderSettings& settings, int iterations, int margin);

struct TracedScene {
    Scene scene;
    Accel accel;
    ThreadPool pool;
    TracerBackend backend;
    PhotonTracer& tracer;

    TracedScene(Scene s, unsigned threads, TraceSettings settings = {});

    // Traces `passes` passes of `photonsPerPass` photons and calls visit(segment) for every
    // segment of each, in batch order. Returns the summed energy tally.
    EnergyTally traceSegments(int passes, uint64_t photonsPerPass,
                              const std::function<void(const Segment&)>& visit);
};

} // namespace ls::test
