// `lightscope scenes`; see scenes_command.h.
#include "scenes_command.h"

#include "core/units.h"
#include "enum_words.h"
#include "remote_connection.h"
#include "remote_format.h"

#include <cmath>
#include <cstdio>
#include <ctime>

namespace ls::cli {

namespace {

std::string uploadTime(int64_t unixSeconds) {
    const std::time_t t = unixSeconds;
    std::tm tm{};
    gmtime_r(&t, &tm);
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S UTC", &tm);
    return text;
}

uint64_t totalBytes(const pb::SceneInfo& scene) {
    uint64_t total = 0;
    for (const auto& f : scene.files()) {
        total += f.size();
    }
    return total;
}

std::string lightLine(const pb::SceneLight& l) {
    char text[256];
    const std::string unit = l.type() == pb::LIGHT_TYPE_DIRECTIONAL ? "lx" : "cd";
    if (l.type() == pb::LIGHT_TYPE_EMISSIVE) {
        std::snprintf(text, sizeof text, "emissive, %.4g W", l.power_watts());
    } else {
        std::snprintf(text, sizeof text, "%s, intensity %s %s, %.4g W", enumWord(l.type()).c_str(),
                      formatRgb(l.intensity()).c_str(), unit.c_str(), l.power_watts());
    }
    return text;
}

// The glTF extensions' factors that differ from a plain material, as one indented line ("" when
// none do).
std::string extensionLine(const pb::SceneMaterial& m) {
    std::string line;
    char part[160];
    const auto& c = m.specular_color();
    if (m.specular() != 1 || c.r() != 1 || c.g() != 1 || c.b() != 1) {
        std::snprintf(part, sizeof part, ", specular %.3g x %s", double(m.specular()),
                      formatRgb(c).c_str());
        line += part;
    }
    if (m.clearcoat() > 0) {
        std::snprintf(part, sizeof part, ", clearcoat %.3g (roughness %.3g)", double(m.clearcoat()),
                      double(m.clearcoat_roughness()));
        line += part;
    }
    if (m.anisotropy_strength() > 0) {
        std::snprintf(part, sizeof part, ", anisotropy %.3g at %.3g degrees",
                      double(m.anisotropy_strength()),
                      double(m.anisotropy_rotation_radians() / kDegree));
        line += part;
    }
    const auto& a = m.attenuation();
    if (!m.thin_walled()) {
        std::snprintf(part, sizeof part, ", solid, attenuation %s 1/m", formatRgb(a).c_str());
        line += part;
    }
    return line.empty() ? line : "          " + line.substr(2) + "\n";
}

int listScenes(Remote& remote) {
    const auto list = remote.call(&pb::SceneService::Stub::ListScenes, {});
    if (list.scenes().empty()) {
        std::printf("no scenes on the server\n");
        return 0;
    }
    std::printf("%-64s  %-24s %10s %7s %6s %10s  %s\n", "SCENE ID", "NAME", "TRIANGLES", "OBJECTS",
                "LIGHTS", "SIZE", "UPLOADED");
    for (const auto& s : list.scenes()) {
        std::printf("%-64s  %-24s %10llu %7d %6d %10s  %s\n", s.scene_id().c_str(),
                    s.name().c_str(), static_cast<unsigned long long>(s.triangles()),
                    s.objects_size(), s.lights_size(), formatBytes(totalBytes(s)).c_str(),
                    uploadTime(s.uploaded_unix_seconds()).c_str());
    }
    return 0;
}

} // namespace

void printScene(const pb::SceneInfo& s, bool full) {
    std::printf("scene %s\n", s.scene_id().c_str());
    std::printf("  name: %s, uploaded %s\n", s.name().c_str(),
                uploadTime(s.uploaded_unix_seconds()).c_str());
    std::printf("  files (%d, %s):\n", s.files_size(), formatBytes(totalBytes(s)).c_str());
    for (const auto& f : s.files()) {
        std::printf("    %s  %s  sha256 %s\n", f.path().c_str(), formatBytes(f.size()).c_str(),
                    f.sha256().c_str());
    }
    std::printf("  triangles: %llu\n", static_cast<unsigned long long>(s.triangles()));
    if (full) {
        std::printf("  bounds: %s m to %s m\n", formatVec(s.bounds_min()).c_str(),
                    formatVec(s.bounds_max()).c_str());
    }
    std::printf("  objects (%d):\n", s.objects_size());
    for (const auto& o : s.objects()) {
        std::printf("    %4u  %-24s %8llu triangles, material %u%s\n", o.id(), o.name().c_str(),
                    static_cast<unsigned long long>(o.triangles()), o.material(),
                    o.has_light() ? (", light " + std::to_string(o.light())).c_str() : "");
    }
    std::printf("  lights (%d):\n", s.lights_size());
    for (const auto& l : s.lights()) {
        std::printf("    %4u  %-24s %s\n", l.id(), l.name().c_str(), lightLine(l).c_str());
    }
    if (full) {
        std::printf("  materials (%d):\n", s.materials_size());
        for (const auto& m : s.materials()) {
            std::printf("    %4u  %-24s base colour %s, metallic %.3g, roughness %.3g, "
                        "transmission %.3g, ior %.3g, emission %s cd/m^2\n",
                        m.id(), m.name().c_str(), formatRgb(m.base_color()).c_str(),
                        double(m.metallic()), double(m.roughness()), double(m.transmission()),
                        double(m.ior()), formatRgb(m.emission()).c_str());
            std::printf("%s", extensionLine(m).c_str());
        }
        std::printf("  cameras (%d):\n", s.cameras_size());
        for (const auto& c : s.cameras()) {
            std::printf("    %-24s position %s m, forward %s, vertical fov %.4g degrees\n",
                        c.name().c_str(), formatVec(c.camera().position()).c_str(),
                        formatVec(c.camera().forward()).c_str(),
                        double(c.camera().vertical_fov_radians()) * 180.0 / M_PI);
        }
    }
    std::printf("  warnings (%d)%s\n", s.warnings_size(), s.warnings().empty() ? ": none" : ":");
    for (const auto& w : s.warnings()) {
        std::printf("    %s\n", w.c_str());
    }
}

void addScenesCommand(CLI::App& app, int& exitCode) {
    auto action = std::make_shared<std::string>("list");
    auto id = std::make_shared<std::string>();
    CLI::App* cmd = addRemoteCommand(
        app, "scenes", "The server's scenes: list (default), show ID, delete ID", exitCode,
        [action, id](Remote& remote) {
            if (*action == "list") {
                return listScenes(remote);
            }
            if (id->empty()) {
                throw std::runtime_error("scenes " + *action + ": give the scene ID");
            }
            pb::GetSceneRequest get;
            get.set_scene_id(*id);
            if (*action == "show") {
                printScene(remote.call(&pb::SceneService::Stub::GetScene, get), true);
                return 0;
            }
            pb::DeleteSceneRequest remove;
            remove.set_scene_id(*id);
            remote.call(&pb::SceneService::Stub::DeleteScene, remove);
            std::printf("deleted scene %s\n", id->c_str());
            return 0;
        });
    cmd->add_option("action", *action, "list, show or delete")
        ->capture_default_str()
        ->check(CLI::IsMember({"list", "show", "delete"}));
    cmd->add_option("id", *id, "Scene id (64 hex digits) for show and delete");
}

} // namespace ls::cli
