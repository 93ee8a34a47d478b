// Every call goes through one guard: the bearer-token check, the mapping of the errors handlers
// throw to gRPC statuses (nothing a client sends escapes as an exception), the metrics and one
// log line per call with method, status and duration (never a token).
#pragma once

#include "server/api_error.h"
#include "server/auth.h"
#include "server/metrics.h"

#include <chrono>
#include <grpcpp/support/server_callback.h>
#include <string_view>

namespace ls::server {

struct CallEnvironment {
    const TokenAuth& auth;
    Metrics& metrics;
};

// The status for an exception thrown while handling a call.
grpc::Status statusOf(std::exception_ptr error);

// Logs one line for a finished call and counts it.
void logCall(Metrics& metrics, std::string_view method, const grpc::ServerContextBase& context,
             const grpc::Status& status, std::chrono::steady_clock::time_point start);

// Runs a unary handler: `handler()` fills the response and returns nothing, or throws.
template <class Handler>
grpc::ServerUnaryReactor* guardUnary(const CallEnvironment& env, std::string_view method,
                                     grpc::CallbackServerContext* context, Handler&& handler) {
    const auto start = std::chrono::steady_clock::now();
    grpc::Status status = env.auth.check(*context);
    if (status.ok()) {
        try {
            handler();
        } catch (...) {
            status = statusOf(std::current_exception());
        }
    }
    logCall(env.metrics, method, *context, status, start);
    grpc::ServerUnaryReactor* reactor = context->DefaultReactor();
    reactor->Finish(status);
    return reactor;
}

} // namespace ls::server
