// Pinhole and orthographic camera rays, and the default view; see camera_rays.h.
#include "sppm/camera_rays.h"

namespace ls {

CameraRays::CameraRays(const Camera& camera, int width, int height)
    : camera_(camera), width_(width), height_(height) {
    right_ = normalize(cross(camera.forward, camera.up));
    halfY_ = camera.orthographic ? camera.ymag : std::tan(0.5f * camera.yfov);
    halfX_ = halfY_ * float(width) / float(height);
}

Ray CameraRays::ray(float x, float y) const {
    const float sx = (2.0f * x / float(width_) - 1.0f) * halfX_;
    const float sy = (1.0f - 2.0f * y / float(height_)) * halfY_;
    if (camera_.orthographic) {
        return Ray{camera_.position + right_ * sx + camera_.up * sy, camera_.forward,
                   camera_.znear};
    }
    const Vec3 dir = normalize(camera_.forward + right_ * sx + camera_.up * sy);
    return Ray{camera_.position, dir, camera_.znear / std::max(1e-6f, dot(dir, camera_.forward))};
}

Camera framingCamera(const Scene& scene) {
    Camera camera;
    camera.name = "default view (the scene's front, +Z, raised 30 degrees)";
    const Vec3 centre = scene.bounds.empty() ? Vec3{} : scene.bounds.centre();
    const float radius = std::max(1e-3f, 0.5f * scene.bounds.diagonal());
    const Vec3 towardsCamera{0, std::sin(kDefaultViewElevation), std::cos(kDefaultViewElevation)};
    camera.position = centre + towardsCamera * (radius / std::sin(0.5f * camera.yfov));
    camera.forward = -towardsCamera;
    camera.up = normalize(Vec3{0, 1, 0} - camera.forward * camera.forward.y);
    camera.znear = 1e-3f * radius;
    return camera;
}

Camera defaultCamera(const Scene& scene) {
    return scene.cameras.empty() ? framingCamera(scene) : scene.cameras.front();
}

} // namespace ls
