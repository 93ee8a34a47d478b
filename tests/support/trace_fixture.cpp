// Tracer test fixture; see trace_fixture.h.
#include "support/trace_fixture.h"

#include "scene/gltf_loader.h"

#include <gtest/gtest.h>

namespace ls::test {

Scene loadBuilt(const GltfBuilder& builder, const std::string& name) {
    const std::vector<uint8_t> glb = builder.toGlb();
    return loadGltfMemory(glb, name);
}

ObjectId objectNamed(const Scene& scene, const std::string& name) {
    for (ObjectId id = 0; id < scene.objects.size(); ++id) {
        if (scene.objects[id].name == name) {
            return id;
        }
    }
    ADD_FAILURE() << "no object named " << name << " in " << scene.source;
    return kNoId;
}

RenderSettings smallRenderSettings(int size, uint64_t photons, uint64_t seed) {
    RenderSettings settings;
    settings.sppm.width = size;
    settings.sppm.height = size;
    settings.sppm.seed = seed;
    settings.trace.seed = seed;
    settings.photonsPerIteration = photons;
    settings.devices = testDevices();
    return settings;
}

double renderedMean(const Scene& scene, const RenderSettings& settings, int iterations,
                    int margin) {
    ThreadPool pool(2);
    RenderJob job(scene, settings, pool);
    for (int i = 0; i < iterations; ++i) {
        job.iterate();
    }
    const Image image = job.image();
    double sum = 0;
    int n = 0;
    for (int y = margin; y < image.height - margin; ++y) {
        for (int x = margin; x < image.width - margin; ++x) {
            sum += average(image.at(x, y));
            ++n;
        }
    }
    return n > 0 ? sum / n : 0.0;
}

TracedScene::TracedScene(Scene s, unsigned threads, TraceSettings settings)
    : scene(std::move(s)), accel(scene), pool(threads),
      backend(makeTestTracer(accel, pool, settings)), tracer(*backend.tracer) {}

EnergyTally TracedScene::traceSegments(int passes, uint64_t photonsPerPass,
                                       const std::function<void(const Segment&)>& visit) {
    EnergyTally total;
    SegmentBatch batch;
    for (int p = 0; p < passes; ++p) {
        tracer.trace(static_cast<uint32_t>(p), photonsPerPass, batch);
        batch.forEachSegment(visit);
        total.add(batch.energy);
    }
    return total;
}

} // namespace ls::test
