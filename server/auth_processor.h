// On a TLS port, the bearer-token check also runs inside gRPC core (an AuthMetadataProcessor),
// before the call reaches the C++ layer: a peer without a valid token is refused with
// UNAUTHENTICATED before its request message is parsed or any handler runs, so an
// unauthenticated client cannot make the server deserialize 1 MiB messages. gRPC runs such a
// processor only for secure credentials; auth_interceptor.h still decides every call on every
// transport, with the same rule (TokenAuth::check).
#pragma once

#include "server/auth.h"

#include <grpcpp/security/auth_metadata_processor.h>

namespace ls::server {

class TokenAuthProcessor final : public grpc::AuthMetadataProcessor {
public:
    explicit TokenAuthProcessor(const TokenAuth& auth) : auth_(auth) {}
    bool IsBlocking() const override { return false; } // a hash and a compare: no I/O
    grpc::Status Process(const InputMetadata& metadata, grpc::AuthContext* context,
                         OutputMetadata* consumed, OutputMetadata* response) override;

private:
    const TokenAuth& auth_;
};

} // namespace ls::server
