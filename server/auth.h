// Bearer-token authentication: the tokens of --token-file, and the check of a call's
// "authorization: Bearer <token>" metadata (scheme matched case-insensitively, tokens compared in
// constant time over their SHA-256 digests, so neither a token's bytes nor its length leak through
// timing). Health checking (grpc.health.v1.Health) needs no token; every other method does.
// Without a token file every call is allowed. Enforced for every call by auth_interceptor.h (and,
// on a TLS port, before the request is parsed by auth_processor.h).
#pragma once

#include <grpcpp/support/status.h>
#include <grpcpp/support/string_ref.h>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace ls::server {

class TokenAuth {
public:
    using Metadata = std::multimap<grpc::string_ref, grpc::string_ref>;

    TokenAuth() = default;
    // Reads one token per line; blank lines and '#' comments are skipped. Throws
    // std::runtime_error if the file cannot be read or holds no token.
    static TokenAuth fromFile(const std::string& path);

    bool enabled() const { return !digests_.empty(); }
    // Whether `method` ("/package.Service/Method") may be called without a token.
    static bool isPublic(std::string_view method);
    // OK, or UNAUTHENTICATED saying what is wrong (never echoing the token).
    grpc::Status check(std::string_view method, const Metadata& metadata) const;

private:
    bool known(std::string_view token) const;
    std::vector<std::string> digests_; // SHA-256 of each token, raw hex
};

} // namespace ls::server
