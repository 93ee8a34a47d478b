// Scene packing for the kernels; see device_scene.h. The emitter weights and photon fluxes follow
// engine/trace/light_sampler.cpp (power-proportional choice, glTF units over kLumensPerWatt).
#include "trace/opencl/device_scene.h"

#include "core/units.h"
#include "trace/environment_light.h"
#include "trace/light_sampler.h"

#include <cmath>
#include <string>

namespace ls {

namespace {

void copy3(float (&to)[3], Vec3 v) {
    to[0] = v.x, to[1] = v.y, to[2] = v.z;
}

// What the kernels cannot render of a material yet (empty: nothing). A scene with such a material
// falls back to Embree, saying why.
std::string unsupportedFeature(const Material& m) {
    if (m.isTextured()) {
        return "textures";
    }
    if (m.alphaMode != AlphaMode::Opaque) {
        return "alpha modes";
    }
    const bool dielectricBase = m.metallic < 1 && m.transmission < 1;
    if (dielectricBase && m.specular > 0) {
        return "the dielectric specular layer over a diffuse base (KHR_materials_specular)";
    }
    if (m.clearcoat > 0 || m.anisotropyStrength > 0) {
        return "clearcoat and anisotropy";
    }
    if (maxComponent(m.attenuation) > 0) {
        return "volume attenuation";
    }
    if (m.transmission > 0 && m.roughness > 0) {
        return "rough transmission";
    }
    return {};
}

DeviceMaterial packMaterial(const Material& m) {
    DeviceMaterial d{};
    copy3(d.baseColor, min(max(m.baseColor, Rgb{}), Rgb{1, 1, 1}));
    d.metallic = std::clamp(m.metallic, 0.0f, 1.0f);
    d.roughness = std::clamp(m.roughness, 0.0f, 1.0f);
    d.transmission = std::clamp(m.transmission, 0.0f, 1.0f);
    d.ior = m.ior;
    d.flags = m.thinWalled ? DeviceMaterial::kThinWalled : 0;
    return d;
}

DeviceEmitter punctualEmitter(const Light& light, LightId id, Vec3 centre, float radius) {
    DeviceEmitter e{};
    e.light = id;
    e.object = kNoId;
    copy3(e.power, light.intensity / kLumensPerWatt);
    copy3(e.p0, light.position);
    copy3(e.normal, light.direction);
    switch (light.type) {
    case LightType::Point:
        e.type = DeviceEmitterType::Point;
        copy3(e.power, light.intensity / kLumensPerWatt * (4.0f * kPi));
        break;
    case LightType::Spot:
        e.type = DeviceEmitterType::Spot;
        e.cosOuter = spotCos(light.outerConeAngle);
        e.rimWidth = spotRimWidth(light);
        copy3(e.power, light.intensity / kLumensPerWatt * (2.0f * kPi * (1.0f - e.cosOuter)));
        break;
    case LightType::Directional: {
        e.type = DeviceEmitterType::Directional;
        const Frame frame(light.direction);
        copy3(e.p0, centre - light.direction * (1.01f * radius));
        copy3(e.e1, frame.t * radius);
        copy3(e.e2, frame.b * radius);
        copy3(e.power, light.intensity / kLumensPerWatt * (kPi * radius * radius));
        break;
    }
    case LightType::Emissive:
    case LightType::Environment:
        break;
    }
    return e;
}

// A map of one colour: photons from every direction through a disc of the bounding sphere's
// radius, carrying the power the host's EnvironmentEmitter computes for it.
DeviceEmitter uniformEnvironmentEmitter(Rgb power, LightId id, Vec3 centre, float radius) {
    DeviceEmitter e{};
    e.type = DeviceEmitterType::UniformEnvironment;
    e.light = id;
    e.object = kNoId;
    copy3(e.p0, centre);
    e.e1[0] = radius;
    copy3(e.power, power);
    return e;
}

} // namespace

DeviceScene::DeviceScene(const Scene& scene) : bvh(scene), escape(scene) {
    for (const Shape& shape : scene.shapes) {
        const Material& material = scene.materials[shape.material];
        if (const std::string feature = unsupportedFeature(material); !feature.empty()) {
            throw UnsupportedOnDevice("the OpenCL kernels do not render " + feature +
                                      " yet (material '" + material.name + "')");
        }
        shapes.push_back({shape.object, shape.material});
    }
    for (const Material& m : scene.materials) {
        materials.push_back(packMaterial(m));
    }
    shading.reserve(bvh.triangles().size());
    for (const FlatTriangle& t : bvh.triangles()) {
        const Shape& shape = scene.shapes[t.shape];
        const Vec3 ng =
            normalize(cross(Vec3{t.e1[0], t.e1[1], t.e1[2]}, Vec3{t.e2[0], t.e2[1], t.e2[2]}));
        DeviceTriangleShading& record = shading.emplace_back();
        record.flat = 1;
        for (int k = 0; k < 3; ++k) {
            // Authored normals that disagree with the winding are turned to the front, as Accel.
            const Vec3 n = shape.normals[shape.indices[3 * size_t(t.triangle) + k]];
            const Vec3 front = dot(n, ng) < 0 ? -n : n;
            record.normals[3 * k] = front.x;
            record.normals[3 * k + 1] = front.y;
            record.normals[3 * k + 2] = front.z;
            record.flat = record.flat && dot(front, ng) > 0.99999f;
        }
    }

    const Vec3 centre = scene.bounds.empty() ? Vec3{} : scene.bounds.centre();
    const float radius = std::max(1e-3f, 0.5f * scene.bounds.diagonal()) * 1.01f;
    std::vector<double> weights;
    for (LightId id = 0; id < scene.lights.size(); ++id) {
        const Light& light = scene.lights[id];
        if (light.type == LightType::Environment) {
            if (!scene.environment.enabled()) {
                continue; // switched off: it keeps its id and emits nothing
            }
            if (scene.environment.map->radiance.size() != 1) {
                throw UnsupportedOnDevice("the OpenCL kernels do not emit environment maps yet, "
                                          "only a uniform environment");
            }
            const Rgb power = EnvironmentEmitter(scene.environment, centre, radius).power();
            emitters.push_back(uniformEnvironmentEmitter(power, id, centre, radius));
            weights.push_back(average(power));
            continue;
        }
        if (light.type != LightType::Emissive) {
            emitters.push_back(punctualEmitter(light, id, centre, radius));
            weights.push_back(average(punctualLightPower(light, radius)));
            continue;
        }
        for (uint32_t shapeIndex : scene.objects[light.object].shapes) {
            const Shape& shape = scene.shapes[shapeIndex];
            const Material& m = scene.materials[shape.material];
            const float sides = m.doubleSided ? 2.0f : 1.0f;
            for (uint32_t tri = 0; tri < shape.triangleCount(); ++tri) {
                const uint32_t* ix = &shape.indices[3 * size_t(tri)];
                const Vec3 p0 = shape.positions[ix[0]];
                const Vec3 e1 = shape.positions[ix[1]] - p0, e2 = shape.positions[ix[2]] - p0;
                const Rgb power =
                    m.emission / kLumensPerWatt * (kPi * sides * 0.5f * length(cross(e1, e2)));
                DeviceEmitter e{};
                e.type = DeviceEmitterType::Triangle;
                e.light = id;
                e.object = shape.object;
                e.doubleSided = m.doubleSided;
                copy3(e.p0, p0);
                copy3(e.e1, e1);
                copy3(e.e2, e2);
                copy3(e.normal, normalize(cross(e1, e2)));
                copy3(e.power, power);
                emitters.push_back(e);
                weights.push_back(average(power));
            }
        }
    }
    // The cumulative table, without the emitters that never emit (as DiscreteDistribution never
    // picks an entry of zero weight).
    double total = 0;
    for (const double w : weights) {
        total += std::max(0.0, w);
    }
    std::vector<DeviceEmitter> kept;
    double running = 0;
    for (size_t i = 0; i < emitters.size(); ++i) {
        if (!(weights[i] > 0) || !(total > 0)) {
            continue;
        }
        running += weights[i];
        emitters[i].pick = static_cast<float>(weights[i] / total);
        emitters[i].cdf = static_cast<float>(running / total);
        kept.push_back(emitters[i]);
    }
    if (!kept.empty()) {
        kept.back().cdf = 2.0f; // u < 1 always lands on an emitter despite float rounding
    }
    emitters = std::move(kept);
}

size_t DeviceScene::bytes() const {
    return bvh.bytes() + shading.size() * sizeof(DeviceTriangleShading) +
           shapes.size() * sizeof(DeviceShape) + materials.size() * sizeof(DeviceMaterial) +
           emitters.size() * sizeof(DeviceEmitter);
}

} // namespace ls
