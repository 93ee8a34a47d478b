// Photon emission from every kind of light; see light_sampler.h.
#include "trace/light_sampler.h"

#include "accel/alpha_coverage.h"
#include "core/sampling.h"
#include "core/units.h"

namespace ls {

float spotCos(float angle) {
    return std::cos(std::clamp(angle, 0.0f, kPi / 2));
}

float spotRimWidth(const Light& light) {
    const float cosOuter = spotCos(light.outerConeAngle);
    return std::max(spotCos(light.innerConeAngle) - cosOuter, std::min(1e-3f, 1.0f - cosOuter));
}

namespace {

// glTF KHR_lights_punctual spot falloff for the cosine of the angle to the axis: linear in the
// cosine across the rim, then squared.
float spotAttenuation(const Light& light, float cosTheta) {
    const float cosOuter = spotCos(light.outerConeAngle), width = spotRimWidth(light);
    if (!(width > 0)) {
        return cosTheta >= cosOuter ? 1.0f : 0.0f;
    }
    const float t = std::clamp((cosTheta - cosOuter) / width, 0.0f, 1.0f);
    return t * t;
}

float triangleArea(const Shape& shape, uint32_t triangle) {
    const uint32_t* t = &shape.indices[3 * size_t(triangle)];
    return 0.5f * length(cross(shape.positions[t[1]] - shape.positions[t[0]],
                               shape.positions[t[2]] - shape.positions[t[0]]));
}

// Emitted radiance (nits) at barycentrics b of a shape's triangle, times the share of the surface
// that alphaMode leaves there (what is cut away emits nothing).
Rgb emittedRadiance(const Scene& scene, const Shape& shape, uint32_t triangle, Vec2 b) {
    const Material& m = scene.materials[shape.material];
    Rgb radiance = m.emission;
    if (m.emissiveTexture.present()) { // as evaluateMaterial reads it
        const auto t =
            sampleTexture(scene.textures, m.emissiveTexture, shape.texCoord(0, triangle, b.x, b.y),
                          shape.texCoord(1, triangle, b.x, b.y));
        radiance *= Rgb{t.r, t.g, t.b};
    }
    return radiance * presentShare(scene, shape, triangle, b.x, b.y);
}

// A triangle's mean emitted radiance (nits): exact without an emissive texture or alpha, else
// the mean of emittedRadiance at the 16 stratified points of a 4 x 4 grid warped as emission
// samples the triangle. An estimate for the power the light reports and for how often the
// triangle is picked; photons carry the radiance where they start.
Rgb estimatedRadiance(const Scene& scene, const Shape& shape, uint32_t triangle) {
    const Material& m = scene.materials[shape.material];
    if (!m.emissiveTexture.present() && !needsAlphaFilter(m)) {
        return m.emission;
    }
    constexpr int kGrid = 4;
    Rgb sum{};
    for (int i = 0; i < kGrid; ++i) {
        for (int j = 0; j < kGrid; ++j) {
            sum += emittedRadiance(scene, shape, triangle,
                                   sampleUniformTriangle((i + 0.5f) / kGrid, (j + 0.5f) / kGrid));
        }
    }
    return sum / float(kGrid * kGrid);
}

} // namespace

Rgb punctualLightPower(const Light& light, float sceneRadius) {
    const Rgb radiometric = light.intensity / kLumensPerWatt;
    switch (light.type) {
    case LightType::Point:
        return radiometric * (4.0f * kPi);
    case LightType::Spot: {
        // Integral of the falloff over the sphere: full inside the rim, t^2 (mean 1/3) across it.
        const float width = spotRimWidth(light);
        return radiometric *
               (2.0f * kPi * ((1.0f - spotCos(light.outerConeAngle)) - width + width / 3.0f));
    }
    case LightType::Directional:
        return radiometric * (kPi * sceneRadius * sceneRadius);
    case LightType::Emissive:
    case LightType::Environment:
        break;
    }
    return {};
}

LightSampler::LightSampler(const Scene& scene) : scene_(scene) {
    sceneCentre_ = scene.bounds.empty() ? Vec3{} : scene.bounds.centre();
    sceneRadius_ = std::max(1e-3f, 0.5f * scene.bounds.diagonal()) * 1.01f;
    lightPower_.assign(scene.lights.size(), Rgb{});
    std::vector<double> weights;
    for (LightId id = 0; id < scene.lights.size(); ++id) {
        const Light& light = scene.lights[id];
        if (light.type == LightType::Environment) {
            environment_ = EnvironmentEmitter(scene.environment, sceneCentre_, sceneRadius_);
            lightPower_[id] = environment_.power();
            emitters_.push_back(Emitter{.light = id, .type = light.type});
            weights.push_back(average(lightPower_[id]));
            continue;
        }
        if (light.type != LightType::Emissive) {
            lightPower_[id] = punctualLightPower(light, sceneRadius_);
            emitters_.push_back(Emitter{.light = id, .type = light.type});
            weights.push_back(average(lightPower_[id]));
            continue;
        }
        for (uint32_t shapeIndex : scene.objects[light.object].shapes) {
            const Shape& shape = scene.shapes[shapeIndex];
            const Material& m = scene.materials[shape.material];
            const float sides = m.doubleSided ? 2.0f : 1.0f;
            for (uint32_t t = 0; t < shape.triangleCount(); ++t) {
                const float toPower = kPi * sides * triangleArea(shape, t) / kLumensPerWatt;
                // The power at the emission factor alone: texels and alpha only take from it.
                const Rgb full = m.emission * toPower;
                if (!(average(full) > 0)) {
                    continue;
                }
                // A photon carries the radiance where it starts (sampleTriangle), so the pick only
                // needs to stay above zero wherever the triangle emits: one that the estimate
                // finds dark keeps 1/32 of its full power as weight.
                const Rgb estimate = estimatedRadiance(scene, shape, t) * toPower;
                lightPower_[id] += estimate;
                const uint32_t* tri = &shape.indices[3 * size_t(t)];
                Emitter e{.light = id, .type = light.type, .shape = shapeIndex, .triangle = t};
                e.p0 = shape.positions[tri[0]];
                e.e1 = shape.positions[tri[1]] - e.p0;
                e.e2 = shape.positions[tri[2]] - e.p0;
                e.normal = normalize(cross(e.e1, e.e2));
                e.doubleSided = m.doubleSided;
                e.radianceToPower = toPower;
                emitters_.push_back(e);
                weights.push_back(std::max(average(estimate), average(full) / 32));
            }
        }
    }
    for (const Rgb& p : lightPower_) {
        totalPower_ += p;
    }
    distribution_ = DiscreteDistribution(weights);
    if (distribution_.empty()) {
        emitters_.clear();
    }
}

PhotonEmission LightSampler::sample(const float u[6]) const {
    const size_t index = distribution_.sample(u[0]);
    const Emitter& e = emitters_[index];
    const float pick = static_cast<float>(distribution_.probability(index));
    PhotonEmission emission = e.type == LightType::Environment ? environment_.sample(u)
                              : e.type == LightType::Emissive
                                  ? sampleTriangle(e, u)
                                  : samplePunctual(scene_.lights[e.light], u);
    emission.flux = emission.flux / pick;
    emission.light = e.light;
    return emission;
}

PhotonEmission LightSampler::samplePunctual(const Light& light, const float u[6]) const {
    PhotonEmission out;
    const Rgb radiometric = light.intensity / kLumensPerWatt;
    switch (light.type) {
    case LightType::Point:
        out.origin = light.position;
        out.direction = sampleUniformSphere(u[1], u[2]);
        out.flux = radiometric * (4.0f * kPi);
        break;
    case LightType::Spot: {
        const float cosOuter = spotCos(light.outerConeAngle);
        const Vec3 local = sampleUniformCone(u[1], u[2], cosOuter);
        out.origin = light.position;
        out.direction = Frame(light.direction).toWorld(local);
        out.flux = radiometric * (spotAttenuation(light, local.z) * 2.0f * kPi * (1.0f - cosOuter));
        break;
    }
    case LightType::Directional: {
        const Frame frame(light.direction);
        const Vec2 d = sampleUniformDisc(u[1], u[2]);
        out.origin = sceneCentre_ - light.direction * (1.01f * sceneRadius_) +
                     (frame.t * d.x + frame.b * d.y) * sceneRadius_;
        out.direction = light.direction;
        out.flux = radiometric * (kPi * sceneRadius_ * sceneRadius_);
        break;
    }
    case LightType::Emissive:
    case LightType::Environment:
        break;
    }
    return out;
}

PhotonEmission LightSampler::sampleTriangle(const Emitter& e, const float u[6]) const {
    const Vec2 b = sampleUniformTriangle(u[1], u[2]);
    PhotonEmission out;
    out.origin = e.p0 + e.e1 * b.x + e.e2 * b.y;
    out.surfaceNormal = e.normal;
    if (e.doubleSided && u[5] < 0.5f) {
        out.surfaceNormal = -e.normal;
    }
    out.direction = Frame(out.surfaceNormal).toWorld(sampleCosineHemisphere(u[3], u[4]));
    const Shape& shape = scene_.shapes[e.shape];
    out.object = shape.object;
    // The radiance at this point, as if the whole triangle emitted it.
    out.flux = emittedRadiance(scene_, shape, e.triangle, b) * e.radianceToPower;
    return out;
}

} // namespace ls
