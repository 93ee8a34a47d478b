// Particle trails over an image: projection is the exact inverse of the camera's rays, a trail
// is drawn where its points project, in the trail colour at the particle and fading towards the
// oldest point, blended in display space over the background, and nothing is drawn elsewhere.
#include "core/units.h"
#include "inspect/particle_preview.h"
#include "sppm/camera_rays.h"

#include <gtest/gtest.h>

namespace ls {
namespace {

Camera obliqueCamera() {
    Camera camera;
    camera.position = {0.3f, 1.2f, 3.5f};
    camera.forward = normalize(Vec3{-0.1f, -0.2f, -1});
    camera.up = normalize(cross(cross(camera.forward, Vec3{0, 1, 0}), camera.forward));
    camera.yfov = 0.8f;
    return camera;
}

TEST(ParticlePreview, ProjectionInvertsTheCameraRays) {
    const Camera camera = obliqueCamera();
    const CameraRays rays(camera, 64, 48);
    for (const auto& [x, y] :
         {std::pair{0.5f, 0.5f}, {10.25f, 40.0f}, {32.0f, 24.0f}, {63.5f, 1}}) {
        const Ray ray = rays.ray(x, y);
        const auto p = projectToImage(camera, 64, 48, ray.origin + ray.direction * 2.5f);
        ASSERT_TRUE(p.has_value());
        EXPECT_NEAR(p->x, x, 1e-3f);
        EXPECT_NEAR(p->y, y, 1e-3f);
        EXPECT_NEAR(p->depth, 2.5f * dot(ray.direction, camera.forward), 1e-4f);
    }
    EXPECT_FALSE(projectToImage(camera, 64, 48, camera.position - camera.forward).has_value())
        << "behind the camera";
}

TEST(ParticlePreview, TrailIsDrawnWhereItProjectsFadingTowardsItsOldestPoint) {
    const Camera camera = obliqueCamera();
    constexpr int kW = 64, kH = 48;
    const CameraRays rays(camera, kW, kH);
    const auto at = [&](float x, float y) {
        const Ray r = rays.ray(x, y);
        return r.origin + r.direction * 3.0f;
    };
    // A trail from pixel (10.5, 20.5) to (50.5, 20.5); the particle is at its end.
    Particle particle;
    particle.trail = {at(10.5f, 20.5f), at(30.5f, 20.5f), at(50.5f, 20.5f)};
    particle.position = particle.trail.back();
    // A grey background shown at display value 0.5 with exposure +1 EV.
    constexpr float kExposure = 1.0f;
    const float scale = kLumensPerWatt * std::exp2(kExposure);
    Image image(kW, kH);
    std::fill(image.data.begin(), image.data.end(), 0.5f / scale);
    const TrailStyle style;
    drawParticleTrails(image, kExposure, camera, {particle}, style);
    const auto shown = [&](int x, int y) { return image.at(x, y) * scale; };

    // At the particle: the trail colour itself.
    EXPECT_NEAR(shown(50, 20).x, style.colour.x, 1e-4f);
    EXPECT_NEAR(shown(50, 20).z, style.colour.z, 1e-4f);
    // Along the line the opacity rises from oldestOpacity to 1: blend = 0.5 (1 - a) + colour a.
    for (const int x : {12, 20, 40, 46}) { // not 30: both segments cover it
        const float t = (float(x) + 0.5f - 10.5f) / 40.0f;
        const float alpha = style.oldestOpacity + (1 - style.oldestOpacity) * t;
        EXPECT_NEAR(shown(x, 20).z, 0.5f * (1 - alpha) + style.colour.z * alpha, 0.02f)
            << "x " << x;
    }
    // Away from the trail the background is untouched.
    for (int y = 0; y < kH; ++y) {
        for (int x = 0; x < kW; ++x) {
            if (std::abs(y - 20) > 3 || x < 7 || x > 54) {
                ASSERT_NEAR(shown(x, y).z, 0.5f, 1e-5f) << x << "," << y;
            }
        }
    }
}

} // namespace
} // namespace ls
