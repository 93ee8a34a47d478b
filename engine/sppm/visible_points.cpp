// Camera paths of SPPM; see visible_points.h.
#include "sppm/visible_points.h"

#include "accel/alpha_coverage.h"
#include "core/rng.h"
#include "core/thread_pool.h"
#include "core/units.h"

#include <algorithm>

namespace ls {

namespace {

// Distinguishes camera streams from photon streams of the same seed.
constexpr uint64_t kCameraStream = 0xC0FFEEull << 32;

VisiblePoint traceCameraPath(const Accel& accel, Ray ray, int maxDepth, Rng& rng) {
    VisiblePoint vp;
    Rgb throughput{1, 1, 1};
    Rgb medium{}; // absorption coefficient where the ray travels
    for (int depth = 0; depth < maxDepth; ++depth) {
        Hit hit;
        if (!accel.intersect(ray, hit)) {
            // The environment (black when the scene has none) shows where the path leaves.
            vp.emitted +=
                throughput * accel.scene().environment.radiance(ray.direction) / kLumensPerWatt;
            break;
        }
        throughput *= transmittance(medium, hit.t);
        const SurfaceInteraction si = accel.surface(ray, hit);
        const ShadingParams params = evaluateMaterial(accel.scene(), si);
        const Vec3 wo = -ray.direction;
        vp.emitted += throughput * emittedRadiance(params, si, wo) / kLumensPerWatt;
        const LobeChoice choice = chooseLobe(params, si, wo, rng.uniform());
        if (gathersPhotons(choice.lobe, params)) {
            vp.surface = si;
            vp.params = params;
            vp.wo = wo;
            vp.throughput = throughput;
            vp.coverage = std::max(blendCoverage(accel.scene(), si), 1e-6f);
            vp.choice = choice;
            break;
        }
        BsdfSample bs;
        const float u1 = rng.uniform(), u2 = rng.uniform();
        if (!sampleLobe(choice, params, si, wo, u1, u2, Transport::Radiance, bs)) {
            break;
        }
        throughput *= bs.weight;
        medium = mediumAfter(bs, params, si, medium);
        ray = Ray{offsetRayOrigin(si.position, si.geometricNormal, bs.wi), bs.wi};
    }
    return vp;
}

} // namespace

void traceVisiblePoints(const Accel& accel, const CameraRays& camera,
                        const VisiblePointSettings& settings, uint32_t iteration, ThreadPool& pool,
                        std::vector<VisiblePoint>& points) {
    const int width = settings.width, height = settings.height;
    points.resize(size_t(width) * size_t(height));
    pool.parallelFor(size_t(height), [&](size_t row, unsigned) {
        for (int x = 0; x < width; ++x) {
            const size_t pixel = row * size_t(width) + size_t(x);
            Rng rng(settings.seed, mixStream(kCameraStream | iteration, pixel));
            const float jx = rng.uniform(), jy = rng.uniform();
            const Ray ray = camera.ray(float(x) + jx, float(row) + jy);
            points[pixel] = traceCameraPath(accel, ray, settings.maxDepth, rng);
        }
    });
}

} // namespace ls
