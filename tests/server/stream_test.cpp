// Watch streams against a real server: latest wins (a client that reads nothing holds the
// server's memory flat), many watchers share one session, SIGTERM ends streams with UNAVAILABLE,
// and the metrics endpoint counts what happened.
#include "server/session_helpers.h"

#include <atomic>
#include <chrono>
#include <gtest/gtest.h>
#include <optional>
#include <thread>

namespace ls::test {
namespace {

pb::RenderSettings interactive() {
    pb::RenderSettings s;
    s.set_width(256);
    s.set_height(256);
    s.set_photons_per_iteration(16000);
    return s;
}

pb::WatchRequest everything(const std::string& session) {
    pb::WatchRequest w;
    w.set_session_id(session);
    w.set_progress(true);
    w.mutable_frames()->set_encoding(pb::FRAME_ENCODING_HALF);
    w.mutable_probes()->set_cube_map(true);
    w.mutable_probes()->set_plot(true);
    w.mutable_volumes();
    w.mutable_particles();
    return w;
}

void addTools(const ServerProcess& server, const std::string& session) {
    addSphereProbe(server, session, 0, 1, 0, 0.1f, 64);
    pb::AddVolumeRequest v;
    v.set_session_id(session);
    pb::ToolInfo tool;
    grpc::ClientContext vc;
    ASSERT_TRUE(server.sessions()->AddVolume(&vc, v, &tool).ok());
    pb::AddEmitterRequest e;
    e.set_session_id(session);
    e.mutable_emitter()->mutable_centre()->set_y(1);
    e.mutable_emitter()->set_radius(0.2f);
    grpc::ClientContext ec;
    ASSERT_TRUE(server.sessions()->AddEmitter(&ec, e, &tool).ok());
}

TEST(Stream, AClientThatReadsNothingDoesNotGrowTheServer) {
    ServerProcess server;
    const DemoSession demo = openDemoSession(server, interactive());
    addTools(server, demo.sessionId);
    // Warm up: one full round of every event kind, read normally.
    std::set<int> kinds;
    ASSERT_TRUE(watchUntil(server, everything(demo.sessionId), [&](const pb::Event& e) {
        kinds.insert(int(e.event_case()));
        return kinds.size() >= 5;
    }));
    const long before = server.residentKb();
    // Eight streams that never read, for five seconds and ten iterations at least (a slow
    // machine or a sanitizer build renders fewer per second), while the session renders on.
    std::vector<std::unique_ptr<grpc::ClientContext>> contexts;
    std::vector<std::unique_ptr<grpc::ClientReader<pb::Event>>> readers;
    auto stub = server.sessions();
    const uint64_t first = sessionInfo(server, demo.sessionId).progress().iteration();
    for (int i = 0; i < 8; ++i) {
        contexts.push_back(std::make_unique<grpc::ClientContext>());
        readers.push_back(stub->Watch(contexts.back().get(), everything(demo.sessionId)));
    }
    const auto start = std::chrono::steady_clock::now();
    uint64_t iterations = first;
    while (std::chrono::steady_clock::now() - start < std::chrono::seconds(5) ||
           (iterations < first + 10 &&
            std::chrono::steady_clock::now() - start < std::chrono::seconds(120))) {
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
        iterations = sessionInfo(server, demo.sessionId).progress().iteration();
    }
    const long during = server.residentKb();
    for (auto& c : contexts) {
        c->TryCancel();
    }
    readers.clear();
    // Each stalled stream holds at most the one event in flight plus gRPC's flow-control window
    // (~1 MB here: a 256^2 half frame is 384 KiB), so 8 of them stay far below 64 MB.
    EXPECT_LT(during - before, 64 * 1024) << "RSS " << before << " kB -> " << during << " kB over "
                                          << iterations - first << " iterations";
    EXPECT_GE(iterations, first + 10);
    // Exit status 0 also means no leak when the server runs under LeakSanitizer.
    EXPECT_EQ(server.stop(), 0) << server.output();
}

TEST(Stream, ManyWatchersShareOneSessionAndMetricsCountThem) {
    ServerProcess server;
    const DemoSession demo = openDemoSession(server, interactive());
    constexpr int kWatchers = 50;
    std::atomic<int> satisfied{0};
    std::vector<std::thread> threads;
    for (int i = 0; i < kWatchers; ++i) {
        threads.emplace_back([&] {
            pb::WatchRequest w;
            w.set_session_id(demo.sessionId);
            w.mutable_frames()->set_encoding(pb::FRAME_ENCODING_PNG);
            w.mutable_frames()->set_max_width(128);
            w.mutable_frames()->set_max_height(128);
            int frames = 0;
            if (watchUntil(server, w,
                           [&](const pb::Event& e) { return e.has_frame() && ++frames == 3; })) {
                ++satisfied;
            }
        });
    }
    for (auto& t : threads) {
        t.join();
    }
    EXPECT_EQ(satisfied.load(), kWatchers);
    const std::string metrics = httpGet(server.httpPort(), "/metrics");
    EXPECT_NE(metrics.find("lightscope_sessions 1"), std::string::npos) << metrics;
    EXPECT_NE(metrics.find("lightscope_stream_events_sent_total"), std::string::npos);
    const std::string sample = "\nlightscope_stream_events_sent_total ";
    const auto sent = metrics.find(sample);
    ASSERT_NE(sent, std::string::npos) << metrics;
    EXPECT_GE(std::stod(metrics.substr(sent + sample.size())), 3.0 * kWatchers);
    EXPECT_EQ(httpGet(server.httpPort(), "/healthz"), "ok\n");
    EXPECT_EQ(server.stop(), 0) << server.output();
}

// FrameSubscription.taper_rate: a still view's frames come once per step of its age, steps 10 %
// longer each, so from 2 s to 4 s after the view appeared at most 1 + ln 2 / ln 1.1 ~ 8.3 of them
// (load only makes fewer);
// untapered, the same session sends one per pass up to 30 per second. A camera change brings the
// full rate back: at least 5 frames in its first second (the session's 64 x 64 passes of 4,000
// photons take a few milliseconds; 5 per second allows a pass of 200 ms on a loaded machine).
TEST(Stream, TaperedFramesSlowDownAsTheViewConvergesAndComeBackOnACameraChange) {
    ServerProcess server;
    const DemoSession demo = openDemoSession(server, fixedSettings(64, 4000, 1, 0));
    pb::WatchRequest w;
    w.set_session_id(demo.sessionId);
    w.mutable_frames()->set_taper_rate(true);
    using Clock = std::chrono::steady_clock;
    const auto seconds = [](Clock::duration d) { return std::chrono::duration<double>(d).count(); };
    std::optional<Clock::time_point> first, changed;
    int convergingFrames = 0, changedFrames = 0;
    bool moved = false;
    EXPECT_TRUE(watchUntil(server, w, [&](const pb::Event& e) {
        const auto now = Clock::now();
        if (e.has_scene_changed()) {
            changed = now;
        }
        if (!e.has_frame()) {
            return false;
        }
        if (!first) {
            first = now;
        }
        const double age = seconds(now - *first);
        if (changed) {
            if (seconds(now - *changed) > 1) {
                return true;
            }
            ++changedFrames;
        } else if (age >= 2 && age < 4) {
            ++convergingFrames;
        } else if (age >= 4 && !moved) {
            moved = true;
            setCamera(server, newView(demo.sessionId));
        }
        return false;
    }));
    EXPECT_LE(convergingFrames, 9);
    EXPECT_GE(convergingFrames, 2); // tapered, not stopped
    EXPECT_GE(changedFrames, 5);
    EXPECT_EQ(server.stop(), 0) << server.output();
}

TEST(Stream, SigtermEndsStreamsWithUnavailableAndExitsCleanly) {
    ServerProcess server;
    const DemoSession demo = openDemoSession(server, interactive());
    grpc::ClientContext c;
    pb::WatchRequest w;
    w.set_session_id(demo.sessionId);
    w.set_progress(true);
    auto reader = server.sessions()->Watch(&c, w);
    pb::Event event;
    ASSERT_TRUE(reader->Read(&event));
    // An upload in progress is discarded on the way out.
    pb::BeginUploadRequest begin;
    auto* f = begin.add_files();
    f->set_path("half.glb");
    f->set_size(100);
    f->set_sha256(std::string(64, 'a'));
    pb::BeginUploadResponse begun;
    grpc::ClientContext uc;
    ASSERT_TRUE(server.scenes()->BeginUpload(&uc, begin, &begun).ok());
    std::thread stopper([&] { EXPECT_EQ(server.stop(), 0); });
    while (reader->Read(&event)) {
    }
    const grpc::Status status = reader->Finish();
    stopper.join(); // the stopper checks the exit status (0: clean, and no leak under LSan)
    EXPECT_EQ(status.error_code(), grpc::StatusCode::UNAVAILABLE) << status.error_message();
    EXPECT_TRUE(std::filesystem::is_empty(server.dataDir() / "uploads"));
}

} // namespace
} // namespace ls::test
