// Emission-only ray march of a volume; see volume_preview.h.
#include "inspect/volume_preview.h"

#include "core/grid_walk.h"
#include "core/thread_pool.h"
#include "inspect/volume_frame.h"
#include "sppm/camera_rays.h"

#include <stdexcept>

namespace ls {

Image renderVolumePreview(const Volume& volume, const VolumeBox& box, const Camera& camera,
                          const VolumePreviewSettings& settings, ThreadPool& pool) {
    if (settings.width < 1 || settings.height < 1 || settings.samplesPerAxis < 1) {
        throw std::invalid_argument("volume preview needs a positive size and sample count");
    }
    const VolumeFrame frame(box, volume);
    const CameraRays rays(camera, settings.width, settings.height);
    const int n = volume.resolution();
    const int cells[3] = {n, n, n};
    // A ray long enough to leave the box from anywhere the camera is.
    const float reach = length(camera.position - box.centre) + 2.0f * length(box.halfExtent);
    const int s = settings.samplesPerAxis;
    const float weight = 1.0f / float(s * s);
    Image image(settings.width, settings.height);
    pool.parallelFor(size_t(settings.height), [&](size_t row, unsigned) {
        const int y = int(row);
        for (int x = 0; x < settings.width; ++x) {
            Rgb sum;
            for (int sy = 0; sy < s; ++sy) {
                for (int sx = 0; sx < s; ++sx) {
                    const Ray ray = rays.ray(float(x) + (float(sx) + 0.5f) / float(s),
                                             float(y) + (float(sy) + 0.5f) / float(s));
                    const Vec3 start = ray.origin + ray.direction * ray.tmin;
                    const Vec3 end = ray.origin + ray.direction * reach;
                    const float metres = length(end - start); // per unit of the walk parameter
                    walkGrid(frame.toGrid(start), frame.toGrid(end), cells,
                             [&](int i, int j, int k, float tEnter, float tExit) {
                                 sum += volume.radiance(volume.index(i, j, k)) *
                                        ((tExit - tEnter) * metres);
                             });
                }
            }
            float* p = &image.data[3 * (size_t(y) * size_t(settings.width) + size_t(x))];
            p[0] = sum.x * weight, p[1] = sum.y * weight, p[2] = sum.z * weight;
        }
    });
    return image;
}

} // namespace ls
