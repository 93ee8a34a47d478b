// `lightscope sessions`; see sessions_command.h.
#include "sessions_command.h"

#include "enum_words.h"
#include "number_list.h"
#include "remote_connection.h"
#include "remote_format.h"

#include <cmath>
#include <cstdio>
#include <map>

namespace ls::cli {

namespace {

constexpr double kDegrees = 180.0 / M_PI;

struct CameraOptions {
    std::string position, lookAt, up = "0,1,0";
    float fovDegrees = 40;
};

struct CreateOptions {
    std::string scene, size;
    uint64_t photons = 0;
    uint32_t maxDepth = 0, maxIterations = 0;
    float radius = 0, alpha = 0;
    uint64_t seed = 0;
    bool paused = false;
    SelectionOptions selection;
    CameraOptions camera;
};

void addCameraOptions(CLI::App& cmd, CameraOptions& o, bool required) {
    auto* position = cmd.add_option("--position", o.position, "Camera position x,y,z (m)");
    auto* lookAt = cmd.add_option("--look-at", o.lookAt, "Point the camera looks at, x,y,z (m)");
    if (required) {
        position->required();
        lookAt->required();
    } else {
        position->needs(lookAt);
        lookAt->needs(position);
    }
    cmd.add_option("--up", o.up, "Up direction x,y,z")->capture_default_str();
    cmd.add_option("--fov-degrees", o.fovDegrees, "Vertical field of view (degrees)")
        ->capture_default_str()
        ->check(CLI::Range(0.1f, 177.0f));
}

pb::Camera cameraProto(const CameraOptions& o) {
    const auto position = numberList(o.position, "--position", 3);
    const auto target = numberList(o.lookAt, "--look-at", 3);
    pb::Camera camera;
    *camera.mutable_position() = vec3(position, 0);
    *camera.mutable_forward() =
        vec3({target[0] - position[0], target[1] - position[1], target[2] - position[2]}, 0);
    *camera.mutable_up() = vec3(numberList(o.up, "--up", 3), 0);
    camera.set_vertical_fov_radians(float(o.fovDegrees / kDegrees));
    return camera;
}

std::string toolSummary(const pb::SessionInfo& s) {
    std::map<std::string, std::string> ids; // kind -> "1, 4"
    for (const auto& t : s.tools()) {
        std::string& list = ids[enumWord(t.kind())];
        list += (list.empty() ? "" : ", ") + std::to_string(t.tool_id());
    }
    std::string text;
    for (const auto& [kind, list] : ids) {
        text += (text.empty() ? "" : "; ") + kind + " " + list;
    }
    return text.empty() ? "none" : text;
}

std::string selectionText(const pb::Selection& s) {
    if (!s.expression().empty()) {
        return "expression '" + s.expression() + "'";
    }
    return s.preset() == pb::SELECTION_PRESET_UNSPECIFIED ? "all" : enumWord(s.preset());
}

int listSessions(Remote& remote) {
    const auto list = remote.call(&pb::SessionService::Stub::ListSessions, {});
    if (list.sessions().empty()) {
        std::printf("no sessions on the server\n");
        return 0;
    }
    std::printf("%-20s %-16s %-9s %11s %10s %10s %12s %8s\n", "SESSION", "SCENE", "STATE", "SIZE",
                "ITERATION", "PHOTONS", "PHOTONS/S", "WATCHERS");
    for (const auto& s : list.sessions()) {
        const std::string size =
            std::to_string(s.settings().width()) + "x" + std::to_string(s.settings().height());
        std::printf("%-20s %-16s %-9s %8s px %10llu %10s %12s %8u\n", s.session_id().c_str(),
                    s.scene_id().substr(0, 16).c_str(), enumWord(s.state()).c_str(), size.c_str(),
                    static_cast<unsigned long long>(s.progress().iteration()),
                    formatCount(double(s.progress().photons())).c_str(),
                    formatCount(s.progress().photons_per_second()).c_str(), s.watchers());
    }
    return 0;
}

int createSession(Remote& remote, const CreateOptions& o) {
    pb::CreateSessionRequest request;
    request.set_scene_id(o.scene);
    pb::RenderSettings& s = *request.mutable_settings();
    if (!o.size.empty()) {
        const ImageSize size = imageSize(o.size, "--size");
        s.set_width(uint32_t(size.width));
        s.set_height(uint32_t(size.height));
    }
    s.set_photons_per_iteration(o.photons);
    s.set_max_depth(o.maxDepth);
    s.set_initial_radius(o.radius);
    s.set_alpha(o.alpha);
    s.set_seed(o.seed);
    s.set_max_iterations(o.maxIterations);
    *s.mutable_selection() = selectionProto(o.selection);
    if (!o.camera.position.empty()) {
        *request.mutable_camera() = cameraProto(o.camera);
    }
    request.set_start_paused(o.paused);
    const auto session = remote.call(&pb::SessionService::Stub::CreateSession, request);
    std::printf("session %s created on scene %s\n", session.session_id().c_str(),
                session.scene_id().c_str());
    printSession(session);
    return 0;
}

// Adds `sessions NAME ID` calling one SessionRef method and printing the session it returns.
void addRefCommand(CLI::App& group, const std::string& name, const std::string& help,
                   grpc::Status (pb::SessionService::Stub::*method)(grpc::ClientContext*,
                                                                    const pb::SessionRef&,
                                                                    pb::SessionInfo*),
                   int& exitCode) {
    auto id = std::make_shared<std::string>();
    CLI::App* cmd =
        addRemoteCommand(group, name, help, exitCode, [id, method, name](Remote& remote) {
            pb::SessionRef ref;
            ref.set_session_id(*id);
            const auto session = remote.call(method, ref);
            if (name != "show") {
                std::printf("session %s: %s\n", id->c_str(), enumWord(session.state()).c_str());
            }
            printSession(session);
            return 0;
        });
    cmd->add_option("id", *id, "Session id")->required();
}

} // namespace

void printSession(const pb::SessionInfo& s) {
    const pb::RenderSettings& r = s.settings();
    const pb::Progress& p = s.progress();
    const pb::Camera& c = s.camera();
    std::printf("session %s  %s\n", s.session_id().c_str(), enumWord(s.state()).c_str());
    std::printf("  scene: %s (version %llu)\n", s.scene_id().c_str(),
                static_cast<unsigned long long>(s.scene_version()));
    char radius[32] = "automatic";
    if (r.initial_radius() > 0) {
        std::snprintf(radius, sizeof radius, "%.4g m", double(r.initial_radius()));
    }
    std::printf("  image: %ux%u px; %s photons per iteration, max depth %u bounces, initial radius "
                "%s, alpha %.3g, seed %llu, max iterations %u%s\n",
                r.width(), r.height(), formatCount(double(r.photons_per_iteration())).c_str(),
                r.max_depth(), radius, double(r.alpha()), static_cast<unsigned long long>(r.seed()),
                r.max_iterations(), r.max_iterations() == 0 ? " (runs on)" : "");
    std::printf("  selection: %s\n", selectionText(r.selection()).c_str());
    std::printf("  camera: position %s m, forward %s, up %s, vertical fov %.4g degrees\n",
                formatVec(c.position()).c_str(), formatVec(c.forward()).c_str(),
                formatVec(c.up()).c_str(), double(c.vertical_fov_radians()) * kDegrees);
    std::printf(
        "  progress: iteration %llu, %s photons, %s photons/s, radius %.4g m, %.2f s\n",
        static_cast<unsigned long long>(p.iteration()), formatCount(double(p.photons())).c_str(),
        formatCount(p.photons_per_second()).c_str(), double(p.radius()), p.elapsed_seconds());
    std::printf("  tools: %s\n", toolSummary(s).c_str());
    std::printf("  watchers: %u\n", s.watchers());
}

void addSessionsCommand(CLI::App& app, int& exitCode) {
    CLI::App* group = app.add_subcommand("sessions", "Rendering sessions on the server");
    group->require_subcommand(1);
    addRemoteCommand(*group, "list", "List the sessions", exitCode, listSessions);

    auto o = std::make_shared<CreateOptions>();
    CLI::App* create =
        addRemoteCommand(*group, "create", "Open a session rendering a stored scene", exitCode,
                         [o](Remote& remote) { return createSession(remote, *o); });
    create->add_option("scene", o->scene, "Scene id (from upload or scenes list)")->required();
    create->add_option("--size", o->size,
                       "Image size WxH (pixels, 16 to 4096 each; default 512x512)");
    create->add_option("-p,--photons", o->photons, "Photons per iteration (0 = 200000)")
        ->capture_default_str();
    create->add_option("--max-depth", o->maxDepth, "Photon bounces (0 = 16)")
        ->capture_default_str();
    create->add_option("--radius", o->radius, "Initial gather radius (m; 0 = automatic)")
        ->capture_default_str();
    create->add_option("--alpha", o->alpha, "Radius reduction in (0, 1) (0 = 2/3)")
        ->capture_default_str();
    create->add_option("-s,--seed", o->seed, "Random seed (0 = 1)")->capture_default_str();
    create
        ->add_option("--max-iterations", o->maxIterations,
                     "The session finishes after this many photon passes (0 = runs on)")
        ->capture_default_str();
    create->add_flag("--paused", o->paused, "Open the session paused");
    addSelectionOptions(*create, o->selection, " (the light the image shows)");
    addCameraOptions(*create, o->camera, false);

    addRefCommand(*group, "show", "Show a session", &pb::SessionService::Stub::GetSession,
                  exitCode);
    addRefCommand(*group, "close", "Close a session (its watchers' streams end)",
                  &pb::SessionService::Stub::CloseSession, exitCode);
    addRefCommand(*group, "pause", "Pause a session", &pb::SessionService::Stub::PauseSession,
                  exitCode);
    addRefCommand(*group, "resume", "Resume a paused session",
                  &pb::SessionService::Stub::ResumeSession, exitCode);

    auto id = std::make_shared<std::string>();
    auto camera = std::make_shared<CameraOptions>();
    CLI::App* cmd = addRemoteCommand(
        *group, "camera", "Move a session's camera (the accumulation restarts)", exitCode,
        [id, camera](Remote& remote) {
            pb::SetCameraRequest request;
            request.set_session_id(*id);
            *request.mutable_camera() = cameraProto(*camera);
            printSession(remote.call(&pb::SessionService::Stub::SetCamera, request));
            return 0;
        });
    cmd->add_option("id", *id, "Session id")->required();
    addCameraOptions(*cmd, *camera, true);
}

} // namespace ls::cli
