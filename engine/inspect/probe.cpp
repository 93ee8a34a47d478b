// Probe gathering and read-outs; see probe.h.
#include "inspect/probe.h"

#include "core/units.h"

#include <algorithm>
#include <stdexcept>

namespace ls {

namespace {

void checkRadius(float r) {
    if (!(r > 0) || !std::isfinite(r)) {
        throw std::invalid_argument("probe radius must be a positive number of metres");
    }
}

ProbeShape validated(ProbeShape shape) {
    if (auto* disc = std::get_if<DiscProbe>(&shape)) {
        checkRadius(disc->radius);
        if (!isFinite(disc->centre) || !isFinite(disc->normal) || !(length(disc->normal) > 0)) {
            throw std::invalid_argument("disc probe needs a finite centre and a non-zero normal");
        }
        disc->normal = normalize(disc->normal);
    } else {
        const auto& sphere = std::get<SphereProbe>(shape);
        checkRadius(sphere.radius);
        if (!isFinite(sphere.centre)) {
            throw std::invalid_argument("sphere probe needs a finite centre");
        }
    }
    return shape;
}

// Whether the segment [a, b] passes within r of c.
bool segmentHitsSphere(Vec3 a, Vec3 b, Vec3 c, float r) {
    const Vec3 ab = b - a;
    const float len2 = dot(ab, ab);
    const float t = len2 > 0 ? std::clamp(dot(c - a, ab) / len2, 0.0f, 1.0f) : 0.0f;
    const Vec3 closest = a + ab * t - c;
    return dot(closest, closest) <= r * r;
}

// Signed distance of `p` from the disc's plane, with points within rounding of the plane put
// behind it. A disc flush on a surface then gets every photon once, as it would 1 mm above it:
// light arriving from the front ends on the plane (counted at the front), light reflected off
// the surface starts on it (counted at the back), light transmitted through it is not counted
// again.
float planeSide(Vec3 p, const DiscProbe& d) {
    const Vec3 offset = p - d.centre;
    const float s = dot(offset, d.normal);
    const float scale = std::max({1.0f, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
    return std::abs(s) <= 1e-5f * scale ? -0.0f : s;
}

bool segmentHitsDisc(Vec3 a, Vec3 b, const DiscProbe& d) {
    const float sa = planeSide(a, d), sb = planeSide(b, d);
    if ((sa > 0) == (sb > 0) || sa == sb) {
        return false; // does not cross the plane
    }
    const bool arrivesAtFront = sa > 0; // travels from the normal's side through the plane
    if ((d.side == DiscSide::Front && !arrivesAtFront) ||
        (d.side == DiscSide::Back && arrivesAtFront)) {
        return false;
    }
    const Vec3 p = a + (b - a) * (sa / (sa - sb)) - d.centre;
    return dot(p, p) <= d.radius * d.radius;
}

} // namespace

Probe::Probe(ProbeShape shape, Selection selection, int resolution)
    : shape_(validated(shape)), selection_(std::move(selection)), layout_(resolution) {
    reset();
}

void Probe::reset() {
    flux_.assign(size_t(layout_.texelCount()) * 3, 0.0);
    luminance2_.assign(layout_.texelCount(), 0.0);
    count_.assign(layout_.texelCount(), 0);
    kept_.assign(layout_.texelCount(), KeptPhoton{});
    passes_ = 0;
    photonsEmitted_ = 0;
}

float Probe::crossSection() const {
    const float r = std::visit([](const auto& s) { return s.radius; }, shape_);
    return kPi * r * r;
}

bool Probe::gathers(const Segment& s) const {
    if (const auto* disc = std::get_if<DiscProbe>(&shape_)) {
        return segmentHitsDisc(s.start(), s.end(), *disc);
    }
    const auto& sphere = std::get<SphereProbe>(shape_);
    return segmentHitsSphere(s.start(), s.end(), sphere.centre, sphere.radius);
}

void Probe::consume(const SegmentBatch& batch, ThreadPool&) {
    const Vec3 centre = std::visit([](const auto& s) { return s.centre; }, shape_);
    // The current photon's luminance flux per texel it reached; a photon's segments are
    // consecutive in a batch, so its samples are complete when the next photon starts.
    std::vector<std::pair<uint32_t, double>> photonSamples;
    uint64_t photonKey = ~uint64_t(0);
    const auto endPhoton = [&] {
        for (const auto& [t, l] : photonSamples) {
            luminance2_[t] += l * l;
        }
        photonSamples.clear();
    };
    // Serial in batch order: "last arrived" then means the same photon for any thread count.
    batch.forEachSegment([&](const Segment& s) {
        if (s.photon() != photonKey) {
            endPhoton();
            photonKey = s.photon();
        }
        if (!gathers(s) || !selection_.accepts(s)) {
            return;
        }
        Vec3 direction = normalize(centre - s.start());
        if (!(dot(direction, direction) > 0)) {
            direction = normalize(s.end() - s.start()); // starts at the centre itself
        }
        const uint32_t t = layout_.texel(direction);
        const Rgb f = s.flux();
        flux_[3 * t] += f.x, flux_[3 * t + 1] += f.y, flux_[3 * t + 2] += f.z;
        const auto sample = std::find_if(photonSamples.begin(), photonSamples.end(),
                                         [t](const auto& ts) { return ts.first == t; });
        if (sample == photonSamples.end()) {
            photonSamples.emplace_back(t, double(luminance(f)));
        } else {
            sample->second += double(luminance(f));
        }
        ++count_[t];
        KeptPhoton& k = kept_[t];
        k.valid = true;
        k.light = s.light();
        k.history = s.history();
        k.stored = s.stored();
        for (int i = 0; i < k.stored; ++i) {
            k.objects[i] = s.object(i);
            k.positions[i] = s.position(i);
            k.fluxes[i] = s.fluxAt(i);
        }
        k.flux = f;
        k.direction = direction;
        k.pass = batch.pass;
        k.photon = s.photon();
    });
    endPhoton();
    ++passes_;
    photonsEmitted_ += batch.photonCount;
}

Rgb Probe::texelFlux(uint32_t texel) const {
    if (passes_ == 0) {
        return {};
    }
    const double* f = &flux_[3 * size_t(texel)];
    return Rgb{float(f[0]), float(f[1]), float(f[2])} / float(passes_);
}

float Probe::projectedArea(uint32_t texel) const {
    if (const auto* disc = std::get_if<DiscProbe>(&shape_)) {
        // Clamp grazing texels so their radiance stays finite.
        return crossSection() *
               std::max(0.01f, std::abs(dot(layout_.direction(texel), disc->normal)));
    }
    return crossSection();
}

Rgb Probe::radiance(uint32_t texel) const {
    return texelFlux(texel) / (projectedArea(texel) * layout_.solidAngle(texel));
}

float Probe::radianceStandardError(uint32_t texel) const {
    if (passes_ == 0 || photonsEmitted_ == 0) {
        return 0;
    }
    // Each photon's contribution X is independent; per pass Var(sum) = sum X^2 - (sum X)^2 / N.
    const double* f = &flux_[3 * size_t(texel)];
    const double s1 = luminance(Rgb{float(f[0]), float(f[1]), float(f[2])});
    const double variance = std::max(0.0, luminance2_[texel] - s1 * s1 / double(photonsEmitted_));
    const double se = std::sqrt(variance) / passes_;
    return float(se / (projectedArea(texel) * layout_.solidAngle(texel)));
}

std::vector<Rgb> Probe::filteredRadiance() const {
    std::vector<Rgb> raw(layout_.texelCount());
    for (uint32_t t = 0; t < raw.size(); ++t) {
        raw[t] = radiance(t);
    }
    std::vector<Rgb> out(raw.size());
    constexpr float kWeights[3] = {1, 2, 1};
    for (uint32_t t = 0; t < raw.size(); ++t) {
        Rgb sum{};
        float weight = 0;
        for (int dj = -1; dj <= 1; ++dj) {
            for (int di = -1; di <= 1; ++di) {
                const float w = kWeights[di + 1] * kWeights[dj + 1];
                const Vec3 d = layout_.direction(t, 0.5f + float(di), 0.5f + float(dj));
                sum += raw[layout_.texel(d)] * w;
                weight += w;
            }
        }
        out[t] = sum / weight;
    }
    return out;
}

Rgb Probe::totalFlux() const {
    if (passes_ == 0) {
        return {};
    }
    double sum[3] = {};
    for (size_t t = 0; t < count_.size(); ++t) {
        for (int c = 0; c < 3; ++c) {
            sum[c] += flux_[3 * t + size_t(c)];
        }
    }
    return Rgb{float(sum[0]), float(sum[1]), float(sum[2])} / float(passes_);
}

Rgb Probe::irradiance() const {
    return totalFlux() / crossSection();
}

} // namespace ls
