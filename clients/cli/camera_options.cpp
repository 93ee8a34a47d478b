// View options and the chosen view; see camera_options.h.
#include "camera_options.h"

#include "core/units.h"
#include "number_list.h"
#include "sppm/camera_rays.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace ls::cli {

namespace {

Vec3 point(const std::string& text, const std::string& option) {
    const std::vector<float> v = numberList(text, option, 3);
    return {v[0], v[1], v[2]};
}

bool isIndex(const std::string& text) {
    return !text.empty() && text.size() < 9 &&
           text.find_first_not_of("0123456789") == std::string::npos;
}

std::string cameraNames(const Scene& scene) {
    std::string names;
    for (size_t i = 0; i < scene.cameras.size(); ++i) {
        names += (i ? ", " : "") + std::to_string(i) + " '" + scene.cameras[i].name + "'";
    }
    return names.empty() ? "it has none" : "its cameras: " + names;
}

size_t sceneCamera(const std::string& wanted, const Scene& scene) {
    for (size_t i = 0; i < scene.cameras.size(); ++i) {
        if (scene.cameras[i].name == wanted) {
            return i;
        }
    }
    if (isIndex(wanted) && std::stoul(wanted) < scene.cameras.size()) {
        return std::stoul(wanted);
    }
    throw std::runtime_error("--camera: the scene has no camera '" + wanted + "' (" +
                             cameraNames(scene) + ")");
}

Camera lookingAt(const CameraOptions& o) {
    const Vec3 from = point(o.lookFrom, "--look-from"), at = point(o.lookAt, "--look-at");
    const float distance = length(at - from);
    if (!(distance > 0)) {
        throw std::runtime_error("--look-at: the point looked at must differ from --look-from");
    }
    Camera camera;
    camera.position = from;
    camera.forward = (at - from) / distance;
    const Vec3 up = point(o.up, "--up");
    const Vec3 orthogonalUp = up - camera.forward * dot(up, camera.forward);
    if (!(length(orthogonalUp) > 1e-4f * length(up))) {
        throw std::runtime_error("--up: must not be zero or along the view direction");
    }
    camera.up = normalize(orthogonalUp);
    camera.znear = 1e-3f * distance;
    camera.name = "view from " + o.lookFrom + " looking at " + o.lookAt;
    return camera;
}

std::string describe(const Camera& c) {
    char lens[128];
    if (c.orthographic) {
        std::snprintf(lens, sizeof lens, "orthographic, %.4g m high", 2.0 * double(c.ymag));
    } else {
        std::snprintf(lens, sizeof lens, "%.1f degrees vertical field of view",
                      double(c.yfov / kDegree));
    }
    const Vec3 f = c.forward;
    char where[256];
    std::snprintf(where, sizeof where,
                  " at (%.3g, %.3g, %.3g) m looking along (%.3f, %.3f, %.3f), %.1f degrees %s the "
                  "horizon, %s",
                  double(c.position.x), double(c.position.y), double(c.position.z), double(f.x),
                  double(f.y), double(f.z), std::abs(std::asin(f.y)) / double(kDegree),
                  f.y > 0 ? "above" : "below", lens);
    return where;
}

} // namespace

void addCameraOptions(CLI::App& cmd, CameraOptions& o) {
    auto* camera = cmd.add_option("--camera", o.camera,
                                  "A camera of the scene by name or index (default: its first "
                                  "camera, or a view of the whole scene from its front, +Z, "
                                  "raised 30 degrees)");
    auto* from = cmd.add_option("--look-from", o.lookFrom, "View from X,Y,Z (m), with --look-at");
    auto* at = cmd.add_option("--look-at", o.lookAt, "View towards X,Y,Z (m), with --look-from");
    cmd.add_option("--up", o.up, "Up direction X,Y,Z of a --look-from view")
        ->capture_default_str()
        ->needs(from);
    cmd.add_option("--fov", o.fovDegrees, "Vertical field of view (degrees); default: the camera's")
        ->check(CLI::Range(0.01f, 179.0f));
    from->needs(at)->excludes(camera);
    at->needs(from);
}

ChosenView chooseView(const CameraOptions& o, const Scene& scene) {
    ChosenView view;
    std::string what;
    if (!o.lookFrom.empty()) {
        view.camera = lookingAt(o);
        what = view.camera.name;
    } else if (!o.camera.empty()) {
        const size_t index = sceneCamera(o.camera, scene);
        view.camera = scene.cameras[index];
        what = "scene camera " + std::to_string(index) + " '" + view.camera.name + "'";
    } else if (!scene.cameras.empty()) {
        view.camera = scene.cameras.front();
        what = "the scene's first camera '" + view.camera.name + "'";
    } else {
        view.camera = framingCamera(scene);
        what = "the scene has no camera: default view of its bounds from the front (+Z), raised "
               "30 degrees";
    }
    if (o.fovDegrees > 0) {
        if (view.camera.orthographic) {
            throw std::runtime_error("--fov: camera '" + view.camera.name +
                                     "' is orthographic (its view has a size, not an angle)");
        }
        view.camera.yfov = o.fovDegrees * kDegree;
    }
    view.description = "view: " + what + ";" + describe(view.camera);
    return view;
}

} // namespace ls::cli
