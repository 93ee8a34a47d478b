// SPPM iterations and the gather; see sppm_renderer.h.
#include "sppm/sppm_renderer.h"

#include "core/lanes.h"
#include "core/thread_pool.h"
#include "core/units.h"
#include "shading/bump_shadowing.h"

#include <cstring>

namespace ls {

namespace {

// The gather works on kLanes photons at once (core/lanes.h).
constexpr size_t kLanes = PhotonGrid::kLanes;
static_assert(kLanes == lanes::kLanes, "the photon columns are padded for the lane width");
using Lanes = lanes::Floats;
using Mask = lanes::Ints;

Lanes load(const float* v, size_t i) {
    return lanes::load(v + i);
}

float sum(Lanes lanes) {
    float s = 0;
    for (size_t lane = 0; lane < kLanes; ++lane) {
        s += lanes[lane];
    }
    return s;
}

// Calls visit(near, wx, wy, wz, r, g, b) for every kLanes deposits in the runs of `hood`, where
// near marks the lanes of the deposits that count for a gather at x with geometric normal n:
// within `radius` of x, close to its tangent plane (not on another surface nearby) and arriving on
// the side the point is seen from (woFront); wi is theirs, and r, g, b their flux, zero elsewhere.
template <class Visit>
void forEachNearLanes(const PhotonColumns& d, const PhotonGrid::Neighbourhood& hood, Vec3 x, Vec3 n,
                      float radius, bool woFront, Visit&& visit) {
    const auto lanes = [](float f) { return Lanes{} + f; };
    const Lanes px = lanes(x.x), py = lanes(x.y), pz = lanes(x.z);
    const Lanes nx = lanes(n.x), ny = lanes(n.y), nz = lanes(n.z);
    const Lanes r2 = lanes(radius * radius), maxOffset = lanes(0.25f * radius);
    const Mask front = Mask{} - (woFront ? 1 : 0);
    Mask laneIndex;
    for (size_t lane = 0; lane < kLanes; ++lane) {
        laneIndex[lane] = int32_t(lane);
    }
    const float *dx = d.x.data(), *dy = d.y.data(), *dz = d.z.data();
    const float *dwx = d.wx.data(), *dwy = d.wy.data(), *dwz = d.wz.data();
    const float *dr = d.r.data(), *dg = d.g.data(), *db = d.b.data();
    for (int k = 0; k < hood.runCount; ++k) {
        const PhotonGrid::Run run = hood.runs[k];
        for (uint32_t i = run.begin; i < run.end; i += kLanes) {
            const Lanes vx = load(dx, i) - px, vy = load(dy, i) - py, vz = load(dz, i) - pz;
            const Lanes offset = vx * nx + vy * ny + vz * nz;
            const Lanes wx = load(dwx, i), wy = load(dwy, i), wz = load(dwz, i);
            const Mask near =
                (laneIndex < int32_t(run.end - i)) & (vx * vx + vy * vy + vz * vz <= r2) &
                (lanes::abs(offset) <= maxOffset) & ((wx * nx + wy * ny + wz * nz > 0) == front);
            visit(near, wx, wy, wz, near ? load(dr, i) : Lanes{}, near ? load(dg, i) : Lanes{},
                  near ? load(db, i) : Lanes{});
        }
    }
}

} // namespace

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
    previewImage_ = previewIrradiance_ = Image();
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

SppmRenderer::Gathered SppmRenderer::gather(const VisiblePoint& vp, float radius,
                                            const PhotonGrid::Neighbourhood& hood) const {
    const Vec3 n = vp.surface.geometricNormal, ns = vp.surface.shadingNormal;
    const bool woFront = dot(vp.wo, n) > 0;
    const bool constant = isConstantLobe(vp.choice.lobe, vp.params);
    // A photon's flux per unit area is an integral of L_i |wi.ng|, the light the geometric
    // surface receives; the reflection integral wants wi.ns (Veach 1997, section 5.3). With a
    // shading normal that is not the geometric one (interpolated or normal-mapped), each photon's
    // reflected share is scaled by (wi.ns) / |wi.ng|, and light from below the shading hemisphere
    // of the side seen reflects nothing (as in pbrt-v4 and Cycles); the incident flux
    // (irradiance) is not scaled.
    const bool bent = dot(n, ns) < 1.0f - 1e-6f;
    const float side = dot(vp.wo, ns) > 0 ? 1.0f : -1.0f;
    const Lanes nsx = Lanes{} + side * ns.x, nsy = Lanes{} + side * ns.y;
    const Lanes nsz = Lanes{} + side * ns.z;
    const Lanes ngx = Lanes{} + n.x, ngy = Lanes{} + n.y, ngz = Lanes{} + n.z;
    // A diffuse lobe on a normal map is also shadowed by bumpShadowing, per photon.
    const bool bumped = vp.choice.lobe == Lobe::Diffuse && isBumped(vp.surface);
    const Vec3 n0 = side * vp.surface.unmappedNormal;
    const Lanes n0x = Lanes{} + n0.x, n0y = Lanes{} + n0.y, n0z = Lanes{} + n0.z;
    const float tilt = std::max(1e-6f, dot(n0, side * ns));
    const auto cosineRatio = [&](Lanes wx, Lanes wy, Lanes wz) {
        const Lanes cs = wx * nsx + wy * nsy + wz * nsz;
        const Lanes cg = lanes::abs(wx * ngx + wy * ngy + wz * ngz);
        const Lanes ratio = cs > 0 ? cs / (cg > 1e-6f ? cg : Lanes{} + 1e-6f) : Lanes{};
        if (!bumped) {
            return ratio;
        }
        const Lanes c0 = wx * n0x + wy * n0y + wz * n0z;
        return ratio * terminatorSmoothing(c0 / ((cs > 1e-6f ? cs : Lanes{} + 1e-6f) * tilt));
    };
    Lanes r{}, g{}, b{}, rs{}, gs{}, bs{};
    Gathered gathered;
    forEachNearLanes(grid_.deposits(), hood, vp.surface.position, n, radius, woFront,
                     [&](Mask near, Lanes wx, Lanes wy, Lanes wz, Lanes fr, Lanes fg, Lanes fb) {
                         r += fr, g += fg, b += fb;
                         if (bent || bumped) {
                             const Lanes ratio = cosineRatio(wx, wy, wz);
                             fr *= ratio, fg *= ratio, fb *= ratio;
                         }
                         if (constant) { // f is applied once, below
                             rs += fr, gs += fg, bs += fb;
                             return;
                         }
                         for (size_t lane = 0; lane < kLanes; ++lane) {
                             if (near[lane]) {
                                 gathered.reflected +=
                                     evaluateLobe(vp.choice, vp.params, vp.surface, vp.wo,
                                                  {wx[lane], wy[lane], wz[lane]}) *
                                     Rgb{fr[lane], fg[lane], fb[lane]};
                             }
                         }
                     });
    gathered.incident = {sum(r), sum(g), sum(b)};
    if (constant) {
        gathered.reflected = Rgb{sum(rs), sum(gs), sum(bs)} *
                             evaluateLobe(vp.choice, vp.params, vp.surface, vp.wo, vp.wo);
    }
    return gathered;
}

template <class Out>
void SppmRenderer::estimate(const std::vector<VisiblePoint>& points, int width, int height,
                            float radius, ThreadPool& pool, Out&& out,
                            const std::atomic<bool>* abandon) const {
    const bool withEmission = settings_.selection.selectsAll();
    const float norm = 1.0f / (kPi * radius * radius);
    // Tiles of pixels, whose visible points mostly share a few neighbourhoods of the grid.
    constexpr int kTile = 8;
    const int tilesX = (width + kTile - 1) / kTile, tilesY = (height + kTile - 1) / kTile;
    pool.parallelFor(size_t(tilesX) * size_t(tilesY), [&](size_t tile, unsigned) {
        if (abandon && abandon->load(std::memory_order_relaxed)) {
            return;
        }
        PhotonGrid::NeighbourhoodCache hoods;
        const int x0 = int(tile % size_t(tilesX)) * kTile, y0 = int(tile / size_t(tilesX)) * kTile;
        for (int y = y0; y < std::min(height, y0 + kTile); ++y) {
            for (int x = x0; x < std::min(width, x0 + kTile); ++x) {
                const VisiblePoint& vp = points[size_t(y) * size_t(width) + size_t(x)];
                Rgb radiance = withEmission ? vp.emitted : Rgb{}, irradiance{};
                if (maxComponent(vp.throughput) > 0) {
                    const Gathered g = gather(vp, radius, hoods.get(grid_, vp.surface.position));
                    radiance += vp.throughput * g.reflected * (norm / vp.coverage);
                    irradiance = g.incident * (norm / vp.coverage);
                }
                out(x, y, radiance, irradiance);
            }
        }
    });
}

void SppmRenderer::consume(const SegmentBatch& batch, ThreadPool& pool) {
    gatherPass(batch, pool);
    commitPass();
}

bool SppmRenderer::gatherPass(const SegmentBatch& batch, ThreadPool& pool,
                              const std::atomic<bool>* abandon) {
    const auto abandoned = [&] { return abandon && abandon->load(); };
    const CameraRays rays(camera_, settings_.width, settings_.height);
    const VisiblePointSettings vps{settings_.width, settings_.height, settings_.maxCameraDepth,
                                   settings_.seed};
    traceVisiblePoints(accel_, rays, vps, batch.pass, pool, points_);
    if (abandoned()) {
        return false;
    }
    const float radius = currentRadius();
    grid_.build(batch, radius, settings_.selection, pool);
    passRadiance_.resize(sum_.size());
    passIrradiance_.resize(sum_.size());
    estimate(
        points_, settings_.width, settings_.height, radius, pool,
        [&](int x, int y, Rgb radiance, Rgb irradiance) {
            const size_t i = 3 * (size_t(y) * size_t(settings_.width) + size_t(x));
            passRadiance_[i] = radiance.x, passRadiance_[i + 1] = radiance.y,
            passRadiance_[i + 2] = radiance.z;
            passIrradiance_[i] = irradiance.x, passIrradiance_[i + 1] = irradiance.y,
            passIrradiance_[i + 2] = irradiance.z;
        },
        abandon);
    return !abandoned();
}

void SppmRenderer::commitPass() {
    for (size_t i = 0; i < sum_.size(); ++i) {
        sum_[i] += passRadiance_[i];
        irradianceSum_[i] += passIrradiance_[i];
    }
    ++iterations_;
    const double k = iterations_;
    radius2_ *= (k + settings_.alpha) / (k + 1.0);
    previewImage_ = previewIrradiance_ = Image();
}

void SppmRenderer::preview(const SegmentBatch& batch, ThreadPool& pool, int stride) {
    const int width = settings_.width, height = settings_.height;
    const int w = std::max(1, width / stride), h = std::max(1, height / stride);
    const CameraRays rays(camera_, w, h);
    const VisiblePointSettings vps{w, h, settings_.maxCameraDepth, settings_.seed};
    std::vector<VisiblePoint> points;
    traceVisiblePoints(accel_, rays, vps, batch.pass, pool, points);
    const float radius = currentRadius();
    grid_.build(batch, radius, settings_.selection, pool);
    Image image(width, height), irradiance(width, height);
    estimate(points, w, h, radius, pool, [&](int x, int y, Rgb l, Rgb e) {
        // The block of full-size pixels this preview pixel covers.
        for (int j = y * height / h; j < (y + 1) * height / h; ++j) {
            for (int i = x * width / w; i < (x + 1) * width / w; ++i) {
                float* p = &image.data[3 * (size_t(j) * size_t(width) + size_t(i))];
                p[0] = l.x, p[1] = l.y, p[2] = l.z;
                float* q = &irradiance.data[3 * (size_t(j) * size_t(width) + size_t(i))];
                q[0] = e.x, q[1] = e.y, q[2] = e.z;
            }
        }
    });
    previewImage_ = std::move(image);
    previewIrradiance_ = std::move(irradiance);
}

Image SppmRenderer::averaged(const std::vector<double>& sum) const {
    Image img(settings_.width, settings_.height);
    const double scale = iterations_ > 0 ? 1.0 / iterations_ : 0.0;
    for (size_t i = 0; i < sum.size(); ++i) {
        img.data[i] = static_cast<float>(sum[i] * scale);
    }
    return img;
}

Image SppmRenderer::image() const {
    return showsPreview() ? previewImage_ : averaged(sum_);
}

Image SppmRenderer::irradiance() const {
    return showsPreview() ? previewIrradiance_ : averaged(irradianceSum_);
}

} // namespace ls
