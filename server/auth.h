// Bearer-token authentication: the tokens of --token-file, and the check of a call's
// "authorization: Bearer <token>" metadata. Without a token file every call is allowed.
#pragma once

#include <grpcpp/server_context.h>
#include <string>
#include <unordered_set>

namespace ls::server {

class TokenAuth {
public:
    TokenAuth() = default;
    // Reads one token per line; blank lines and '#' comments are skipped. Throws
    // std::runtime_error if the file cannot be read or holds no token.
    static TokenAuth fromFile(const std::string& path);

    bool enabled() const { return !tokens_.empty(); }
    // OK, or UNAUTHENTICATED saying what is wrong (never echoing the token).
    grpc::Status check(const grpc::ServerContextBase& context) const;

private:
    std::unordered_set<std::string> tokens_;
};

} // namespace ls::server
