// Sessions survive a restart of a real server: the same ids reopen on the same scenes with their
// settings, camera and tools (ids kept, removed ones not reused), paused or rendering as they
// were. With the same seed the restored session renders the same view again, bit for bit (frame
// and probe); a closed session does not come back.
#include "server/session_helpers.h"

#include <gtest/gtest.h>

namespace ls::test {
namespace {

pb::RenderSettings seededSettings() {
    pb::RenderSettings s;
    s.set_width(32);
    s.set_height(32);
    s.set_photons_per_iteration(20000);
    s.set_seed(7);
    s.set_max_iterations(3);
    return s;
}

void call(const ServerProcess& server, const std::string& sessionId, const char* what) {
    pb::SessionRef ref;
    ref.set_session_id(sessionId);
    pb::SessionInfo info;
    grpc::ClientContext c;
    auto stub = server.sessions();
    const grpc::Status s = std::string(what) == "resume" ? stub->ResumeSession(&c, ref, &info)
                                                         : stub->CloseSession(&c, ref, &info);
    ASSERT_TRUE(s.ok()) << what << ": " << s.error_message();
}

void removeTool(const ServerProcess& server, const std::string& sessionId, uint32_t tool) {
    pb::ToolRef ref;
    ref.set_session_id(sessionId);
    ref.set_tool_id(tool);
    pb::RemoveToolResponse out;
    grpc::ClientContext c;
    ASSERT_TRUE(server.sessions()->RemoveTool(&c, ref, &out).ok());
}

// The finished image (half floats) and the probe's export.
std::pair<std::string, std::string> result(const ServerProcess& server,
                                           const std::string& sessionId, uint32_t probe) {
    waitForState(server, sessionId, pb::SESSION_STATE_FINISHED);
    pb::WatchRequest w;
    w.set_session_id(sessionId);
    w.mutable_frames()->set_encoding(pb::FRAME_ENCODING_HALF);
    std::string frame;
    EXPECT_TRUE(watchUntil(server, w, [&](const pb::Event& e) {
        if (e.has_frame() && e.frame().iteration() == 3) {
            frame = e.frame().data();
            return true;
        }
        return false;
    }));
    pb::ToolRef ref;
    ref.set_session_id(sessionId);
    ref.set_tool_id(probe);
    pb::ProbeUpdate update;
    grpc::ClientContext c;
    EXPECT_TRUE(server.sessions()->ExportProbe(&c, ref, &update).ok());
    return {frame, update.SerializeAsString()};
}

std::vector<std::string> sessionIds(const ServerProcess& server) {
    pb::ListSessionsResponse list;
    grpc::ClientContext c;
    EXPECT_TRUE(server.sessions()->ListSessions(&c, {}, &list).ok());
    std::vector<std::string> ids;
    for (const auto& s : list.sessions()) {
        ids.push_back(s.session_id());
    }
    std::sort(ids.begin(), ids.end());
    return ids;
}

TEST(SessionRestart, SessionsReopenWithTheirIdsViewToolsAndStateAndRenderTheSameView) {
    std::filesystem::path data;
    DemoSession rendering;
    std::string paused;
    uint32_t probe = 0;
    std::pair<std::string, std::string> before;
    {
        ServerProcess first;
        data = first.dataDir();
        rendering = openDemoSession(first, seededSettings(), /*startPaused=*/true);
        setCamera(first, newView(rendering.sessionId));
        const uint32_t removed = addSphereProbe(first, rendering.sessionId, 0, 1, 0, 0.2f, 16);
        probe = addSphereProbe(first, rendering.sessionId, 0.05f, 0.7f, -0.2f, 0.15f, 16);
        removeTool(first, rendering.sessionId, removed);
        call(first, rendering.sessionId, "resume");
        before = result(first, rendering.sessionId, probe);
        ASSERT_FALSE(before.first.empty());
        paused = openDemoSession(first, seededSettings(), /*startPaused=*/true).sessionId;
        ASSERT_EQ(first.stop(), 0);
    }
    std::vector<std::string> expected{rendering.sessionId, paused};
    std::sort(expected.begin(), expected.end());
    {
        ServerProcess second({}, data);
        EXPECT_EQ(sessionIds(second), expected);
        const pb::SessionInfo info = sessionInfo(second, rendering.sessionId);
        EXPECT_EQ(info.scene_id(), rendering.sceneId);
        EXPECT_NEAR(info.camera().position().z(), 3.0f, 1e-6f);
        EXPECT_EQ(info.settings().seed(), 7u);
        ASSERT_EQ(info.tools_size(), 1);
        EXPECT_EQ(info.tools(0).tool_id(), probe);
        EXPECT_EQ(info.tools(0).kind(), pb::TOOL_KIND_PROBE);
        const auto after = result(second, rendering.sessionId, probe);
        EXPECT_TRUE(after.first == before.first) << "the restored view renders differently";
        EXPECT_TRUE(after.second == before.second) << "the restored probe differs";
        EXPECT_EQ(sessionInfo(second, paused).state(), pb::SESSION_STATE_PAUSED);
        // Tool ids go on from where they were: neither the removed id nor the probe's again.
        EXPECT_EQ(addSphereProbe(second, rendering.sessionId, 0, 1, 0, 0.2f, 16), probe + 1);
        call(second, rendering.sessionId, "close");
        ASSERT_EQ(second.stop(), 0);
    }
    ServerProcess third({}, data);
    EXPECT_EQ(sessionIds(third), std::vector<std::string>{paused});
}

} // namespace
} // namespace ls::test
