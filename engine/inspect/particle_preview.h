// Particle trails drawn over an image from a camera: each trail point is projected with the
// camera model of CameraRays (its exact inverse) and consecutive points are joined by
// anti-aliased lines that fade from the oldest point to the particle, which gets a dot.
#pragma once

#include "image/image.h"
#include "inspect/particles.h"
#include "scene/scene.h"

#include <optional>

namespace ls {

struct ImagePoint {
    float x = 0, y = 0; // pixels, (0, 0) = top-left corner, as CameraRays::ray takes them
    float depth = 0;    // m along the camera's forward axis
};

// Where the camera sees a world point in a width x height image; nothing for points behind
// the near plane. CameraRays::ray(x, y) passes through the point.
std::optional<ImagePoint> projectToImage(const Camera& camera, int width, int height, Vec3 world);

struct TrailStyle {
    Rgb colour{1.0f, 0.72f, 0.2f}; // display colour in [0, 1], linear (before sRGB encoding)
    float width = 1.5f;            // line width (pixels)
    float oldestOpacity = 0.15f;   // opacity at the oldest trail point, rising to 1 at the head
    float headRadius = 2.0f;       // dot at the particle (pixels)
};

// Draws the trails onto `image`, which holds radiance (W/(m^2 sr)) to be written with `toneMap`
// exposure `exposure`: the lines are blended in display space, so they show in `style.colour`
// whatever the background's brightness.
void drawParticleTrails(Image& image, float exposure, const Camera& camera,
                        const std::vector<Particle>& particles, const TrailStyle& style = {});

} // namespace ls
