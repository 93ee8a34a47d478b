// Heavy calls run on the call workers (--call-threads), not on gRPC's callback threads, against a
// real server: while clients loop on scene copies and accelerator builds, another client's
// GetSession stays quick; and a CreateSession whose client gave up while it waited for a worker
// opens no session, so it holds no --max-sessions place.
#include "server/session_helpers.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <gtest/gtest.h>
#include <thread>

namespace ls::test {
namespace {

using Clock = std::chrono::steady_clock;

pb::RenderSettings smallSettings() {
    pb::RenderSettings s;
    s.set_width(32);
    s.set_height(32);
    s.set_photons_per_iteration(2000);
    return s;
}

grpc::Status createSession(const ServerProcess& server, const std::string& sceneId,
                           pb::SessionInfo* info, double deadlineSeconds = 120) {
    pb::CreateSessionRequest r;
    r.set_scene_id(sceneId);
    *r.mutable_settings() = smallSettings();
    r.set_start_paused(true);
    grpc::ClientContext c;
    c.set_deadline(std::chrono::system_clock::now() +
                   std::chrono::microseconds(int64_t(deadlineSeconds * 1e6)));
    return server.sessions()->CreateSession(&c, r, info);
}

int openSessions(const ServerProcess& server) {
    pb::ListSessionsResponse list;
    grpc::ClientContext c;
    EXPECT_TRUE(server.sessions()->ListSessions(&c, {}, &list).ok());
    return list.sessions_size();
}

// The server's lightscope_heavy_calls_pending gauge.
int pendingHeavyCalls(const ServerProcess& server) {
    return int(metricValue(server, "lightscope_heavy_calls_pending"));
}

TEST(HeavyCalls, ClientsLoopingHeavyCallsDoNotStallAnotherClientsGetSession) {
    ServerProcess server({"--call-threads=2"});
    const DemoSession demo = openDemoSession(server, smallSettings(), true);
    std::atomic<bool> stop{false};
    std::atomic<int> heavyCalls{0};
    std::vector<std::thread> heavy;
    for (int t = 0; t < 6; ++t) {
        heavy.emplace_back([&] {
            auto sessions = server.sessions();
            while (!stop) {
                pb::SessionInfo info;
                if (createSession(server, demo.sceneId, &info).ok()) {
                    pb::SessionRef ref;
                    ref.set_session_id(info.session_id());
                    grpc::ClientContext c;
                    sessions->CloseSession(&c, ref, &info);
                }
                pb::ListScenesResponse scenes;
                grpc::ClientContext c;
                server.scenes()->ListScenes(&c, {}, &scenes);
                heavyCalls += 2;
            }
        });
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(500)); // the loops are going
    auto sessions = server.sessions();
    pb::SessionRef ref;
    ref.set_session_id(demo.sessionId);
    std::vector<double> ms;
    for (int i = 0; i < 200; ++i) {
        const auto start = Clock::now();
        pb::SessionInfo info;
        grpc::ClientContext c;
        ASSERT_TRUE(sessions->GetSession(&c, ref, &info).ok());
        ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    stop = true;
    for (auto& t : heavy) {
        t.join();
    }
    std::sort(ms.begin(), ms.end());
    const double p99 = ms[ms.size() * 99 / 100];
    std::printf("GetSession beside %d heavy calls: median %.1f ms, p99 %.1f ms\n",
                heavyCalls.load(), ms[ms.size() / 2], p99);
    EXPECT_GT(heavyCalls.load(), 20); // the heavy calls did run meanwhile
    // Generous for a loaded 2-core machine; a GetSession queued behind accelerator builds would
    // wait for several of them.
    EXPECT_LT(p99, 1000.0) << "median " << ms[ms.size() / 2] << " ms";
}

TEST(HeavyCalls, ACreateSessionWhoseClientGaveUpOpensNoSession) {
    ServerProcess server({"--call-threads=1", "--max-sessions=1"});
    const std::string glb = demoSceneGlb();
    pb::SceneInfo scene;
    ASSERT_TRUE(upload(*server.scenes(), {{"cornell.glb", glb}}, &scene).ok());
    // A backlog on the one worker: commits that each hash, parse and store (with fsync) a new
    // scene, the model beside a note that makes its files differ from every other commit's.
    constexpr int kCommits = 32;
    std::vector<std::string> uploads;
    for (int i = 0; i < kCommits; ++i) {
        const std::vector<std::pair<std::string, std::string>> files{
            {"cornell.glb", glb}, {"note.txt", "commit " + std::to_string(i)}};
        std::string uploadId;
        ASSERT_TRUE(sendUpload(*server.scenes(), files, &uploadId).ok());
        uploads.push_back(uploadId);
    }
    std::vector<std::thread> commits;
    for (const std::string& id : uploads) {
        commits.emplace_back(
            [&server, id] { EXPECT_TRUE(commitUpload(*server.scenes(), id, nullptr).ok()); });
    }
    // Wait until half the commits wait on the server: then the one worker has a backlog of them.
    const auto queuedBy = Clock::now() + std::chrono::seconds(60);
    int pending = 0;
    while ((pending = pendingHeavyCalls(server)) < kCommits / 2 && Clock::now() < queuedBy) {
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    EXPECT_GE(pending, kCommits / 2) << "the commits never queued";
    pb::SessionInfo info;
    const grpc::Status gaveUp = createSession(server, scene.scene_id(), &info, 0.1);
    EXPECT_EQ(gaveUp.error_code(), grpc::StatusCode::DEADLINE_EXCEEDED) << gaveUp.error_message();
    for (auto& t : commits) {
        t.join();
    }
    // The worker reached the CreateSession after its deadline and did not run it (or gRPC dropped
    // the call before it was queued).
    EXPECT_EQ(openSessions(server), 0);
    const grpc::Status created = createSession(server, scene.scene_id(), &info);
    EXPECT_TRUE(created.ok()) << created.error_message();
}

} // namespace
} // namespace ls::test
