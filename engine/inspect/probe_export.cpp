// Cube-map cross images and light-path JSON; see probe_export.h.
#include "inspect/probe_export.h"

#include <cstdio>
#include <nlohmann/json.hpp>

namespace ls {

namespace {

// (column, row) of each face in the cross, in face order +X, -X, +Y, -Y, +Z, -Z.
constexpr int kCrossCell[6][2] = {{2, 1}, {0, 1}, {1, 0}, {1, 2}, {1, 1}, {3, 1}};

nlohmann::json vec(Vec3 v) {
    return {v.x, v.y, v.z};
}

std::string objectName(const Scene& scene, ObjectId id) {
    return id < scene.objects.size() ? scene.objects[id].name : std::string();
}

std::string lightName(const Scene& scene, LightId id) {
    return id < scene.lights.size() ? scene.lights[id].name : std::string("several lights");
}

} // namespace

Image cubeMapCross(const CubeMapLayout& layout, const std::vector<Rgb>& texels) {
    const int n = layout.resolution();
    Image image(4 * n, 3 * n);
    for (uint32_t t = 0; t < layout.texelCount() && t < texels.size(); ++t) {
        const int i = int(t % uint32_t(n)), j = int((t / uint32_t(n)) % uint32_t(n));
        const int face = int(t / uint32_t(n * n));
        const int x = kCrossCell[face][0] * n + i, y = kCrossCell[face][1] * n + j;
        float* p = &image.data[3 * (size_t(y) * size_t(image.width) + size_t(x))];
        p[0] = texels[t].x, p[1] = texels[t].y, p[2] = texels[t].z;
    }
    return image;
}

std::string describeLightPath(const LightPath& path, const Scene& scene) {
    char share[32];
    std::snprintf(share, sizeof share, "%.0f %%", 100.0 * path.share);
    std::string text = share;
    // A path longer than the stored interactions starts past the light: name it all the same.
    if (!path.points.empty() && path.points.front().event != Event::Emission) {
        text.append(" ").append(lightName(scene, path.light)).append(" \u2192 \u2026");
    }
    for (const LightPathPoint& p : path.points) {
        text += text == share ? " " : " \u2192 ";
        if (p.event == Event::None) {
            text += "probe";
        } else if (p.event == Event::Emission) {
            text += lightName(scene, path.light);
        } else {
            const std::string name = objectName(scene, p.object);
            text += (name.empty() ? "surface" : name) + " (" + eventLetter(p.event) + ")";
        }
    }
    return text;
}

std::string lightPathsJson(const Probe& probe, const std::vector<LightPath>& paths,
                           const Scene& scene) {
    nlohmann::json probeJson;
    if (const auto* disc = std::get_if<DiscProbe>(&probe.shape())) {
        const char* sides[] = {"front", "back", "both"};
        probeJson = {{"kind", "disc"},
                     {"centre_m", vec(disc->centre)},
                     {"normal", vec(disc->normal)},
                     {"radius_m", disc->radius},
                     {"side", sides[int(disc->side)]}};
    } else {
        const auto& sphere = std::get<SphereProbe>(probe.shape());
        probeJson = {
            {"kind", "sphere"}, {"centre_m", vec(sphere.centre)}, {"radius_m", sphere.radius}};
    }
    probeJson["passes"] = probe.passes();
    probeJson["photons_emitted"] = probe.photonsEmitted();
    nlohmann::json out = {
        {"probe", probeJson},
        {"total_flux_W", vec(probe.totalFlux())},
        {probe.irradianceIsScalar() ? "scalar_irradiance_W_per_m2" : "irradiance_W_per_m2",
         vec(probe.irradiance())},
        {"paths", nlohmann::json::array()}};
    for (const LightPath& path : paths) {
        nlohmann::json points = nlohmann::json::array();
        for (const LightPathPoint& p : path.points) {
            points.push_back(
                {{"position_m", vec(p.position)},
                 {"event", std::string(1, eventLetter(p.event))},
                 {"object", p.object == kNoId ? nlohmann::json() : nlohmann::json(p.object)},
                 {"object_name", objectName(scene, p.object)}});
        }
        nlohmann::json chroma = nlohmann::json::array();
        for (const Rgb& c : path.segmentChroma) {
            chroma.push_back(vec(c));
        }
        out["paths"].push_back(
            {{"share", path.share},
             {"flux_W", vec(path.flux)},
             {"light", path.light == kNoId ? nlohmann::json() : nlohmann::json(path.light)},
             {"light_name", lightName(scene, path.light)},
             {"summary", describeLightPath(path, scene)},
             {"points", points},
             {"segment_chroma", chroma}});
    }
    return out.dump(2);
}

} // namespace ls
