// Primary rays of a pinhole perspective camera through jittered pixel positions.
#pragma once

#include "accel/accel.h"

namespace ls {

class CameraRays {
public:
    // The scene camera drives the view; aspect ratio follows the image when the camera has none.
    CameraRays(const Camera& camera, int width, int height);

    // Ray through image position (x, y) in pixels, (0, 0) = top-left corner.
    Ray ray(float x, float y) const;

private:
    Camera camera_;
    Vec3 right_;
    float tanHalfY_ = 0, tanHalfX_ = 0;
    int width_, height_;
};

// The camera to use for a scene: its first camera, or one that frames the scene bounds.
Camera defaultCamera(const Scene& scene);

} // namespace ls
