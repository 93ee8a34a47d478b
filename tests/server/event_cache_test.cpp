// The session's event cache against a real server: watchers whose subscriptions differ in ways
// that do not change an event's bytes (rates, unknown fields) or that do (sizes) leave the
// server's memory bounded however many of them come and go, and watchers that arrive together
// share one encode.
#include "server/session_helpers.h"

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

} // namespace
} // namespace ls::test
