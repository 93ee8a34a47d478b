// Photon emission from every kind of light; see light_sampler.h.
#include "trace/light_sampler.h"

#include "accel/alpha_coverage.h"
#include "core/sampling.h"
#include "core/units.h"
#include "shading/material_eval.h"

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

// Mean emitted radiance of a material (nits), with the texture's mean for textured emission.
Rgb meanEmission(const Scene& scene, const Material& m) {
    Rgb e = m.emission;
    if (m.emissiveTexture.present()) {
        e *= scene.textures[size_t(m.emissiveTexture.texture)].average();
    }
    return e;
}

// The share of a triangle that alphaMode leaves (presentShare) at the 16 stratified points of a
// 4 x 4 grid warped as emission samples the triangle: an estimate for the power the light
// reports and for how often the triangle is picked.
float estimatedPresentShare(const Scene& scene, const Shape& shape, uint32_t triangle) {
    if (!needsAlphaFilter(scene.materials[shape.material])) {
        return 1.0f;
    }
    constexpr int kGrid = 4;
    float sum = 0;
    for (int i = 0; i < kGrid; ++i) {
        for (int j = 0; j < kGrid; ++j) {
            const Vec2 b = sampleUniformTriangle((i + 0.5f) / kGrid, (j + 0.5f) / kGrid);
            sum += presentShare(scene, shape, triangle, b.x, b.y);
        }
    }
    return sum / (kGrid * kGrid);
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
            const Rgb radiance = meanEmission(scene, m) / kLumensPerWatt;
            if (!(maxComponent(radiance) > 0)) {
                continue;
            }
            const float sides = m.doubleSided ? 2.0f : 1.0f;
            for (uint32_t t = 0; t < shape.triangleCount(); ++t) {
                const Rgb power = radiance * (kPi * sides * triangleArea(shape, t));
                if (!(average(power) > 0)) {
                    continue;
                }
                // A photon carries the whole triangle's power times the share present where it
                // starts (sampleTriangle), so the pick needs only to stay above zero wherever a
                // part is present: a triangle the estimate finds cut away keeps 1/32 of its
                // power as weight.
                const float present = estimatedPresentShare(scene, shape, t);
                lightPower_[id] += power * present;
                const uint32_t* tri = &shape.indices[3 * size_t(t)];
                Emitter e{.light = id, .type = light.type, .shape = shapeIndex, .triangle = t};
                e.p0 = shape.positions[tri[0]];
                e.e1 = shape.positions[tri[1]] - e.p0;
                e.e2 = shape.positions[tri[2]] - e.p0;
                e.normal = normalize(cross(e.e1, e.e2));
                e.doubleSided = m.doubleSided;
                if (!m.emissiveTexture.present()) {
                    e.uniformPower =
                        m.emission / kLumensPerWatt * (kPi * sides * triangleArea(shape, t));
                }
                emitters_.push_back(e);
                weights.push_back(average(power) * std::max(present, 1.0f / 32));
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
    out.flux = e.uniformPower;
    if (maxComponent(e.uniformPower) <= 0) {
        // Textured emission: the radiance at this point, over the triangle's area and sides.
        SurfaceInteraction si;
        si.position = out.origin;
        si.geometricNormal = si.shadingNormal = e.normal;
        si.uv = shape.texCoord(0, e.triangle, b.x, b.y);
        si.uv1 = shape.texCoord(1, e.triangle, b.x, b.y);
        si.material = shape.material;
        const float sides = e.doubleSided ? 2.0f : 1.0f;
        out.flux = evaluateMaterial(scene_, si).emission / kLumensPerWatt *
                   (kPi * sides * 0.5f * length(cross(e.e1, e.e2)));
    }
    // What alphaMode cuts away of the triangle emits nothing.
    out.flux = out.flux * presentShare(scene_, shape, e.triangle, b.x, b.y);
    return out;
}

} // namespace ls
