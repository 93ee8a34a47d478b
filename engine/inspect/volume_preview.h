// A ray-marched preview of a volume seen from a camera (paper §4.4): each pixel ray is walked
// through the oriented box voxel by voxel and sums radiance x the length it spends in each voxel,
// emission only, with no attenuation: the medium glows with the light it scatters. Exact for the
// piecewise-constant grid (no step size); deterministic and parallel over rows.
#pragma once

#include "image/image.h"
#include "inspect/volume.h"
#include "scene/scene.h"

namespace ls {

class ThreadPool;

struct VolumePreviewSettings {
    int width = 512;        // pixels
    int height = 512;       // pixels
    int samplesPerAxis = 2; // rays per pixel = samplesPerAxis^2, on a regular sub-pixel grid
};

// Radiance reaching the camera from the volume, W/(m^2 sr) per pixel (tone-map it with
// writeImage). `box` must be the box the volume was made with (std::invalid_argument otherwise).
Image renderVolumePreview(const Volume& volume, const VolumeBox& box, const Camera& camera,
                          const VolumePreviewSettings& settings, ThreadPool& pool);

} // namespace ls
