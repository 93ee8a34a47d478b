// The gRPC-Web bridge on the HTTP port: a POST of application/grpc-web(+proto) or
// application/grpc-web-text to /package.Service/Method is forwarded, with no code per method,
// through the server's in-process channel as a generic call (gRPC 1.51 has no generic
// server-streaming call, so the generic bidi call with one write serves unary and streaming
// methods alike). Request headers become metadata (the bearer token included, so the services'
// one authentication applies), grpc-timeout the call's deadline. Responses are data frames and a
// trailers frame, or a trailers-only response for an error before any message. The bridge reads
// the next message only once the last one is written to the socket, so a slow browser makes the
// server skip states (latest wins), never queue them; a browser that goes away cancels the call
// within 0.1 s. Streams beyond `maxStreams` are refused with RESOURCE_EXHAUSTED so that the
// HTTP workers are never all held by streams.
#pragma once

#include "server/http_connection.h"

#include <atomic>
#include <grpcpp/channel.h>
#include <memory>
#include <string>

namespace ls::server {

struct GrpcWebOptions {
    size_t maxMessageBytes = 0; // largest request message, as the gRPC port's receive limit
    size_t maxStreams = 0;      // bridged calls open at once
    std::string corsOrigin;     // an allowed cross origin ('*' = any); empty = same origin only
};

class GrpcWebBridge {
public:
    GrpcWebBridge(std::shared_ptr<grpc::Channel> channel, GrpcWebOptions options);
    ~GrpcWebBridge();

    // Routes POST /<service>/<method> and their CORS preflights on `server`.
    void install(BoundedHttpServer& server);
    // Ends every bridged call (cancelled) and refuses new ones; for shutdown.
    void stop();
    size_t openCalls() const { return open_; }

private:
    struct Call;
    void handle(const httplib::Request& request, httplib::Response& response);
    void addCors(const httplib::Request& request, httplib::Response& response) const;

    std::shared_ptr<grpc::Channel> channel_;
    GrpcWebOptions options_;
    std::atomic<size_t> open_{0};
    std::atomic<bool> stopping_{false};
};

} // namespace ls::server
