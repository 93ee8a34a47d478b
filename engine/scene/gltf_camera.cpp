// Camera conversion; see gltf_camera.h.
#include "scene/gltf_camera.h"

#include "core/units.h"

#include <cmath>
#include <fmt/format.h>

namespace ls::gltf {

std::optional<Camera> nodeCamera(const tinygltf::Model& model, const tinygltf::Node& node,
                                 const Transform& world, const Diagnostics& diag,
                                 std::string_view where) {
    if (static_cast<size_t>(node.camera) >= model.cameras.size()) {
        diag.fail(fmt::format("camera {} does not exist", node.camera), where);
    }
    const tinygltf::Camera& camera = model.cameras[static_cast<size_t>(node.camera)];
    const std::string at = fmt::format(
        "{}, {}", describe("camera", static_cast<size_t>(node.camera), camera.name), where);
    if (camera.type == "orthographic") {
        diag.warn("orthographic cameras are not supported; skipped", at);
        return std::nullopt;
    }
    if (camera.type != "perspective") {
        diag.fail(fmt::format("unknown camera type '{}'", camera.type), at);
    }
    const tinygltf::PerspectiveCamera& lens = camera.perspective;
    if (!(lens.yfov > 0 && lens.yfov < kPi) || !(lens.znear > 0) || !std::isfinite(lens.znear) ||
        !(lens.aspectRatio >= 0) || !std::isfinite(lens.aspectRatio)) {
        diag.fail(fmt::format("invalid perspective (yfov {}, znear {}, aspectRatio {})", lens.yfov,
                              lens.znear, lens.aspectRatio),
                  at);
    }
    const std::optional<Vec3> forward = world.direction({0, 0, -1});
    const std::optional<Vec3> up = world.direction({0, 1, 0});
    const Vec3 orthogonalUp =
        forward && up ? normalize(*up - *forward * dot(*up, *forward)) : Vec3{};
    if (!isUnitVector(orthogonalUp)) {
        diag.fail("the node's transform collapses the camera's view or up direction", at);
    }
    Camera out;
    out.name = !camera.name.empty() ? camera.name
               : !node.name.empty() ? node.name
                                    : fmt::format("camera {}", node.camera);
    out.position = world.point({0, 0, 0});
    out.forward = *forward;
    out.up = orthogonalUp;
    out.yfov = static_cast<float>(lens.yfov);
    out.aspectRatio = static_cast<float>(lens.aspectRatio);
    out.znear = static_cast<float>(lens.znear);
    return out;
}

} // namespace ls::gltf
