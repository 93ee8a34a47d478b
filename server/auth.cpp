// Bearer tokens; see auth.h.
#include "server/auth.h"

#include "core/sha256.h"

#include <algorithm>
#include <cctype>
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

// Equal-length strings compared without an early exit.
bool constantTimeEqual(std::string_view a, std::string_view b) {
    unsigned char difference = a.size() == b.size() ? 0 : 1;
    for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
        difference |= static_cast<unsigned char>(a[i] ^ b[i]);
    }
    return difference == 0;
}

bool isScheme(std::string_view word, std::string_view scheme) {
    return word.size() == scheme.size() &&
           std::equal(word.begin(), word.end(), scheme.begin(), [](char a, char b) {
               return std::tolower(static_cast<unsigned char>(a)) == b;
           });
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
            auth.digests_.push_back(sha256Hex(line));
        }
    }
    if (auth.digests_.empty()) {
        throw std::runtime_error("--token-file " + path + ": holds no token");
    }
    return auth;
}

bool TokenAuth::isPublic(std::string_view method) {
    return method.starts_with("/grpc.health.v1.Health/");
}

bool TokenAuth::known(std::string_view token) const {
    const std::string digest = sha256Hex(token);
    bool found = false;
    for (const std::string& d : digests_) { // every token, so the time says nothing of which
        found = constantTimeEqual(digest, d) || found;
    }
    return found;
}

grpc::Status TokenAuth::check(std::string_view method, const Metadata& metadata) const {
    if (!enabled() || isPublic(method)) {
        return grpc::Status::OK;
    }
    const auto it = metadata.find("authorization");
    if (it == metadata.end()) {
        return {grpc::StatusCode::UNAUTHENTICATED,
                "missing 'authorization: Bearer <token>' metadata"};
    }
    const std::string_view value(it->second.data(), it->second.size());
    const auto space = value.find(' ');
    const std::string_view scheme = value.substr(0, space);
    const auto start = value.find_first_not_of(' ', space);
    if (space == std::string_view::npos || start == std::string_view::npos ||
        !isScheme(scheme, "bearer") || !known(value.substr(start))) {
        return {grpc::StatusCode::UNAUTHENTICATED, "invalid bearer token"};
    }
    return grpc::Status::OK;
}

} // namespace ls::server
