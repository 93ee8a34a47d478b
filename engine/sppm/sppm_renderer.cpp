// SPPM iterations and the gather; see sppm_renderer.h.
#include "sppm/sppm_renderer.h"

#include "core/thread_pool.h"
#include "core/units.h"

namespace ls {

float automaticRadius(const Scene& scene, uint64_t photonsPerPass, float targetPhotons) {
    double area = 0;
    for (const Shape& shape : scene.shapes) {
        for (size_t t = 0; t < shape.triangleCount(); ++t) {
            const uint32_t* i = &shape.indices[3 * t];
            area += 0.5 * length(cross(shape.positions[i[1]] - shape.positions[i[0]],
                                       shape.positions[i[2]] - shape.positions[i[0]]));
        }
    }
    const float diagonal = std::max(1e-3f, scene.bounds.diagonal());
    // Photons land on the surfaces about twice each (interreflection), so the density is roughly
    // 2 N / area; solve pi r^2 density = target.
    const double density =
        2.0 * double(std::max<uint64_t>(1, photonsPerPass)) / std::max(area, 1e-6);
    const auto r = static_cast<float>(std::sqrt(targetPhotons / (kPi * density)));
    return std::clamp(r, 1e-4f * diagonal, 0.05f * diagonal);
}

SppmRenderer::SppmRenderer(const Accel& accel, const Camera& camera, SppmSettings settings)
    : accel_(accel), camera_(camera), settings_(settings) {
    settings_.width = std::max(1, settings_.width);
    settings_.height = std::max(1, settings_.height);
    reset();
}

void SppmRenderer::reset() {
    sum_.assign(size_t(settings_.width) * size_t(settings_.height) * 3, 0.0);
    irradianceSum_.assign(sum_.size(), 0.0);
    iterations_ = 0;
    const float r1 = settings_.initialRadius > 0
                         ? settings_.initialRadius
                         : automaticRadius(accel_.scene(), settings_.photonsPerPass);
    radius2_ = double(r1) * double(r1);
}

void SppmRenderer::setCamera(const Camera& camera) {
    camera_ = camera;
    reset();
}

float SppmRenderer::currentRadius() const {
    return static_cast<float>(std::sqrt(radius2_));
}

SppmRenderer::Gathered SppmRenderer::gather(const VisiblePoint& vp, float radius) const {
    const Vec3 x = vp.surface.position;
    const Vec3 n = vp.surface.geometricNormal;
    const float maxOffset = 0.25f * radius; // leave out photons on other surfaces nearby
    const bool woFront = dot(vp.wo, n) > 0;
    const bool diffuse = vp.lobe == Lobe::Diffuse;
    Gathered g;
    grid_.forEachNear(x, [&](const PhotonDeposit& d) {
        if (std::abs(dot(d.position - x, n)) > maxOffset || (dot(d.wi, n) > 0) != woFront) {
            return;
        }
        g.incident += d.flux;
        if (!diffuse) {
            g.reflected += evaluateLobe(vp.lobe, vp.params, vp.surface, vp.wo, d.wi) * d.flux;
        }
    });
    if (diffuse) {
        g.reflected = g.incident * vp.params.baseColor * kInvPi; // f is constant: apply it once
    }
    return g;
}

void SppmRenderer::consume(const SegmentBatch& batch, ThreadPool& pool) {
    const CameraRays rays(camera_, settings_.width, settings_.height);
    const VisiblePointSettings vps{settings_.width, settings_.height, settings_.maxCameraDepth,
                                   settings_.seed};
    traceVisiblePoints(accel_, rays, vps, batch.pass, pool, points_);

    const float radius = currentRadius();
    grid_.build(batch, radius, settings_.selection);
    const bool withEmission = settings_.selection.selectsAll();
    const float norm = 1.0f / (kPi * radius * radius);
    const int width = settings_.width;
    pool.parallelFor(size_t(settings_.height), [&](size_t row, unsigned) {
        for (int x = 0; x < width; ++x) {
            const size_t pixel = row * size_t(width) + size_t(x);
            const VisiblePoint& vp = points_[pixel];
            Rgb estimate = withEmission ? vp.emitted : Rgb{}, irradiance{};
            if (maxComponent(vp.throughput) > 0) {
                const Gathered g = gather(vp, radius);
                estimate += vp.throughput * g.reflected * norm;
                irradiance = g.incident * norm;
            }
            double* s = &sum_[3 * pixel];
            s[0] += estimate.x, s[1] += estimate.y, s[2] += estimate.z;
            double* e = &irradianceSum_[3 * pixel];
            e[0] += irradiance.x, e[1] += irradiance.y, e[2] += irradiance.z;
        }
    });
    ++iterations_;
    const double k = iterations_;
    radius2_ *= (k + settings_.alpha) / (k + 1.0);
}

Image SppmRenderer::averaged(const std::vector<double>& sum) const {
    Image img(settings_.width, settings_.height);
    const double scale = iterations_ > 0 ? 1.0 / iterations_ : 0.0;
    for (size_t i = 0; i < sum.size(); ++i) {
        img.data[i] = static_cast<float>(sum[i] * scale);
    }
    return img;
}

Image SppmRenderer::image() const { return averaged(sum_); }

Image SppmRenderer::irradiance() const { return averaged(irradianceSum_); }

} // namespace ls
