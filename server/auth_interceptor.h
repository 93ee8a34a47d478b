// The one place every call is authenticated: a server interceptor, which gRPC runs for each call
// on every transport (plaintext, TLS, and the in-process channel of the gRPC-Web bridge, where an
// AuthMetadataProcessor never runs), with health checking let through and everything else
// (reflection included) behind the token (auth.h).
//
// What gRPC 1.51 allows: a server interceptor cannot refuse a call (there is no server-side
// Hijack), and it runs after the request message has been parsed. So the interceptor ends a
// refused call at once with UNAUTHENTICATED (the client gets that status; nothing the handler
// might write afterwards reaches it), and keeps its verdict here. call_guard.h runs no handler
// whose call was not admitted; a call the interceptor never saw counts as refused (fail-closed).
// Refusing before the message is parsed is auth_processor.h's job on TLS ports.
#pragma once

#include "server/auth.h"

#include <grpcpp/server_context.h>
#include <grpcpp/support/server_interceptor.h>
#include <memory>
#include <mutex>
#include <unordered_map>

namespace ls::server {

class CallAdmissions {
public:
    explicit CallAdmissions(const TokenAuth& auth) : auth_(auth) {}
    CallAdmissions(const CallAdmissions&) = delete;
    CallAdmissions& operator=(const CallAdmissions&) = delete;

    // For ServerBuilder::experimental().SetInterceptorCreators; must not outlive this object.
    std::unique_ptr<grpc::experimental::ServerInterceptorFactoryInterface> interceptorFactory();

    // OK if the call was admitted; its UNAUTHENTICATED status if refused or never seen.
    grpc::Status verdict(const grpc::ServerContextBase& context) const;

private:
    friend class AdmissionInterceptor;
    struct Verdict {
        const void* owner; // the interceptor that decided
        grpc::Status status;
    };
    void decide(const void* owner, grpc::ServerContextBase& context, std::string_view method,
                const TokenAuth::Metadata& metadata);
    void forget(const void* owner, const grpc::ServerContextBase& context);

    const TokenAuth& auth_;
    mutable std::mutex mutex_;
    std::unordered_map<const grpc::ServerContextBase*, Verdict> verdicts_;
};

} // namespace ls::server
