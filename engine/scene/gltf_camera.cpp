// Camera conversion; see gltf_camera.h.
#include "scene/gltf_camera.h"

#include "core/units.h"

#include <cmath>
#include <fmt/format.h>

namespace ls::gltf {

Camera nodeCamera(const tinygltf::Model& model, const tinygltf::Node& node, const Transform& world,
                  const Diagnostics& diag, std::string_view where) {
    if (static_cast<size_t>(node.camera) >= model.cameras.size()) {
        diag.fail(fmt::format("camera {} does not exist", node.camera), where);
    }
    const tinygltf::Camera& camera = model.cameras[static_cast<size_t>(node.camera)];
    const std::string at = fmt::format(
        "{}, {}", describe("camera", static_cast<size_t>(node.camera), camera.name), where);
    Camera out;
    if (camera.type == "orthographic") {
        const tinygltf::OrthographicCamera& lens = camera.orthographic;
        if (!(lens.xmag != 0 && lens.ymag != 0 && std::isfinite(lens.xmag) &&
              std::isfinite(lens.ymag) && lens.znear >= 0 && std::isfinite(lens.znear))) {
            diag.fail(fmt::format("invalid orthographic view (xmag {}, ymag {}, znear {})",
                                  lens.xmag, lens.ymag, lens.znear),
                      at);
        }
        out.orthographic = true;
        out.ymag = static_cast<float>(std::abs(lens.ymag));
        out.aspectRatio = static_cast<float>(std::abs(lens.xmag / lens.ymag));
        out.znear = static_cast<float>(lens.znear);
    } else if (camera.type == "perspective") {
        const tinygltf::PerspectiveCamera& lens = camera.perspective;
        if (!(lens.yfov > 0 && lens.yfov < kPi) || !(lens.znear > 0) ||
            !std::isfinite(lens.znear) || !(lens.aspectRatio >= 0) ||
            !std::isfinite(lens.aspectRatio)) {
            diag.fail(fmt::format("invalid perspective (yfov {}, znear {}, aspectRatio {})",
                                  lens.yfov, lens.znear, lens.aspectRatio),
                      at);
        }
        out.yfov = static_cast<float>(lens.yfov);
        out.aspectRatio = static_cast<float>(lens.aspectRatio);
        out.znear = static_cast<float>(lens.znear);
    } else {
        diag.fail(fmt::format("unknown camera type '{}'", camera.type), at);
    }
    const std::optional<Vec3> forward = world.direction({0, 0, -1});
    const std::optional<Vec3> up = world.direction({0, 1, 0});
    const Vec3 orthogonalUp =
        forward && up ? normalize(*up - *forward * dot(*up, *forward)) : Vec3{};
    if (!isUnitVector(orthogonalUp)) {
        diag.fail("the node's transform collapses the camera's view or up direction", at);
    }
    out.name = !camera.name.empty() ? camera.name
               : !node.name.empty() ? node.name
                                    : fmt::format("camera {}", node.camera);
    out.position = world.point({0, 0, 0});
    out.forward = *forward;
    out.up = orthogonalUp;
    return out;
}

} // namespace ls::gltf
