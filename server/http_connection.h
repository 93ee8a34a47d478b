// The HTTP port's connection handling on cpp-httplib: a fixed pool of worker threads, and for
// every connection a socket stream with a whole-request deadline (request line, headers and body
// must all arrive within it, so a client that trickles a byte a second cannot hold a worker for
// hours), a per-read and per-write timeout, a keep-alive idle timeout and request count, and a
// liveness check that sees a peer that has gone away (for long streaming responses). With a TLS
// context, every connection is TLS (http_tls.h), its handshake inside the request deadline.
#pragma once

#include "server/http_tls.h"

#include <chrono>
#include <httplib.h>
#include <memory>

namespace ls::server {

struct HttpConnectionLimits {
    std::chrono::milliseconds requestDeadline{30'000}; // first byte to last byte of a request
    std::chrono::milliseconds ioTimeout{10'000};       // one read or one write
    std::chrono::milliseconds keepAliveIdle{5'000};    // between requests on one connection
    size_t keepAliveRequests = 100;                    // requests per connection
    size_t workers = 64;                               // connections served at once
};

class BoundedHttpServer : public httplib::Server {
public:
    // `tls` null: plaintext HTTP.
    BoundedHttpServer(HttpConnectionLimits limits, std::shared_ptr<const HttpTlsContext> tls);
    const HttpConnectionLimits& limits() const { return limits_; }
    bool stopping() const { return svr_sock_ == INVALID_SOCKET; }

private:
    bool process_and_close_socket(socket_t sock) override;

    HttpConnectionLimits limits_;
    std::shared_ptr<const HttpTlsContext> tls_;
};

} // namespace ls::server
