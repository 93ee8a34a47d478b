// The session's event cache against a real server: watchers whose subscriptions differ in ways
// that do not change an event's bytes (rates, unknown fields) or that do (sizes) leave the
// server's memory bounded however many of them come and go.
#include "server/session_helpers.h"

#include <google/protobuf/unknown_field_set.h>
#include <gtest/gtest.h>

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

} // namespace
} // namespace ls::test
