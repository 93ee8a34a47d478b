// Watchers do not slow rendering, against a real server: with 500 watchers on distinct frame
// subscriptions (500 encodes per state, none shared) a session's photons per second stays within
// 10 % of what it renders with none. Encoding runs on the event encoders, not on the scheduler's
// thread, and picking the next session to run waits for no session's lock.
//
// On a loaded machine one measurement can be off by more than 10 % for reasons of its own, so the
// test takes up to three rounds (none, watchers, none) and passes on the first round within 10 %;
// a systematic slowdown fails all three.
#include "server/session_helpers.h"

#include <chrono>
#include <gtest/gtest.h>
#include <thread>

namespace ls::test {
namespace {

using Clock = std::chrono::steady_clock;

constexpr int kWatchers = 500;

// Photons per wall-clock second over `seconds`, from the session's photon count.
double photonsPerSecond(const ServerProcess& server, const std::string& sessionId, double seconds) {
    const uint64_t before = sessionInfo(server, sessionId).progress().photons();
    const auto start = Clock::now();
    std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
    const uint64_t after = sessionInfo(server, sessionId).progress().photons();
    return double(after - before) / std::chrono::duration<double>(Clock::now() - start).count();
}

// Watch streams read on one completion-queue thread, spread over several connections (each
// connection carries at most --max-streams-per-connection calls).
class Watchers {
public:
    Watchers(const ServerProcess& server, const std::string& sessionId, int count) {
        for (int c = 0; c < 8; ++c) {
            grpc::ChannelArguments args;
            args.SetInt("lightscope.test.connection", c); // a connection of its own
            args.SetInt(GRPC_ARG_USE_LOCAL_SUBCHANNEL_POOL, 1);
            stubs_.push_back(pb::SessionService::NewStub(grpc::CreateCustomChannel(
                server.address(), grpc::InsecureChannelCredentials(), args)));
        }
        for (int i = 0; i < count; ++i) {
            Stream& s = *streams_.emplace_back(std::make_unique<Stream>());
            pb::WatchRequest r;
            r.set_session_id(sessionId);
            auto* frames = r.mutable_frames();
            frames->set_max_width(32);
            frames->set_max_height(32);
            frames->set_max_rate_hz(1);
            frames->set_fixed_exposure(true);
            frames->set_exposure_ev(0.01f * float(i)); // a distinct subscription each
            s.reader = stubs_[size_t(i) % stubs_.size()]->PrepareAsyncWatch(&s.context, r, &queue_);
            s.reader->StartCall(&s.readTag);
        }
        thread_ = std::thread([this] { readAll(); });
    }
    ~Watchers() {
        for (auto& s : streams_) {
            s->context.TryCancel();
        }
        thread_.join();
    }
    uint64_t events() const { return events_.load(); }

private:
    struct Stream;
    struct Tag {
        Stream* stream;
        bool finish;
    };
    struct Stream {
        grpc::ClientContext context;
        std::unique_ptr<grpc::ClientAsyncReader<pb::Event>> reader;
        pb::Event event;
        grpc::Status status;
        Tag readTag{this, false}, finishTag{this, true};
    };

    void readAll() {
        size_t finished = 0;
        void* tag = nullptr;
        bool ok = false;
        while (finished < streams_.size() && queue_.Next(&tag, &ok)) {
            const Tag& t = *static_cast<Tag*>(tag);
            if (t.finish) {
                ++finished;
            } else if (ok) {
                ++events_; // the first completion is the call's start, counted as well
                t.stream->reader->Read(&t.stream->event, &t.stream->readTag);
            } else {
                t.stream->reader->Finish(&t.stream->status, &t.stream->finishTag);
            }
        }
        queue_.Shutdown();
        while (queue_.Next(&tag, &ok)) {
        }
    }

    std::vector<std::unique_ptr<pb::SessionService::Stub>> stubs_;
    grpc::CompletionQueue queue_;
    std::vector<std::unique_ptr<Stream>> streams_;
    std::atomic<uint64_t> events_{0};
    std::thread thread_;
};

TEST(WatcherLoad, FiveHundredDistinctWatchersKeepPhotonsPerSecondWithinTenPercent) {
    ServerProcess server({"--max-watchers=1000"});
    pb::RenderSettings settings;
    settings.set_width(64);
    settings.set_height(64);
    settings.set_photons_per_iteration(20000);
    settings.set_max_iterations(0);
    const DemoSession demo = openDemoSession(server, settings);
    waitForState(server, demo.sessionId, pb::SESSION_STATE_RUNNING);
    photonsPerSecond(server, demo.sessionId, 1.0); // warm-up
    double best = 0;
    for (int round = 0; round < 3 && best < 0.9; ++round) {
        const double before = photonsPerSecond(server, demo.sessionId, 2.0);
        double watched = 0;
        {
            Watchers watchers(server, demo.sessionId, kWatchers);
            std::this_thread::sleep_for(std::chrono::seconds(2)); // all connected, frames flowing
            const uint64_t events = watchers.events();
            watched = photonsPerSecond(server, demo.sessionId, 2.0);
            EXPECT_GT(watchers.events(), events + kWatchers / 2) << "the watchers got frames";
        }
        const double after = photonsPerSecond(server, demo.sessionId, 2.0);
        const double ratio = watched / (0.5 * (before + after));
        std::printf("round %d: %.0f photons/s idle, %.0f with %d watchers (%.2f)\n", round,
                    0.5 * (before + after), watched, kWatchers, ratio);
        best = std::max(best, ratio);
    }
    EXPECT_GE(best, 0.9);
}

} // namespace
} // namespace ls::test
