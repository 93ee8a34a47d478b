// The server's one HTTP port (cpp-httplib on a bounded worker pool, see http_connection.h):
// GET /metrics (Prometheus text), GET /healthz, the gRPC-Web bridge (grpc_web_bridge.h) and,
// when a web root is given, the built page (static_files.h). Listens from construction until
// stop().
#pragma once

#include "server/grpc_web_bridge.h"
#include "server/http_connection.h"

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <thread>

namespace ls::server {

struct HttpServerOptions {
    std::string address; // host:port
    HttpConnectionLimits limits;
    std::filesystem::path webRoot; // the page's files; empty = no page
};

class HttpServer {
public:
    using Metrics = std::function<std::string()>; // the /metrics body

    // Binds at once; throws std::runtime_error if it cannot. `bridge` may be null (no gRPC-Web).
    HttpServer(HttpServerOptions options, Metrics metrics, std::shared_ptr<GrpcWebBridge> bridge);
    ~HttpServer();
    int port() const { return port_; }
    // Ends bridged calls, stops accepting, waits for the workers.
    void stop();

private:
    BoundedHttpServer server_;
    std::shared_ptr<GrpcWebBridge> bridge_;
    int port_ = 0;
    std::thread thread_;
};

} // namespace ls::server
