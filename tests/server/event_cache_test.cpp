// The session's event cache against a real server: watchers whose subscriptions differ in ways
// that do not change an event's bytes (rates, unknown fields) or that do (sizes) leave the
// server's memory bounded however many of them come and go, watchers that arrive together share
// one encode, and tapered watchers share theirs however they arrived.
#include "server/session_helpers.h"

#include <atomic>
#include <chrono>
#include <google/protobuf/unknown_field_set.h>
#include <gtest/gtest.h>
#include <thread>

namespace ls::test {
namespace {

// One Watch of a frame: reads the first frame event, then cancels.
bool readOneFrame(pb::SessionService::Stub& stub, const pb::WatchRequest& request) {
    grpc::ClientContext c;
    c.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(60));
    auto reader = stub.Watch(&c, request);
    pb::Event event;
    bool got = false;
    while (!got && reader->Read(&event)) {
        got = event.has_frame();
    }
    c.TryCancel();
    reader->Finish();
    return got;
}

TEST(StreamEventCache, ThousandsOfDistinctWatchesLeaveTheServersMemoryBounded) {
    ServerProcess server;
    pb::RenderSettings settings;
    settings.set_width(256);
    settings.set_height(256);
    settings.set_photons_per_iteration(16000);
    const DemoSession demo = openDemoSession(server, settings);
    auto stub = server.sessions();
    const auto request = [&](int i) {
        pb::WatchRequest w;
        w.set_session_id(demo.sessionId);
        pb::FrameSubscription* f = w.mutable_frames();
        f->set_encoding(pb::FRAME_ENCODING_HALF); // 384 KiB a frame at 256 x 256
        f->set_max_rate_hz(1.0f + float(i) * 1e-6f);
        f->GetReflection()->MutableUnknownFields(f)->AddVarint(1000, uint64_t(i));
        if (i % 2 == 1) {
            f->set_max_width(64 + uint32_t(i % 192)); // different bytes too
        }
        return w;
    };
    ASSERT_TRUE(readOneFrame(*stub, request(0))); // warm up
    const long before = server.residentKb();
    constexpr int kWatches = 2000;
    int frames = 0;
    for (int i = 1; i <= kWatches; ++i) {
        frames += readOneFrame(*stub, request(i)) ? 1 : 0;
    }
    const long after = server.residentKb();
    EXPECT_EQ(frames, kWatches);
    // One cached frame per watch would be 750 MB or more; the cache keeps the current state's
    // frames only, a bounded number of them.
    EXPECT_LT(after - before, 96 * 1024) << "RSS " << before << " kB -> " << after << " kB";
    EXPECT_EQ(server.stop(), 0) << server.output();
}

// Watchers that ask for the same event while it is being built wait for that build: a state's
// frame is encoded once, however many watchers arrive at once.
TEST(StreamEventCache, WatchersArrivingTogetherShareOneEncode) {
    ServerProcess server;
    pb::RenderSettings settings;
    settings.set_width(1024); // a PNG that takes a while to encode: watchers overlap it
    settings.set_height(1024);
    settings.set_photons_per_iteration(20000);
    settings.set_max_iterations(2);
    const DemoSession demo = openDemoSession(server, settings);
    waitForState(server, demo.sessionId, pb::SESSION_STATE_FINISHED); // one state from now on
    const double before = metricValue(server, "lightscope_stream_events_built_total");
    ASSERT_GE(before, 0);
    pb::WatchRequest w;
    w.set_session_id(demo.sessionId);
    w.mutable_frames()->set_encoding(pb::FRAME_ENCODING_PNG);
    constexpr int kWatchers = 16;
    std::atomic<int> frames{0};
    std::vector<std::thread> watchers;
    for (int i = 0; i < kWatchers; ++i) {
        watchers.emplace_back([&] {
            auto stub = server.sessions();
            frames += readOneFrame(*stub, w) ? 1 : 0;
        });
    }
    for (std::thread& t : watchers) {
        t.join();
    }
    EXPECT_EQ(frames, kWatchers);
    EXPECT_EQ(metricValue(server, "lightscope_stream_events_built_total") - before, 1);
    EXPECT_EQ(server.stop(), 0) << server.output();
}

// Tapered frames (FrameSubscription.taper_rate) go out on a grid of the view's age that all
// watchers share, so watchers that joined at different moments (here 150 ms apart, out of phase
// with any one watcher's own timer) still share each step's encode: from 2 s to 6 s of the view's
// age there are about 1 + ln 3 / ln 1.1 ~ 13 steps, and 8 watchers receive some 90 frames.
TEST(StreamEventCache, TaperedWatchersShareEachStepsEncode) {
    ServerProcess server;
    const DemoSession demo = openDemoSession(server, fixedSettings(128, 4000, 1, 0));
    const auto opened = std::chrono::steady_clock::now();
    std::this_thread::sleep_until(opened + std::chrono::seconds(2));
    const double before = metricValue(server, "lightscope_stream_events_built_total");
    const double sentBefore = metricValue(server, "lightscope_stream_events_sent_total");
    pb::WatchRequest w;
    w.set_session_id(demo.sessionId);
    w.mutable_frames()->set_taper_rate(true);
    constexpr int kWatchers = 8;
    std::atomic<int> frames{0};
    std::vector<std::thread> watchers;
    for (int i = 0; i < kWatchers; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(150));
        watchers.emplace_back([&] {
            const auto until = opened + std::chrono::seconds(6);
            watchUntil(server, w, [&](const pb::Event& e) {
                frames += e.has_frame() ? 1 : 0;
                return std::chrono::steady_clock::now() >= until;
            });
        });
    }
    for (std::thread& t : watchers) {
        t.join();
    }
    const double built = metricValue(server, "lightscope_stream_events_built_total") - before;
    const double sent = metricValue(server, "lightscope_stream_events_sent_total") - sentBefore;
    EXPECT_GE(frames.load(), 2 * kWatchers);
    EXPECT_LE(built * 3, sent) << built << " frames built, " << sent << " sent";
    EXPECT_EQ(server.stop(), 0) << server.output();
}

} // namespace
} // namespace ls::test
