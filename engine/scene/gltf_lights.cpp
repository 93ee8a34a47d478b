// Punctual and emissive lights; see gltf_lights.h.
#include "scene/gltf_lights.h"

#include "core/units.h"
#include "scene/gltf_values.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace ls::gltf {

namespace {

LightType lightType(const std::string& type, const Diagnostics& diag, std::string_view where) {
    if (type == "point") {
        return LightType::Point;
    }
    if (type == "spot") {
        return LightType::Spot;
    }
    if (type == "directional") {
        return LightType::Directional;
    }
    diag.fail(fmt::format("unknown light type '{}'", type), where);
}

} // namespace

std::optional<Light> punctualLight(const tinygltf::Model& model, const tinygltf::Node& node,
                                   int nodeIndex, const Transform& world, const Diagnostics& diag,
                                   std::string_view where) {
    const tinygltf::Value* link =
        extensionObject(node.extensions, "KHR_lights_punctual", diag, where);
    if (!link) {
        return std::nullopt;
    }
    const size_t index = indexMember(*link, "light", diag, where);
    if (index >= model.lights.size()) {
        diag.fail(fmt::format("bad light reference: light {} does not exist ({} defined)", index,
                              model.lights.size()),
                  where);
    }
    const tinygltf::Light& light = model.lights[index];
    const std::string at = fmt::format("{}, {}", describe("light", index, light.name), where);

    Light out;
    out.name = !light.name.empty()  ? light.name
               : !node.name.empty() ? node.name
                                    : fmt::format("light {}", index);
    out.type = lightType(light.type, diag, at);
    out.gltfNode = nodeIndex;
    requireNumbers(light.color, 0, 3, "color", diag, at);
    const Rgb colour = light.color.empty() ? Rgb{1, 1, 1}
                                           : Rgb{static_cast<float>(light.color[0]),
                                                 static_cast<float>(light.color[1]),
                                                 static_cast<float>(light.color[2])};
    if (std::min({colour.x, colour.y, colour.z}) < 0 || !(light.intensity >= 0) ||
        !std::isfinite(light.intensity) || !(light.range >= 0) || !std::isfinite(light.range)) {
        diag.fail("color, intensity and range must be finite and non-negative", at);
    }
    out.intensity = colour * static_cast<float>(light.intensity);
    out.range = static_cast<float>(light.range);
    out.position = world.point({0, 0, 0});
    if (out.type == LightType::Spot) {
        const double inner = light.spot.innerConeAngle, outer = light.spot.outerConeAngle;
        if (!(inner >= 0 && inner <= outer && outer > 0 && outer <= kPi / 2)) {
            diag.fail(fmt::format("spot cone angles inner {} and outer {} break 0 <= inner < outer "
                                  "<= pi/2",
                                  inner, outer),
                      at);
        }
        if (inner == outer) {
            // Blender writes inner = outer for a spot of blend 0; the specification asks for
            // inner < outer, and the falloff's rim then has no width: a hard edge.
            diag.warn(fmt::format("spot cone angles inner = outer = {}: a hard-edged spot", outer),
                      at);
        }
        out.innerConeAngle = static_cast<float>(inner);
        out.outerConeAngle = static_cast<float>(outer);
    }
    if (out.type != LightType::Point) {
        const std::optional<Vec3> direction = world.direction({0, 0, -1});
        if (!direction) {
            diag.fail("the node's transform collapses the light direction (-Z)", at);
        }
        out.direction = *direction;
    }
    return out;
}

void appendEmissiveLights(Scene& scene) {
    for (size_t id = 0; id < scene.objects.size(); ++id) {
        Object& object = scene.objects[id];
        if (object.light != kNoId) {
            continue; // already a light
        }
        const bool emits = std::any_of(object.shapes.begin(), object.shapes.end(), [&](uint32_t s) {
            return scene.materials[scene.shapes[s].material].isEmissive();
        });
        if (!emits) {
            continue;
        }
        Light light;
        light.name = object.name;
        light.type = LightType::Emissive;
        light.object = static_cast<ObjectId>(id);
        light.gltfNode = object.gltfNode;
        object.light = static_cast<LightId>(scene.lights.size());
        scene.lights.push_back(std::move(light));
    }
}

} // namespace ls::gltf
