// Every call goes through one guard: no handler runs unless the authenticating interceptor
// admitted the call (auth_interceptor.h), the errors handlers throw are mapped to gRPC statuses
// (nothing a client sends escapes as an exception), and each call is counted and logged in one
// line with method, status and duration (never a token). Heavy handlers (guardHeavy) run on the
// call workers (worker_pool.h), not on gRPC's callback threads.
#pragma once

#include "server/api_error.h"
#include "server/auth_interceptor.h"
#include "server/failed_stream.h"
#include "server/metrics.h"
#include "server/worker_pool.h"

#include <chrono>
#include <grpcpp/support/server_callback.h>
#include <string_view>

namespace ls::server {

struct CallEnvironment {
    const CallAdmissions& admissions;
    Metrics& metrics;
    WorkerPool& workers;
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
    grpc::Status status = env.admissions.verdict(*context);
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

// Whether a call's client is still waiting: DEADLINE_EXCEEDED or CANCELLED when it gave up.
grpc::Status stillWanted(grpc::CallbackServerContext& context);

// Runs a unary handler on the call workers; `handler` must own what it uses (capture by value:
// the request, response and context pointers stay valid until the call finishes). A call whose
// client gave up while it waited for a worker is not run.
template <class Handler>
grpc::ServerUnaryReactor* guardHeavy(const CallEnvironment& env, std::string_view method,
                                     grpc::CallbackServerContext* context, Handler handler) {
    const auto start = std::chrono::steady_clock::now();
    grpc::ServerUnaryReactor* reactor = context->DefaultReactor();
    const auto finish = [&metrics = env.metrics, method, context, reactor,
                         start](const grpc::Status& status) {
        --metrics.heavyCallsPending;
        logCall(metrics, method, *context, status, start);
        reactor->Finish(status);
    };
    ++env.metrics.heavyCallsPending;
    if (grpc::Status refused = env.admissions.verdict(*context); !refused.ok()) {
        finish(refused);
        return reactor;
    }
    const bool queued = env.workers.post([finish, context, handler = std::move(handler)]() mutable {
        grpc::Status status = stillWanted(*context);
        if (status.ok()) {
            try {
                handler();
            } catch (...) {
                status = statusOf(std::current_exception());
            }
        }
        finish(status);
    });
    if (!queued) {
        finish(grpc::Status(grpc::StatusCode::RESOURCE_EXHAUSTED,
                            "the server has too many heavy calls queued; try again shortly"));
    }
    return reactor;
}

// Starts a server stream: `open()` returns its started reactor, or throws; a refused call or a
// failed start ends the stream at once with its status.
template <class Message, class Open>
grpc::ServerWriteReactor<Message>* guardStream(const CallEnvironment& env, std::string_view method,
                                               grpc::CallbackServerContext* context, Open&& open) {
    const auto start = std::chrono::steady_clock::now();
    grpc::Status status = env.admissions.verdict(*context);
    if (status.ok()) {
        try {
            grpc::ServerWriteReactor<Message>* reactor = open();
            logCall(env.metrics, method, *context, status, start);
            return reactor;
        } catch (...) {
            status = statusOf(std::current_exception());
        }
    }
    logCall(env.metrics, method, *context, status, start);
    return new FailedStream<Message>(status);
}

} // namespace ls::server
