// Benchmark (not a test): watchers do not slow rendering, against a real server. With --watchers
// watchers (500) on distinct frame subscriptions (one encode each per state, none shared), a
// session's photons per second is measured in rounds of idle, watched, idle. Encoding runs on the
// event encoders, not on the scheduler's thread, and picking the next session to run waits for no
// session's lock. Prints JSON: each round's photons/s idle (the mean of before and after) and
// watched, their ratio, the median ratio and the frames the watchers received. Goal (issue 9,
// item 7): the median ratio >= 0.9.
#include "server/session_helpers.h"
#include "support/statistics.h"

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <thread>

namespace ls::test {
namespace {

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

} // namespace
} // namespace ls::test

int main(int argc, char** argv) {
    CLI::App app{"Photons/s of a session with many watchers on distinct subscriptions against "
                 "none, on a real server (JSON)"};
    int watchers = 500, rounds = 5;
    double seconds = 2;
    app.add_option("--watchers", watchers, "Watch streams, each with its own frame subscription")
        ->capture_default_str();
    app.add_option("--rounds", rounds, "Rounds of idle, watched, idle")->capture_default_str();
    app.add_option("--seconds", seconds, "Length of each measurement (s)")->capture_default_str();
    CLI11_PARSE(app, argc, argv);
    using namespace ls::test;
    ServerProcess server({"--max-watchers=" + std::to_string(std::max(watchers, 1) * 2)});
    pb::RenderSettings settings;
    settings.set_width(64);
    settings.set_height(64);
    settings.set_photons_per_iteration(20000);
    settings.set_max_iterations(0);
    const DemoSession demo = openDemoSession(server, settings);
    waitForState(server, demo.sessionId, pb::SESSION_STATE_RUNNING);
    photonsPerSecond(server, demo.sessionId, 1.0); // warm-up
    std::vector<double> ratios;
    std::string roundsJson;
    for (int round = 0; round < rounds; ++round) {
        const double before = photonsPerSecond(server, demo.sessionId, seconds);
        double watched = 0, framesPerSecond = 0;
        {
            Watchers w(server, demo.sessionId, watchers);
            std::this_thread::sleep_for(std::chrono::seconds(2)); // all connected, frames flowing
            const uint64_t events = w.events();
            watched = photonsPerSecond(server, demo.sessionId, seconds);
            framesPerSecond = double(w.events() - events) / seconds;
        }
        const double after = photonsPerSecond(server, demo.sessionId, seconds);
        const double idle = 0.5 * (before + after);
        ratios.push_back(watched / idle);
        char line[200];
        std::snprintf(line, sizeof line,
                      "%s\n  {\"idle\": %.0f, \"watched\": %.0f, \"ratio\": %.3f, "
                      "\"frames_per_second\": %.0f}",
                      round ? "," : "", idle, watched, ratios.back(), framesPerSecond);
        roundsJson += line;
    }
    const double ratio = median(ratios);
    std::printf("{\"benchmark\": \"watchers\", \"watchers\": %d, \"seconds\": %.1f,\n"
                " \"rounds\": [%s],\n \"median_ratio\": %.3f,\n"
                " \"goals\": {\"photons_within_10_percent\": %s}}\n",
                watchers, seconds, roundsJson.c_str(), ratio, ratio >= 0.9 ? "true" : "false");
    return server.stop() == 0 ? 0 : 1;
}
