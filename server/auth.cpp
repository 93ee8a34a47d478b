// Bearer tokens; see auth.h.
#include "server/auth.h"

#include <fstream>
#include <stdexcept>

namespace ls::server {

namespace {

std::string trimmed(const std::string& s) {
    const auto b = s.find_first_not_of(" \t\r\n");
    if (b == std::string::npos) {
        return "";
    }
    return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

} // namespace

TokenAuth TokenAuth::fromFile(const std::string& path) {
    std::ifstream in(path);
    if (!in) {
        throw std::runtime_error("--token-file " + path + ": cannot be read");
    }
    TokenAuth auth;
    std::string line;
    while (std::getline(in, line)) {
        line = trimmed(line.substr(0, line.find('#')));
        if (!line.empty()) {
            auth.tokens_.insert(line);
        }
    }
    if (auth.tokens_.empty()) {
        throw std::runtime_error("--token-file " + path + ": holds no token");
    }
    return auth;
}

grpc::Status TokenAuth::check(const grpc::ServerContextBase& context) const {
    if (!enabled()) {
        return grpc::Status::OK;
    }
    const auto& metadata = context.client_metadata();
    const auto it = metadata.find("authorization");
    if (it == metadata.end()) {
        return {grpc::StatusCode::UNAUTHENTICATED,
                "missing 'authorization: Bearer <token>' metadata"};
    }
    const std::string value(it->second.data(), it->second.size());
    constexpr std::string_view prefix = "Bearer ";
    if (value.rfind(prefix, 0) != 0 || !tokens_.contains(value.substr(prefix.size()))) {
        return {grpc::StatusCode::UNAUTHENTICATED, "invalid bearer token"};
    }
    return grpc::Status::OK;
}

} // namespace ls::server
