// A small HTTP/1.1 server on the --http address: GET /metrics (Prometheus text) and GET /healthz.
// One thread, one request per connection; everything else gets 404. (The web page and the
// gRPC-Web bridge will be served here too.)
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <thread>

namespace ls::server {

class HttpServer {
public:
    using Handler = std::function<std::string()>; // the /metrics body

    // Binds host:port at once; throws std::runtime_error if it cannot.
    HttpServer(const std::string& address, Handler metrics);
    ~HttpServer();
    int port() const { return port_; }
    void stop();

private:
    void loop();
    void serve(int client);

    Handler metrics_;
    int socket_ = -1;
    int port_ = 0;
    std::atomic<bool> stopping_{false};
    std::thread thread_;
};

} // namespace ls::server
