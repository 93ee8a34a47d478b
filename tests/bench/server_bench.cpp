// Benchmark (not a test): the render server on loopback, as a real process driven over gRPC.
// Prints JSON with
//   - camera latency: SetCamera sent -> first frame of the new view received (median, 512^2 PNG,
//     demo scene), against the 100 ms goal;
//   - stream throughput: a 64^3 volume and 1,000 particles subscribed at 30 updates/s (events/s,
//     bytes per volume update, MB/s);
//   - server cost: a session's photons/s against the same passes run in-process (goal < 5 %);
//   - load: N watchers on one session plus 8 sessions for T seconds, the server's peak RSS;
//   - the gRPC-Web bridge: unary round trips through the HTTP port against native gRPC (p50,
//     p99 of --calls calls, goal < 1 ms added at p50), and the stream of a 64^3 volume and 1,000
//     particles through the bridge (updates/s against the session's passes/s, bytes/s).
#include "scene/gltf_loader.h"
#include "server/grpc_web_frames.h"
#include "server/session_helpers.h"
#include "session/live_session.h"
#include "support/statistics.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <httplib.h>
#include <thread>

namespace ls::test {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

pb::RenderSettings settingsOf(uint32_t size, uint64_t photons) {
    pb::RenderSettings s;
    s.set_width(size);
    s.set_height(size);
    s.set_photons_per_iteration(photons);
    return s;
}

void setCamera(const ServerProcess& server, const std::string& session, float z) {
    pb::SetCameraRequest r;
    r.set_session_id(session);
    auto* cam = r.mutable_camera();
    cam->mutable_position()->set_y(1);
    cam->mutable_position()->set_z(z);
    cam->mutable_forward()->set_z(-1);
    cam->mutable_up()->set_y(1);
    pb::SessionInfo info;
    grpc::ClientContext c;
    server.sessions()->SetCamera(&c, r, &info);
}

void closeSession(const ServerProcess& server, const std::string& sessionId) {
    pb::SessionRef ref;
    ref.set_session_id(sessionId);
    grpc::ClientContext c;
    pb::SessionInfo closed;
    server.sessions()->CloseSession(&c, ref, &closed);
}

std::string cameraLatency(const ServerProcess& server, uint64_t photons, int repeats) {
    const DemoSession demo = openDemoSession(server, settingsOf(512, photons));
    pb::WatchRequest w;
    w.set_session_id(demo.sessionId);
    w.mutable_frames()->set_encoding(pb::FRAME_ENCODING_PNG);
    std::vector<double> latencies;
    Clock::time_point sent;
    uint64_t waitingFor = 0; // scene version that follows the change; 0 = none pending
    int framesSinceChange = 0;
    watchUntil(
        server, w,
        [&](const pb::Event& e) {
            if (e.has_scene_changed() && waitingFor == 1) {
                waitingFor = e.scene_changed().scene_version();
            }
            if (!e.has_frame()) {
                return false;
            }
            if (waitingFor > 1 && e.frame().scene_version() >= waitingFor) {
                latencies.push_back(msSince(sent));
                waitingFor = 0;
                framesSinceChange = 0;
            } else if (waitingFor == 0 && ++framesSinceChange >= 3) {
                sent = Clock::now();
                waitingFor = 1;
                setCamera(server, demo.sessionId, 3.0f + 0.1f * float(latencies.size()));
            }
            return int(latencies.size()) >= repeats;
        },
        300);
    char json[256];
    std::snprintf(json, sizeof json,
                  "{\"photons_per_iteration\": %llu, \"image\": 512, \"camera_to_frame_ms\": %.1f, "
                  "\"samples\": %zu, \"goal_ms\": 100}",
                  static_cast<unsigned long long>(photons), median(latencies), latencies.size());
    closeSession(server, demo.sessionId);
    return json;
}

// A session on a small image (this measures the stream, not the SPPM gather) with a 64^3 volume
// and an emitter of 1,000 particles.
DemoSession openStreamSession(const ServerProcess& server) {
    const DemoSession demo = openDemoSession(server, settingsOf(64, 16000));
    pb::AddVolumeRequest v;
    v.set_session_id(demo.sessionId);
    v.mutable_volume()->set_resolution(64);
    pb::AddEmitterRequest e;
    e.set_session_id(demo.sessionId);
    e.mutable_emitter()->mutable_centre()->set_y(1);
    e.mutable_emitter()->set_radius(0.5f);
    e.mutable_emitter()->set_spawn_per_step(1000);
    e.mutable_emitter()->set_max_particles(1000);
    e.mutable_emitter()->set_lifetime_steps(100000);
    pb::ToolInfo tool;
    grpc::ClientContext vc, ec;
    server.sessions()->AddVolume(&vc, v, &tool);
    server.sessions()->AddEmitter(&ec, e, &tool);
    return demo;
}

// Volumes and particles at 30 updates/s.
pb::WatchRequest streamRequest(const std::string& sessionId) {
    pb::WatchRequest w;
    w.set_session_id(sessionId);
    w.mutable_volumes()->set_max_rate_hz(30);
    w.mutable_particles()->set_max_rate_hz(30);
    return w;
}

std::string throughput(const ServerProcess& server, double seconds) {
    const DemoSession demo = openStreamSession(server);
    const pb::WatchRequest w = streamRequest(demo.sessionId);
    size_t volumes = 0, particles = 0, bytes = 0, volumeBytes = 0, rawBytes = 0, particleCount = 0;
    const auto start = Clock::now();
    watchUntil(
        server, w,
        [&](const pb::Event& ev) {
            bytes += ev.ByteSizeLong();
            if (ev.has_volume()) {
                ++volumes;
                volumeBytes = ev.volume().radiance().size();
                rawBytes = ev.volume().raw_bytes();
            }
            if (ev.has_particles()) {
                ++particles;
                particleCount = size_t(ev.particles().particles_size());
            }
            return msSince(start) > seconds * 1000;
        },
        seconds + 30);
    const double s = msSince(start) / 1000;
    const pb::SessionInfo info = sessionInfo(server, demo.sessionId);
    char json[512];
    std::snprintf(json, sizeof json,
                  "{\"volume_updates_per_s\": %.1f, \"particle_updates_per_s\": %.1f, "
                  "\"session_iterations_per_s\": %.1f, \"particles\": %zu, "
                  "\"volume64_bytes\": %zu, \"volume64_raw_bytes\": %zu, \"mb_per_s\": %.2f, "
                  "\"goal_updates_per_s\": 30}",
                  double(volumes) / s, double(particles) / s,
                  double(info.progress().iteration()) / s, particleCount, volumeBytes, rawBytes,
                  double(bytes) / s / 1e6);
    closeSession(server, demo.sessionId);
    return json;
}

double percentile(std::vector<double> v, double p) {
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, size_t(p * double(v.size())))];
}

httplib::Headers grpcWebHeaders() {
    return {{"Content-Type", "application/grpc-web+proto"}, {"X-Grpc-Web", "1"}};
}

// GetSession `calls` times natively and through the bridge (one keep-alive connection each,
// alternating so that both see the same load); p50 and p99 in ms.
std::string bridgeUnary(const ServerProcess& server, int calls) {
    const DemoSession demo = openDemoSession(server, settingsOf(64, 16000));
    pb::SessionRef ref;
    ref.set_session_id(demo.sessionId);
    const std::string body = server::grpcweb::dataFrame(ref.SerializeAsString());
    httplib::Client http("127.0.0.1", server.httpPort());
    http.set_keep_alive(true);
    http.set_tcp_nodelay(true); // as browsers do
    const auto stub = server.sessions();
    std::vector<double> native, bridged;
    int failures = 0;
    for (int i = 0; i < calls; ++i) {
        auto start = Clock::now();
        pb::SessionInfo info;
        grpc::ClientContext c;
        failures += stub->GetSession(&c, ref, &info).ok() ? 0 : 1;
        native.push_back(msSince(start));
        start = Clock::now();
        const auto reply = http.Post("/lightscope.v1.SessionService/GetSession", grpcWebHeaders(),
                                     body, "application/grpc-web+proto");
        const bool ok =
            reply && reply->status == 200 && reply->body.find("grpc-status:0") != std::string::npos;
        failures += ok ? 0 : 1;
        bridged.push_back(msSince(start));
    }
    closeSession(server, demo.sessionId);
    char json[384];
    std::snprintf(json, sizeof json,
                  "{\"calls\": %d, \"native_p50_ms\": %.3f, \"native_p99_ms\": %.3f, "
                  "\"bridge_p50_ms\": %.3f, \"bridge_p99_ms\": %.3f, \"added_p50_ms\": %.3f, "
                  "\"failures\": %d, \"goal_added_p50_ms\": 1}",
                  calls, percentile(native, 0.5), percentile(native, 0.99),
                  percentile(bridged, 0.5), percentile(bridged, 0.99),
                  percentile(bridged, 0.5) - percentile(native, 0.5), failures);
    return json;
}

// The volume and particle stream through the bridge for `seconds`: frames parsed as they come.
std::string bridgeStream(const ServerProcess& server, double seconds) {
    const DemoSession demo = openStreamSession(server);
    httplib::Client http("127.0.0.1", server.httpPort());
    http.set_read_timeout(std::chrono::seconds(30));
    httplib::Request request;
    request.method = "POST";
    request.path = "/lightscope.v1.SessionService/Watch";
    request.headers = grpcWebHeaders();
    request.body = server::grpcweb::dataFrame(streamRequest(demo.sessionId).SerializeAsString());
    std::string pending;
    size_t bytes = 0, volumes = 0, particles = 0;
    const auto start = Clock::now();
    request.content_receiver = [&](const char* data, size_t size, uint64_t, uint64_t) {
        bytes += size;
        pending.append(data, size);
        while (pending.size() >= 5) {
            const uint32_t length = (uint32_t(uint8_t(pending[1])) << 24) |
                                    (uint32_t(uint8_t(pending[2])) << 16) |
                                    (uint32_t(uint8_t(pending[3])) << 8) | uint8_t(pending[4]);
            if (pending.size() < 5 + length) {
                break;
            }
            pb::Event event;
            if (pending[0] == 0 && event.ParseFromArray(pending.data() + 5, int(length))) {
                volumes += event.has_volume() ? 1 : 0;
                particles += event.has_particles() ? 1 : 0;
            }
            pending.erase(0, 5 + length);
        }
        return msSince(start) < seconds * 1000; // false ends (cancels) the stream
    };
    httplib::Response response;
    httplib::Error error = httplib::Error::Success;
    http.send(request, response, error);
    const double s = msSince(start) / 1000;
    const pb::SessionInfo info = sessionInfo(server, demo.sessionId);
    closeSession(server, demo.sessionId);
    char json[384];
    std::snprintf(json, sizeof json,
                  "{\"seconds\": %.1f, \"volume_updates_per_s\": %.1f, "
                  "\"particle_updates_per_s\": %.1f, \"session_iterations_per_s\": %.1f, "
                  "\"bytes_per_s\": %.0f}",
                  s, double(volumes) / s, double(particles) / s,
                  double(info.progress().iteration()) / s, double(bytes) / s);
    return json;
}

std::string serverCost(const ServerProcess& server, unsigned threads, int iterations) {
    const uint64_t photons = 200000;
    pb::RenderSettings settings = settingsOf(512, photons);
    settings.set_max_iterations(uint32_t(iterations));
    const DemoSession demo = openDemoSession(server, settings);
    const pb::SessionInfo done =
        waitForState(server, demo.sessionId, pb::SESSION_STATE_FINISHED, 600);
    const double served = done.progress().photons_per_second();

    const std::string glb = demoSceneGlb();
    const Scene scene =
        loadGltfMemory({reinterpret_cast<const uint8_t*>(glb.data()), glb.size()}, "demo");
    ThreadPool pool(threads);
    RenderSettings engine;
    engine.sppm.width = engine.sppm.height = 512;
    engine.photonsPerIteration = photons;
    LiveSession live(scene, engine, std::nullopt, pool);
    std::vector<double> rates;
    for (int i = 0; i < iterations; ++i) {
        live.trace();
        const IterationStats st = live.consume();
        rates.push_back(double(st.photons) / (st.traceSeconds + st.gatherSeconds));
    }
    // The session reports photons/s over its last 8 passes; compare like with like.
    std::vector<double> last(rates.end() - std::min<ptrdiff_t>(8, ptrdiff_t(rates.size())),
                             rates.end());
    double direct = 0;
    for (double r : last) {
        direct += 1.0 / r;
    }
    direct = double(last.size()) / direct;
    char json[256];
    std::snprintf(json, sizeof json,
                  "{\"session_photons_per_s\": %.0f, \"direct_photons_per_s\": %.0f, "
                  "\"server_cost\": %.3f, \"goal_server_cost\": 0.05}",
                  served, direct, 1.0 - served / direct);
    return json;
}

std::string load(const ServerProcess& server, int watchers, int sessions, double seconds) {
    std::vector<DemoSession> open;
    for (int i = 0; i < sessions; ++i) {
        open.push_back(openDemoSession(server, settingsOf(128, 10000)));
        addSphereProbe(server, open.back().sessionId, 0, 1, 0, 0.1f);
    }
    const long before = server.residentKb();
    std::atomic<bool> stop{false};
    std::atomic<size_t> events{0};
    std::vector<std::thread> threads;
    for (int i = 0; i < watchers; ++i) {
        threads.emplace_back([&, i] {
            pb::WatchRequest w;
            w.set_session_id(open[0].sessionId);
            w.set_progress(true);
            w.mutable_frames()->set_encoding(i % 2 ? pb::FRAME_ENCODING_PNG
                                                   : pb::FRAME_ENCODING_HALF);
            w.mutable_probes()->set_cube_map(true);
            // Every fourth watcher stalls (reads nothing) to hold flow control shut.
            watchUntil(
                server, w,
                [&](const pb::Event&) {
                    ++events;
                    if (i % 4 == 3) {
                        while (!stop) {
                            std::this_thread::sleep_for(std::chrono::milliseconds(50));
                        }
                    }
                    return stop.load();
                },
                seconds + 30);
        });
    }
    long peak = before;
    const auto start = Clock::now();
    while (msSince(start) < seconds * 1000) {
        std::this_thread::sleep_for(std::chrono::milliseconds(500));
        peak = std::max(peak, server.residentKb());
    }
    stop = true;
    for (auto& t : threads) {
        t.join();
    }
    std::this_thread::sleep_for(std::chrono::seconds(1));
    const long after = server.residentKb();
    char json[384];
    std::snprintf(json, sizeof json,
                  "{\"watchers\": %d, \"sessions\": %d, \"seconds\": %.0f, \"events\": %zu, "
                  "\"rss_before_mb\": %.1f, \"rss_peak_mb\": %.1f, \"rss_after_mb\": %.1f, "
                  "\"server_alive\": %s}",
                  watchers, sessions, seconds, events.load(), before / 1024.0, peak / 1024.0,
                  after / 1024.0, server.residentKb() > 0 ? "true" : "false");
    return json;
}

} // namespace
} // namespace ls::test

int main(int argc, char** argv) {
    CLI::App app{"Render-server benchmark on loopback: camera latency, stream throughput, server "
                 "cost, load (JSON, medians)"};
    unsigned threads = 2;
    int repeats = 9, iterations = 12, watchers = 100, sessions = 8;
    double streamSeconds = 10, loadSeconds = 60;
    int calls = 1000;
    bool bridgeOnly = false;
    app.add_option("-j,--threads", threads, "Render threads")->capture_default_str();
    app.add_option("--repeats", repeats, "Camera changes measured")->capture_default_str();
    app.add_option("--iterations", iterations, "Passes for the server-cost comparison")
        ->capture_default_str();
    app.add_option("--stream-seconds", streamSeconds, "Length of the throughput run (s)")
        ->capture_default_str();
    app.add_option("--watchers", watchers, "Watchers of the load run")->capture_default_str();
    app.add_option("--sessions", sessions, "Sessions of the load run")->capture_default_str();
    app.add_option("--load-seconds", loadSeconds, "Length of the load run (s); 0 = skip")
        ->capture_default_str();
    app.add_option("--calls", calls, "Unary calls of the bridge comparison")->capture_default_str();
    app.add_flag("--bridge-only", bridgeOnly, "Only the gRPC-Web bridge measurements");
    CLI11_PARSE(app, argc, argv);
    using namespace ls::test;
    ServerProcess server({"--threads=" + std::to_string(threads), "--max-sessions=16"});
    const std::string bridge = "{\"unary\": " + bridgeUnary(server, calls) +
                               ", \"stream\": " + bridgeStream(server, streamSeconds) + "}";
    if (bridgeOnly) {
        std::printf("{\"benchmark\": \"server\", \"bridge\": %s}\n", bridge.c_str());
        return 0;
    }
    const std::string latencyDefault = cameraLatency(server, 200000, repeats);
    const std::string latencyInteractive = cameraLatency(server, 16000, repeats);
    const std::string stream = throughput(server, streamSeconds);
    const std::string cost = serverCost(server, threads, iterations);
    std::printf("{\"benchmark\": \"server\", \"camera_latency\": [%s, %s],\n \"stream\": %s,\n "
                "\"cost\": %s,\n \"bridge\": %s",
                latencyDefault.c_str(), latencyInteractive.c_str(), stream.c_str(), cost.c_str(),
                bridge.c_str());
    if (loadSeconds > 0) {
        std::printf(",\n \"load\": %s", load(server, watchers, sessions, loadSeconds).c_str());
    }
    std::printf("}\n");
    return 0;
}
