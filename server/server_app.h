// The whole server wired together: the scene store, the sessions and their scheduler, the gRPC
// services (plus health checking and reflection) behind the authenticating interceptor and the
// connection limits, the HTTP metrics endpoint, and the orderly shutdown on SIGTERM/SIGINT:
// streams end with UNAVAILABLE, uploads in progress are discarded.
#pragma once

#include "server/options.h"

#include <memory>

namespace ls::server {

class ServerApp {
public:
    explicit ServerApp(ServerOptions options);
    ~ServerApp();
    // Starts, prints the addresses, serves until SIGTERM or SIGINT, shuts down. Returns the exit
    // status. Throws std::runtime_error when it cannot start (bad options, address in use).
    int run();

private:
    struct State;
    std::unique_ptr<State> state_;
};

} // namespace ls::server
