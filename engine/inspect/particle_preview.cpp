// Particle trails over an image; see particle_preview.h.
#include "inspect/particle_preview.h"

#include "core/units.h"

#include <algorithm>
#include <cmath>

namespace ls {

namespace {

// Display-space drawing on a radiance image: a pixel's display value is radiance x scale,
// clamped to 1.
class Canvas {
public:
    Canvas(Image& image, float exposure)
        : image_(image), scale_(kLumensPerWatt * std::exp2(exposure)) {}

    void blend(int x, int y, Rgb colour, float alpha) {
        if (x < 0 || y < 0 || x >= image_.width || y >= image_.height || !(alpha > 0)) {
            return;
        }
        float* p = &image_.data[3 * (size_t(y) * size_t(image_.width) + size_t(x))];
        for (int c = 0; c < 3; ++c) {
            const float shown = std::min(p[c] * scale_, 1.0f);
            p[c] = (shown * (1.0f - alpha) + colour[c] * alpha) / scale_;
        }
    }

    // A line of `width` pixels from a to b (pixel centres at +0.5), opacity alphaA to alphaB;
    // coverage falls off linearly over the last pixel of the edge.
    void line(ImagePoint a, ImagePoint b, float width, Rgb colour, float alphaA, float alphaB) {
        const float reach = 0.5f * width + 1.0f;
        const int x0 = std::max(0, int(std::floor(std::min(a.x, b.x) - reach)));
        const int x1 = std::min(image_.width - 1, int(std::ceil(std::max(a.x, b.x) + reach)));
        const int y0 = std::max(0, int(std::floor(std::min(a.y, b.y) - reach)));
        const int y1 = std::min(image_.height - 1, int(std::ceil(std::max(a.y, b.y) + reach)));
        const float dx = b.x - a.x, dy = b.y - a.y, length2 = dx * dx + dy * dy;
        for (int y = y0; y <= y1; ++y) {
            for (int x = x0; x <= x1; ++x) {
                const float px = float(x) + 0.5f - a.x, py = float(y) + 0.5f - a.y;
                const float t =
                    length2 > 0 ? std::clamp((px * dx + py * dy) / length2, 0.0f, 1.0f) : 0.0f;
                const float distance = std::hypot(px - t * dx, py - t * dy);
                const float coverage = std::clamp(0.5f * width + 0.5f - distance, 0.0f, 1.0f);
                blend(x, y, colour, coverage * (alphaA + (alphaB - alphaA) * t));
            }
        }
    }

private:
    Image& image_;
    float scale_;
};

} // namespace

std::optional<ImagePoint> projectToImage(const Camera& camera, int width, int height, Vec3 world) {
    const Vec3 right = normalize(cross(camera.forward, camera.up));
    const Vec3 d = world - camera.position;
    const float depth = dot(d, camera.forward);
    if (!(depth > camera.znear)) {
        return std::nullopt;
    }
    // Half the view's height at the point: it grows with the depth only in perspective.
    const float halfY = camera.orthographic ? camera.ymag : depth * std::tan(0.5f * camera.yfov);
    const float halfX = halfY * float(width) / float(height);
    const float sx = dot(d, right) / halfX, sy = dot(d, camera.up) / halfY;
    return ImagePoint{0.5f * (sx + 1.0f) * float(width), 0.5f * (1.0f - sy) * float(height), depth};
}

void drawParticleTrails(Image& image, float exposure, const Camera& camera,
                        const std::vector<Particle>& particles, const TrailStyle& style) {
    Canvas canvas(image, exposure);
    const auto opacity = [&](size_t i, size_t count) {
        const float f = count > 1 ? float(i) / float(count - 1) : 1.0f;
        return style.oldestOpacity + (1.0f - style.oldestOpacity) * f;
    };
    for (const Particle& particle : particles) {
        const std::vector<Vec3>& trail = particle.trail;
        for (size_t i = 1; i < trail.size(); ++i) {
            const auto a = projectToImage(camera, image.width, image.height, trail[i - 1]);
            const auto b = projectToImage(camera, image.width, image.height, trail[i]);
            if (a && b) {
                canvas.line(*a, *b, style.width, style.colour, opacity(i - 1, trail.size()),
                            opacity(i, trail.size()));
            }
        }
        if (const auto head =
                projectToImage(camera, image.width, image.height, particle.position)) {
            canvas.line(*head, *head, 2.0f * style.headRadius, style.colour, 1.0f, 1.0f);
        }
    }
}

} // namespace ls
