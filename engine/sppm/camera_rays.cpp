// Pinhole camera rays; see camera_rays.h.
#include "sppm/camera_rays.h"

namespace ls {

CameraRays::CameraRays(const Camera& camera, int width, int height)
    : camera_(camera), width_(width), height_(height) {
    right_ = normalize(cross(camera.forward, camera.up));
    tanHalfY_ = std::tan(0.5f * camera.yfov);
    const float aspect = float(width) / float(height);
    tanHalfX_ = tanHalfY_ * aspect;
}

Ray CameraRays::ray(float x, float y) const {
    const float sx = (2.0f * x / float(width_) - 1.0f) * tanHalfX_;
    const float sy = (1.0f - 2.0f * y / float(height_)) * tanHalfY_;
    const Vec3 dir = normalize(camera_.forward + right_ * sx + camera_.up * sy);
    return Ray{camera_.position, dir, camera_.znear / std::max(1e-6f, dot(dir, camera_.forward))};
}

Camera defaultCamera(const Scene& scene) {
    if (!scene.cameras.empty()) {
        return scene.cameras.front();
    }
    Camera camera;
    camera.name = "default (framing the scene bounds)";
    const Vec3 centre = scene.bounds.empty() ? Vec3{} : scene.bounds.centre();
    const float radius = std::max(1e-3f, 0.5f * scene.bounds.diagonal());
    camera.position = centre + Vec3{0, 0, radius / std::tan(0.5f * camera.yfov) + radius};
    camera.forward = {0, 0, -1};
    camera.up = {0, 1, 0};
    camera.znear = 1e-3f * radius;
    return camera;
}

} // namespace ls
