// Primary rays of a pinhole perspective (or an orthographic) camera through jittered pixel
// positions, and the default view of a scene without a camera.
#pragma once

#include "accel/accel.h"

namespace ls {

class CameraRays {
public:
    // The scene camera drives the view; the horizontal extent follows the image's aspect ratio
    // (callers size the image from the camera's aspectRatio when it has one).
    CameraRays(const Camera& camera, int width, int height);

    // Ray through image position (x, y) in pixels, (0, 0) = top-left corner.
    Ray ray(float x, float y) const;

private:
    Camera camera_;
    Vec3 right_;
    float halfY_ = 0, halfX_ = 0; // tangents of the half angles, or half extents (orthographic)
    int width_, height_;
};

// Elevation of the default view above the horizontal plane (glTF viewers raise theirs so a
// flat scene, a floor plan or a terrain, is not seen edge-on).
inline constexpr float kDefaultViewElevation = 0.52359878f; // 30 degrees

// A view of the whole scene from glTF's front (+Z) raised by kDefaultViewElevation: looking at
// the centre of the bounds from far enough that their bounding sphere fits the field of view.
Camera framingCamera(const Scene& scene);

// The camera to use for a scene: its first camera, or framingCamera.
Camera defaultCamera(const Scene& scene);

} // namespace ls
