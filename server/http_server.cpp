// The HTTP port's routes and lifecycle; see http_server.h.
#include "server/http_server.h"

#include "core/thread_name.h"
#include "server/static_files.h"

#include <stdexcept>

namespace ls::server {

HttpServer::HttpServer(HttpServerOptions options, Metrics metrics,
                       std::shared_ptr<GrpcWebBridge> bridge)
    : tls_(options.tls.enabled() ? std::make_shared<HttpTlsContext>(options.tls) : nullptr),
      server_(options.limits, tls_), bridge_(std::move(bridge)) {
    const std::string& address = options.address;
    const auto colon = address.rfind(':');
    if (colon == std::string::npos) {
        throw std::runtime_error("--http " + address + ": expected host:port");
    }
    std::string host = address.substr(0, colon);
    if (host.size() >= 2 && host.front() == '[') {
        host = host.substr(1, host.size() - 2);
    }
    int port = 0;
    try {
        port = std::stoi(address.substr(colon + 1));
    } catch (const std::exception&) {
        throw std::runtime_error("--http " + address + ": the port is not a number");
    }
    server_.Get("/metrics", [metrics = std::move(metrics)](const httplib::Request&,
                                                           httplib::Response& response) {
        response.set_content(metrics(), "text/plain; version=0.0.4");
    });
    server_.Get("/healthz", [](const httplib::Request&, httplib::Response& response) {
        response.set_content("ok\n", "text/plain");
    });
    if (bridge_) {
        bridge_->install(server_);
    }
    if (!options.webRoot.empty()) {
        serveStaticFiles(server_, options.webRoot);
    }
    port_ = port == 0 ? server_.bind_to_any_port(host) : port;
    if (port_ <= 0 || (port != 0 && !server_.bind_to_port(host, port))) {
        throw std::runtime_error("--http " + address + ": cannot listen there (in use?)");
    }
    thread_ = std::thread([this] {
        nameThisThread("ls-http"); // and httplib's workers, which this thread starts
        server_.listen_after_bind();
    });
    while (!server_.is_running()) { // so that a stop() right away is not lost
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
}

HttpServer::~HttpServer() {
    stop();
}

void HttpServer::stop() {
    if (bridge_) {
        bridge_->stop();
    }
    server_.stop();
    if (thread_.joinable()) {
        thread_.join();
    }
}

} // namespace ls::server
