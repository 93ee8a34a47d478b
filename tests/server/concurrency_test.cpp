// Limits and scene removal under parallel calls against a real server: each check and the act it
// guards happen as one step, so parallel callers cannot all pass a limit, and no session starts on
// a scene that DeleteScene removes.
#include "server/session_helpers.h"

#include <barrier>
#include <gtest/gtest.h>
#include <thread>

namespace ls::test {
namespace {

constexpr int kCallers = 8;

// Runs call(i) on kCallers threads released together; returns how many returned true.
int runTogether(const std::function<bool(int)>& call) {
    std::barrier start(kCallers);
    std::atomic<int> ok{0};
    std::vector<std::thread> threads;
    for (int i = 0; i < kCallers; ++i) {
        threads.emplace_back([&, i] {
            start.arrive_and_wait();
            ok += call(i) ? 1 : 0;
        });
    }
    for (auto& t : threads) {
        t.join();
    }
    return ok.load();
}

std::string uploadDemo(const ServerProcess& server) {
    pb::SceneInfo info;
    const grpc::Status s = upload(*server.scenes(), {{"cornell.glb", demoSceneGlb()}}, &info);
    EXPECT_TRUE(s.ok()) << s.error_message();
    return info.scene_id();
}

grpc::Status createSession(const ServerProcess& server, const std::string& sceneId,
                           pb::SessionInfo* out) {
    pb::CreateSessionRequest r;
    r.set_scene_id(sceneId);
    r.mutable_settings()->set_width(32);
    r.mutable_settings()->set_height(32);
    r.set_start_paused(true);
    grpc::ClientContext c;
    return server.sessions()->CreateSession(&c, r, out);
}

TEST(ServerConcurrency, ParallelCreatesGiveExactlyMaxSessions) {
    ServerProcess server({"--max-sessions=1"});
    const std::string scene = uploadDemo(server);
    std::atomic<int> exhausted{0};
    const int created = runTogether([&](int) {
        pb::SessionInfo info;
        const grpc::Status s = createSession(server, scene, &info);
        exhausted += s.error_code() == grpc::StatusCode::RESOURCE_EXHAUSTED ? 1 : 0;
        return s.ok();
    });
    EXPECT_EQ(created, 1);
    EXPECT_EQ(exhausted.load(), kCallers - 1);
    pb::ListSessionsResponse list;
    grpc::ClientContext c;
    ASSERT_TRUE(server.sessions()->ListSessions(&c, {}, &list).ok());
    EXPECT_EQ(list.sessions_size(), 1);
}

TEST(ServerConcurrency, ParallelWatchesGiveExactlyMaxWatchers) {
    ServerProcess server({"--max-watchers=1"});
    pb::RenderSettings settings;
    settings.set_width(32);
    settings.set_height(32);
    const DemoSession demo = openDemoSession(server, settings, true);
    std::barrier tried(kCallers); // every stream stays open until all have tried
    const int watching = runTogether([&](int) {
        pb::WatchRequest w;
        w.set_session_id(demo.sessionId);
        w.set_progress(true);
        grpc::ClientContext c;
        auto reader = server.sessions()->Watch(&c, w);
        pb::Event event;
        const bool opened = reader->Read(&event);
        tried.arrive_and_wait();
        c.TryCancel();
        reader->Finish();
        return opened;
    });
    EXPECT_EQ(watching, 1);
}

TEST(ServerConcurrency, NoSessionStartsOnADeletedScene) {
    ServerProcess server;
    for (int round = 0; round < 10; ++round) {
        const std::string scene = uploadDemo(server);
        std::atomic<bool> deleted{false}, created{false};
        std::string sessionId;
        runTogether([&](int i) {
            if (i == 0) {
                pb::DeleteSceneRequest d;
                d.set_scene_id(scene);
                pb::DeleteSceneResponse out;
                grpc::ClientContext c;
                const grpc::Status s = server.scenes()->DeleteScene(&c, d, &out);
                EXPECT_TRUE(s.ok() || s.error_code() == grpc::StatusCode::FAILED_PRECONDITION)
                    << s.error_message();
                deleted = s.ok();
            } else if (i == 1) {
                pb::SessionInfo info;
                const grpc::Status s = createSession(server, scene, &info);
                EXPECT_TRUE(s.ok() || s.error_code() == grpc::StatusCode::NOT_FOUND)
                    << s.error_message();
                created = s.ok();
                sessionId = info.session_id();
            }
            return true;
        });
        ASSERT_NE(deleted.load(), created.load()) << "round " << round;
        if (created) { // close it, then the scene can go
            pb::SessionRef ref;
            ref.set_session_id(sessionId);
            pb::SessionInfo info;
            grpc::ClientContext c;
            ASSERT_TRUE(server.sessions()->CloseSession(&c, ref, &info).ok());
            pb::DeleteSceneRequest d;
            d.set_scene_id(scene);
            pb::DeleteSceneResponse out;
            grpc::ClientContext dc;
            ASSERT_TRUE(server.scenes()->DeleteScene(&dc, d, &out).ok());
        }
    }
}

} // namespace
} // namespace ls::test
