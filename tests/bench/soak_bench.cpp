// Benchmark (not a test): a soak run of the render server on loopback, as a real process. One
// reference session renders throughout; for --seconds, mixed traffic runs beside it:
//   - uploads of distinct scenes, each deleted again, and uploads begun and abandoned;
//   - session churn: sessions created (BVH build), read and closed;
//   - watchers that connect, read a little and vanish (deadline or cancel);
//   - bad requests (unknown ids, bad paths, bad settings);
//   - slow-loris sockets on the gRPC and HTTP ports that send one byte a second;
//   - a prober calling GetSession on the reference session every 20 ms.
// Prints JSON: the server's RSS, all of it and the anonymous part (what it allocated, without
// shared libraries' pages): cold (before any traffic), at the start of the measured --seconds
// (after --warmup-seconds of traffic, which load the image module and its libraries and give
// threads their arenas, once), at their end, and settled (after the traffic has stopped and the
// server has had --settle-seconds to let go of expired uploads and closed sessions). Growth of
// the anonymous part from start to settled is what the traffic left behind. Then the prober's
// p50/p99 latency, the reference session's photons/s (wall clock) on an idle server against
// during the traffic, and counts per kind of traffic. Goals (issue 9): settled anonymous RSS
// growth < 10 %, p99 < 50 ms, photons/s within 10 %.
#include "server/session_helpers.h"
#include "support/statistics.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <sys/socket.h>
#include <thread>
#include <unistd.h>

namespace ls::test {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

pb::RenderSettings referenceSettings() {
    pb::RenderSettings s;
    s.set_width(128);
    s.set_height(128);
    s.set_photons_per_iteration(50000);
    s.set_max_iterations(0);
    return s;
}

uint64_t photons(const ServerProcess& server, const std::string& sessionId) {
    return sessionInfo(server, sessionId).progress().photons();
}

// The server's resident memory: all of it, and what it allocated (without the pages of shared
// libraries, which the image module brings in once, when the first texture is decoded).
struct Memory {
    long totalKb, anonKb;
};

Memory memory(const ServerProcess& server) {
    return {server.residentKb(), server.anonymousResidentKb()};
}

struct Counts {
    std::atomic<uint64_t> uploads{0}, abandoned{0}, sessions{0}, watchers{0}, badRequests{0},
        slowBytes{0};
};

void uploads(const ServerProcess& server, const std::atomic<bool>& stop, Counts& n) {
    auto stub = server.scenes();
    const std::string glb = demoSceneGlb();
    for (uint64_t i = 0; !stop; ++i) {
        pb::SceneInfo info;
        if (upload(*stub, {{"cornell.glb", glb}, {"note.txt", std::to_string(i)}}, &info).ok()) {
            pb::DeleteSceneRequest d;
            d.set_scene_id(info.scene_id());
            pb::DeleteSceneResponse deleted;
            grpc::ClientContext c;
            stub->DeleteScene(&c, d, &deleted);
            ++n.uploads;
        }
        pb::BeginUploadRequest b; // begun and never finished: --upload-expiry discards it
        auto* f = b.add_files();
        f->set_path("abandoned.glb");
        f->set_size(1 << 20);
        f->set_sha256(std::string(64, 'a'));
        pb::BeginUploadResponse begun;
        grpc::ClientContext c;
        if (stub->BeginUpload(&c, b, &begun).ok()) {
            ++n.abandoned;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
}

void sessionChurn(const ServerProcess& server, const std::string& sceneId,
                  const std::atomic<bool>& stop, Counts& n) {
    auto stub = server.sessions();
    while (!stop) {
        pb::CreateSessionRequest r;
        r.set_scene_id(sceneId);
        r.mutable_settings()->set_width(64);
        r.mutable_settings()->set_height(64);
        r.set_start_paused(true);
        pb::SessionInfo info;
        grpc::ClientContext c;
        if (stub->CreateSession(&c, r, &info).ok()) {
            pb::SessionRef ref;
            ref.set_session_id(info.session_id());
            grpc::ClientContext g, x;
            stub->GetSession(&g, ref, &info);
            stub->CloseSession(&x, ref, &info);
            ++n.sessions;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
}

void vanishingWatchers(const ServerProcess& server, const std::string& sessionId,
                       const std::atomic<bool>& stop, Counts& n) {
    auto stub = server.sessions();
    for (int i = 0; !stop; ++i) {
        pb::WatchRequest w;
        w.set_session_id(sessionId);
        w.set_progress(true);
        w.mutable_frames()->set_max_width(32 + uint32_t(i % 64)); // a new subscription each
        grpc::ClientContext c;
        c.set_deadline(std::chrono::system_clock::now() + std::chrono::milliseconds(300));
        auto reader = stub->Watch(&c, w);
        pb::Event e;
        for (int k = 0; k < 3 && reader->Read(&e); ++k) {
        }
        if (i % 2) {
            c.TryCancel(); // gone without a word; the others run into their deadline
        }
        reader->Finish();
        ++n.watchers;
    }
}

void badRequests(const ServerProcess& server, const std::atomic<bool>& stop, Counts& n) {
    auto sessions = server.sessions();
    auto scenes = server.scenes();
    while (!stop) {
        pb::SessionRef ref;
        ref.set_session_id("no-such-session");
        pb::SessionInfo info;
        grpc::ClientContext a;
        sessions->GetSession(&a, ref, &info);
        pb::BeginUploadRequest b;
        b.add_files()->set_path("../../etc/passwd.glb");
        pb::BeginUploadResponse begun;
        grpc::ClientContext c;
        scenes->BeginUpload(&c, b, &begun);
        pb::CreateSessionRequest r;
        r.set_scene_id(std::string(64, '0'));
        r.mutable_settings()->set_width(1u << 30);
        grpc::ClientContext d;
        sessions->CreateSession(&d, r, &info);
        n.badRequests += 3;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
}

// Connections that send one byte a second and never finish a request.
void slowLoris(int port, const std::atomic<bool>& stop, Counts& n) {
    const std::string preface = "PRI * HTTP/2.0\r\n\r\nSM\r\n\r\nGET / HTTP/1.1\r\nHost: x\r\n";
    int s = connectLoopback(port);
    for (size_t i = 0; !stop; ++i) {
        if (s < 0 || ::send(s, &preface[i % preface.size()], 1, MSG_NOSIGNAL) != 1) {
            if (s >= 0) {
                ::close(s);
            }
            s = connectLoopback(port); // the server closed it: come back
        } else {
            ++n.slowBytes;
        }
        std::this_thread::sleep_for(std::chrono::seconds(1));
    }
    if (s >= 0) {
        ::close(s);
    }
}

} // namespace
} // namespace ls::test

int main(int argc, char** argv) {
    CLI::App app{"Soak run of the render server on loopback: mixed traffic beside one rendering "
                 "session; RSS, GetSession latency and photons/s (JSON)"};
    unsigned threads = 2;
    double seconds = 60, idleSeconds = 10, warmupSeconds = 5, settleSeconds = 10;
    app.add_option("-j,--threads", threads, "Render threads")->capture_default_str();
    app.add_option("--seconds", seconds, "Length of the mixed traffic (s)")->capture_default_str();
    app.add_option("--idle-seconds", idleSeconds, "Photons/s measured on the idle server (s)")
        ->capture_default_str();
    app.add_option("--warmup-seconds", warmupSeconds,
                   "Traffic before the measured --seconds: what it loads once (the image module, "
                   "thread arenas) is not counted as growth (s)")
        ->capture_default_str();
    app.add_option("--settle-seconds", settleSeconds,
                   "Wait after the traffic before the settled RSS is read (s)")
        ->capture_default_str();
    CLI11_PARSE(app, argc, argv);
    using namespace ls::test;
    ServerProcess server({"--threads=" + std::to_string(threads), "--upload-expiry=5"});
    const DemoSession reference = openDemoSession(server, referenceSettings());
    photonsPerSecond(server, reference.sessionId, 2.0); // warm-up
    const double idle = photonsPerSecond(server, reference.sessionId, idleSeconds);
    const Memory cold = memory(server);

    std::atomic<bool> stop{false};
    Counts n;
    std::vector<std::thread> traffic;
    traffic.emplace_back([&] { uploads(server, stop, n); });
    traffic.emplace_back([&] { sessionChurn(server, reference.sceneId, stop, n); });
    for (int i = 0; i < 2; ++i) {
        traffic.emplace_back([&] { vanishingWatchers(server, reference.sessionId, stop, n); });
    }
    traffic.emplace_back([&] { badRequests(server, stop, n); });
    const int grpcPort = std::stoi(server.address().substr(server.address().rfind(':') + 1));
    for (int i = 0; i < 4; ++i) {
        traffic.emplace_back([&, i] { slowLoris(i % 2 ? server.httpPort() : grpcPort, stop, n); });
    }
    std::this_thread::sleep_for(std::chrono::duration<double>(warmupSeconds));
    const Memory before = memory(server);
    std::vector<double> latencies;
    const uint64_t photonsBefore = photons(server, reference.sessionId);
    const auto start = Clock::now();
    auto stub = server.sessions();
    pb::SessionRef ref;
    ref.set_session_id(reference.sessionId);
    while (msSince(start) < seconds * 1000.0) {
        const auto t = Clock::now();
        pb::SessionInfo info;
        grpc::ClientContext c;
        stub->GetSession(&c, ref, &info);
        latencies.push_back(msSince(t));
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    const double loaded =
        double(photons(server, reference.sessionId) - photonsBefore) / (msSince(start) / 1000.0);
    const Memory end = memory(server);
    stop = true;
    for (auto& t : traffic) {
        t.join();
    }
    std::this_thread::sleep_for(std::chrono::duration<double>(settleSeconds));
    const Memory settled = memory(server);
    std::sort(latencies.begin(), latencies.end());
    const double p99 = latencies[latencies.size() * 99 / 100];
    const auto growth = [&](const Memory& m) {
        return double(m.anonKb) / double(before.anonKb) - 1;
    };
    std::printf(
        "{\"benchmark\": \"soak\", \"seconds\": %.0f, \"threads\": %u,\n"
        " \"rss_mb\": {\"cold\": %.1f, \"start\": %.1f, \"end\": %.1f, \"settled\": %.1f},\n"
        " \"anon_rss_mb\": {\"cold\": %.1f, \"start\": %.1f, \"end\": %.1f, "
        "\"settled\": %.1f, "
        "\"end_growth\": %.3f, \"settled_growth\": %.3f},\n"
        " \"get_session_ms\": {\"calls\": %zu, \"p50\": %.2f, \"p99\": %.2f, "
        "\"max\": %.2f},\n"
        " \"photons_per_second\": {\"idle\": %.0f, \"traffic\": %.0f, \"ratio\": %.3f},\n"
        " \"traffic\": {\"uploads\": %llu, \"abandoned_uploads\": %llu, \"sessions\": "
        "%llu, \"watchers\": %llu, \"bad_requests\": %llu, \"slow_loris_bytes\": %llu},\n"
        " \"goals\": {\"settled_anon_rss_growth_below_10_percent\": %s, "
        "\"p99_below_50_ms\": %s, \"photons_within_10_percent\": %s}}\n",
        seconds, threads, cold.totalKb / 1024.0, before.totalKb / 1024.0, end.totalKb / 1024.0,
        settled.totalKb / 1024.0, cold.anonKb / 1024.0, before.anonKb / 1024.0, end.anonKb / 1024.0,
        settled.anonKb / 1024.0, growth(end), growth(settled), latencies.size(), median(latencies),
        p99, latencies.back(), idle, loaded, loaded / idle, (unsigned long long)n.uploads.load(),
        (unsigned long long)n.abandoned.load(), (unsigned long long)n.sessions.load(),
        (unsigned long long)n.watchers.load(), (unsigned long long)n.badRequests.load(),
        (unsigned long long)n.slowBytes.load(), growth(settled) < 0.1 ? "true" : "false",
        p99 < 50 ? "true" : "false", loaded > 0.9 * idle ? "true" : "false");
    return server.stop() == 0 ? 0 : 1;
}
