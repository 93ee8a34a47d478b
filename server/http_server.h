// The server's one HTTP port (cpp-httplib on a bounded worker pool, see http_connection.h):
// GET /metrics (Prometheus text), GET /healthz, the gRPC-Web bridge (grpc_web_bridge.h) and,
// when a web root is given, the built page (static_files.h); over TLS when given the
// certificate (http_tls.h). Listens from construction until stop().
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
    HttpTlsFiles tls;              // not enabled: plaintext HTTP
};

class HttpServer {
public:
    using Metrics = std::function<std::string()>; // the /metrics body

    // Binds at once; throws std::runtime_error if it cannot, or if a TLS file cannot be used.
    // `bridge` may be null (no gRPC-Web).
    HttpServer(HttpServerOptions options, Metrics metrics, std::shared_ptr<GrpcWebBridge> bridge);
    ~HttpServer();
    int port() const { return port_; }
    const char* scheme() const { return tls_ ? "https" : "http"; }
    // Ends bridged calls, stops accepting, waits for the workers.
    void stop();

private:
    std::shared_ptr<const HttpTlsContext> tls_;
    BoundedHttpServer server_;
    std::shared_ptr<GrpcWebBridge> bridge_;
    int port_ = 0;
    std::thread thread_;
};

} // namespace ls::server
