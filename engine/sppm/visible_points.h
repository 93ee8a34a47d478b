// Camera side of SPPM: one camera path per pixel and iteration, followed through mirrors and
// glass (smooth or rough) until it reaches a diffuse or glossy reflection, where it leaves a
// visible point. Emission seen along the path is recorded directly, and so is the environment
// where the path escapes.
#pragma once

#include "shading/bsdf.h"
#include "sppm/camera_rays.h"

#include <vector>

namespace ls {

class ThreadPool;

struct VisiblePoint {
    SurfaceInteraction surface;
    ShadingParams params;
    Vec3 wo;          // towards the camera along the path
    Rgb throughput{}; // product of the specular weights on the way; zero = no visible point
    LobeChoice choice;
    Rgb emitted{}; // radiance seen directly along the path (W/(m^2 sr))
    float coverage =
        1; // alphaMode BLEND's alpha there (alpha_coverage.h); the gather divides by it
};

struct VisiblePointSettings {
    int width = 0, height = 0;
    int maxDepth = 16; // specular bounces followed from the camera
    uint64_t seed = 1;
};

// Fills `points` (width x height, row-major from the top) for iteration `iteration`.
void traceVisiblePoints(const Accel& accel, const CameraRays& camera,
                        const VisiblePointSettings& settings, uint32_t iteration, ThreadPool& pool,
                        std::vector<VisiblePoint>& points);

} // namespace ls
