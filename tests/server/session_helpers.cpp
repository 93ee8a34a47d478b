// Session helpers for server tests; see session_helpers.h.
#include "server/session_helpers.h"

#include <chrono>
#include <gtest/gtest.h>
#include <thread>

namespace ls::test {

DemoSession openDemoSession(const ServerProcess& server, const pb::RenderSettings& settings,
                            bool startPaused) {
    DemoSession out;
    pb::SceneInfo info;
    const grpc::Status s = upload(*server.scenes(), {{"cornell.glb", demoSceneGlb()}}, &info);
    EXPECT_TRUE(s.ok()) << s.error_message();
    out.sceneId = info.scene_id();
    pb::CreateSessionRequest r;
    r.set_scene_id(out.sceneId);
    *r.mutable_settings() = settings;
    r.set_start_paused(startPaused);
    pb::SessionInfo session;
    grpc::ClientContext c;
    const grpc::Status created = server.sessions()->CreateSession(&c, r, &session);
    EXPECT_TRUE(created.ok()) << created.error_message();
    out.sessionId = session.session_id();
    return out;
}

pb::SessionInfo sessionInfo(const ServerProcess& server, const std::string& sessionId) {
    pb::SessionRef ref;
    ref.set_session_id(sessionId);
    pb::SessionInfo info;
    grpc::ClientContext c;
    EXPECT_TRUE(server.sessions()->GetSession(&c, ref, &info).ok());
    return info;
}

double photonsPerSecond(const ServerProcess& server, const std::string& sessionId, double seconds) {
    const uint64_t before = sessionInfo(server, sessionId).progress().photons();
    const auto start = std::chrono::steady_clock::now();
    std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
    const uint64_t after = sessionInfo(server, sessionId).progress().photons();
    return double(after - before) /
           std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

pb::SessionInfo waitForState(const ServerProcess& server, const std::string& sessionId,
                             pb::SessionState state, double seconds) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    pb::SessionInfo info;
    while (std::chrono::steady_clock::now() < deadline) {
        info = sessionInfo(server, sessionId);
        if (info.state() == state) {
            return info;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    ADD_FAILURE() << "session " << sessionId << " did not reach state " << state << " in "
                  << seconds << " s (state " << info.state() << ")";
    return info;
}

pb::SetCameraRequest newView(const std::string& sessionId) {
    pb::SetCameraRequest r;
    r.set_session_id(sessionId);
    auto* cam = r.mutable_camera();
    cam->mutable_position()->set_y(1);
    cam->mutable_position()->set_z(3);
    cam->mutable_forward()->set_z(-1);
    cam->mutable_up()->set_y(1);
    return r;
}

void setCamera(const ServerProcess& server, const pb::SetCameraRequest& request) {
    pb::SessionInfo info;
    grpc::ClientContext c;
    const grpc::Status s = server.sessions()->SetCamera(&c, request, &info);
    EXPECT_TRUE(s.ok()) << s.error_message();
}

uint32_t addSphereProbe(const ServerProcess& server, const std::string& sessionId, float x, float y,
                        float z, float radius, int resolution) {
    pb::AddProbeRequest r;
    r.set_session_id(sessionId);
    auto* sphere = r.mutable_probe()->mutable_sphere();
    sphere->mutable_centre()->set_x(x);
    sphere->mutable_centre()->set_y(y);
    sphere->mutable_centre()->set_z(z);
    sphere->set_radius(radius);
    r.mutable_probe()->set_resolution(uint32_t(resolution));
    pb::ToolInfo tool;
    grpc::ClientContext c;
    const grpc::Status s = server.sessions()->AddProbe(&c, r, &tool);
    EXPECT_TRUE(s.ok()) << s.error_message();
    return tool.tool_id();
}

bool watchUntil(const ServerProcess& server, const pb::WatchRequest& request,
                const std::function<bool(const pb::Event&)>& done, double seconds) {
    grpc::ClientContext c;
    c.set_deadline(std::chrono::system_clock::now() +
                   std::chrono::milliseconds(int64_t(seconds * 1000)));
    auto stub = server.sessions();
    auto reader = stub->Watch(&c, request);
    pb::Event event;
    while (reader->Read(&event)) {
        if (done(event)) {
            c.TryCancel();
            reader->Finish();
            return true;
        }
    }
    reader->Finish();
    return false;
}

pb::RenderSettings fixedSettings(uint32_t size, uint64_t photons, uint64_t seed,
                                 uint32_t iterations) {
    pb::RenderSettings s;
    s.set_width(size);
    s.set_height(size);
    s.set_photons_per_iteration(photons);
    s.set_seed(seed);
    s.set_max_iterations(iterations);
    return s;
}

pb::Frame halfFrameAt(const ServerProcess& server, const std::string& sessionId,
                      uint32_t iteration) {
    pb::WatchRequest w;
    w.set_session_id(sessionId);
    w.mutable_frames()->set_encoding(pb::FRAME_ENCODING_HALF);
    pb::Frame last;
    EXPECT_TRUE(watchUntil(server, w,
                           [&](const pb::Event& e) {
                               if (e.has_frame()) {
                                   last = e.frame();
                               }
                               return e.has_frame() && e.frame().iteration() == iteration;
                           }))
        << "no frame of pass " << iteration;
    return last;
}

} // namespace ls::test
