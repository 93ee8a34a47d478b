// Server wiring and lifecycle; see server_app.h.
#include "server/server_app.h"

#include "scene/demo_scenes.h"
#include "scene/gltf_builder.h"
#include "server/convert.h"
#include "server/grpc_limits.h"
#include "server/http_server.h"
#include "server/server_credentials.h"
#include "server/services.h"
#include "server/session_restore.h"

#include <csignal>
#include <cstdio>
#include <grpcpp/ext/proto_server_reflection_plugin.h>
#include <grpcpp/health_check_service_interface.h>
#include <grpcpp/server_builder.h>
#include <spdlog/spdlog.h>
#include <thread>

namespace ls::server {

namespace {

// Message limits of the gRPC port; the bridge's in-process channel mirrors them.
constexpr int kMaxReceiveBytes = int(SceneStore::kMaxPartBytes) + (64 << 10);
constexpr int kMaxSendBytes = 256 << 20;
constexpr size_t kMaxQueuedCalls = 1024; // heavy calls waiting for a call worker

// Waits for SIGTERM or SIGINT (blocked in every thread, so only this wait sees them).
int waitForSignal() {
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGTERM);
    sigaddset(&set, SIGINT);
    int signal = 0;
    sigwait(&set, &signal);
    return signal;
}

} // namespace

struct ServerApp::State {
    ServerOptions options;
    Metrics metrics;
    TokenAuth auth;
    std::unique_ptr<CallAdmissions> admissions;
    std::unique_ptr<SceneStore> store;
    std::unique_ptr<SessionManager> sessions;
    std::unique_ptr<WorkerPool> workers;
    std::unique_ptr<SceneServiceImpl> sceneService;
    std::unique_ptr<SessionServiceImpl> sessionService;
    std::unique_ptr<grpc::Server> server;
    std::shared_ptr<GrpcWebBridge> bridge;
    std::unique_ptr<HttpServer> http;
};

ServerApp::ServerApp(ServerOptions options) : state_(std::make_unique<State>()) {
    state_->options = std::move(options);
}

ServerApp::~ServerApp() = default;

int ServerApp::run() {
    State& s = *state_;
    const ServerOptions& o = s.options;
    validate(o);
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGTERM);
    sigaddset(&set, SIGINT);
    pthread_sigmask(SIG_BLOCK, &set, nullptr); // before any thread starts
    if (!o.tokenFile.empty()) {
        s.auth = TokenAuth::fromFile(o.tokenFile);
    }
    s.store = std::make_unique<SceneStore>(o.dataDir, o.limits, s.metrics);
    s.sessions = std::make_unique<SessionManager>(o, s.metrics);
    restoreSessions(*s.store, *s.sessions, o.limits); // before any client can call
    s.admissions = std::make_unique<CallAdmissions>(s.auth);
    s.workers = std::make_unique<WorkerPool>(
        "ls-calls",
        o.callThreads > 0 ? o.callThreads : std::max(2u, std::thread::hardware_concurrency() / 2),
        kMaxQueuedCalls);
    const CallEnvironment env{*s.admissions, s.metrics, *s.workers};
    s.sceneService = std::make_unique<SceneServiceImpl>(env, *s.store, *s.sessions);
    s.sessionService = std::make_unique<SessionServiceImpl>(env, o.limits, *s.store, *s.sessions);

    grpc::EnableDefaultHealthCheckService(true);
    grpc::reflection::InitProtoReflectionServerBuilderPlugin();
    grpc::ServerBuilder builder;
    int port = 0;
    // Without this gRPC sets SO_REUSEPORT, and a second server on a port in use would start and
    // silently take a share of its connections.
    builder.AddChannelArgument(GRPC_ARG_ALLOW_REUSEPORT, 0);
    builder.AddListeningPort(o.listen, serverCredentials(o, s.auth), &port);
    builder.RegisterService(s.sceneService.get());
    builder.RegisterService(s.sessionService.get());
    builder.SetMaxReceiveMessageSize(kMaxReceiveBytes);
    builder.SetMaxSendMessageSize(kMaxSendBytes);
    applyConnectionLimits(builder, o.connections);
    std::vector<std::unique_ptr<grpc::experimental::ServerInterceptorFactoryInterface>> auth;
    auth.push_back(s.admissions->interceptorFactory());
    builder.experimental().SetInterceptorCreators(std::move(auth));
    s.server = builder.BuildAndStart();
    if (!s.server || port == 0) {
        throw std::runtime_error("--listen " + o.listen + ": cannot listen there (in use?)");
    }
    if (!o.http.empty()) {
        grpc::ChannelArguments channelArgs;
        channelArgs.SetMaxReceiveMessageSize(kMaxSendBytes);
        channelArgs.SetMaxSendMessageSize(kMaxReceiveBytes);
        // Leave 8 workers for /healthz, /metrics, the page and unary calls.
        const size_t maxStreams = o.httpThreads - std::min(o.httpThreads / 2, 8u);
        s.bridge = std::make_shared<GrpcWebBridge>(
            s.server->InProcessChannel(channelArgs),
            GrpcWebOptions{size_t(kMaxReceiveBytes), maxStreams, o.corsOrigin});
        HttpConnectionLimits limits;
        limits.workers = o.httpThreads;
        limits.requestDeadline = std::chrono::milliseconds(int64_t(o.httpRequestSeconds * 1000.0));
        s.http = std::make_unique<HttpServer>(
            HttpServerOptions{o.http, limits, o.webRoot, {o.tlsCert, o.tlsKey, o.tlsClientCa}},
            [&s] {
                return s.metrics.prometheusText(s.sessions->count(),
                                                s.sessions->photonsPerSecond());
            },
            s.bridge);
    }
    const std::string host = o.listen.substr(0, o.listen.rfind(':'));
    std::printf("lightscope-server: gRPC on %s:%d (%s%s)\n", host.c_str(), port,
                o.tlsCert.empty()       ? "plaintext"
                : o.tlsClientCa.empty() ? "TLS"
                                        : "mutual TLS",
                s.auth.enabled() ? ", bearer tokens" : "");
    if (s.http) {
        const std::string url = std::string(s.http->scheme()) + "://" +
                                o.http.substr(0, o.http.rfind(':')) + ":" +
                                std::to_string(s.http->port()) + "/";
        std::printf("lightscope-server: metrics on %smetrics, gRPC-Web on %s\n", url.c_str(),
                    url.c_str());
        if (!o.webRoot.empty()) {
            std::printf("lightscope-server: open %s in a browser\n", url.c_str());
        }
    }
    if (o.demo) {
        const std::vector<uint8_t> glb = makeCornellBox(CornellLight::Area).toGlb();
        const StoredScene demo = s.store->importFile(
            "cornell_area.glb",
            std::string_view(reinterpret_cast<const char*>(glb.data()), glb.size()));
        const auto scene = s.store->scene(demo.id);
        auto [engine, filled] =
            settingsFromProto({}, *scene, o.limits, mapLookup(*s.store, demo.id));
        const auto session = s.sessions->create(demo.id, *scene, engine, filled, {}, false);
        std::printf("lightscope-server: demo scene %s, session %s rendering\n", demo.id.c_str(),
                    session->id().c_str());
    }
    std::printf("lightscope-server: ready; stop with Ctrl-C or SIGTERM\n");
    std::fflush(stdout);

    const int signal = waitForSignal();
    spdlog::info("received signal {}: shutting down", signal);
    s.sessions->shutdown(); // streams end with UNAVAILABLE
    if (s.http) {
        s.http->stop(); // bridged calls cancelled, HTTP workers joined
    }
    s.server->Shutdown(std::chrono::system_clock::now() + std::chrono::seconds(5));
    s.workers->stop(); // after the server: queued calls still finish (UNAVAILABLE)
    s.store->discardUploads();
    spdlog::info("stopped");
    return 0;
}

} // namespace ls::server
