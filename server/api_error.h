// The errors request handling raises, each with the gRPC status code a client receives. Handlers
// throw them (or std::invalid_argument, which means INVALID_ARGUMENT); call_guard.h maps them.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace ls::server {

enum class ApiCode : uint8_t {
    InvalidArgument,
    NotFound,
    ResourceExhausted,
    FailedPrecondition,
    DataLoss,
    Unauthenticated,
    Unavailable,
    Cancelled, // the client gave up (cancelled, or its deadline passed)
    Internal,  // the server's fault; the message names no server path
};

class ApiError : public std::runtime_error {
public:
    ApiError(ApiCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
    ApiCode code() const { return code_; }

private:
    ApiCode code_;
};

// "<field>: <problem>", the form every INVALID_ARGUMENT message takes.
inline ApiError invalidArgument(const std::string& field, const std::string& problem) {
    return {ApiCode::InvalidArgument, field + ": " + problem};
}
inline ApiError notFound(const std::string& what) {
    return {ApiCode::NotFound, what + " not found"};
}
// Names the limit and its value, e.g. "limit --max-sessions = 16 reached".
inline ApiError limitExceeded(const std::string& flag, uint64_t limit, const std::string& what) {
    return {ApiCode::ResourceExhausted,
            what + " exceeds the server limit " + flag + " = " + std::to_string(limit)};
}

// The estimated memory of a session (`bytes`, after a change) against --max-session-memory.
inline void checkSessionMemory(uint64_t bytes, uint64_t limit, const std::string& what) {
    if (bytes > limit) {
        throw limitExceeded("--max-session-memory", limit,
                            what + ": the session's estimated memory of " + std::to_string(bytes) +
                                " bytes");
    }
}

} // namespace ls::server
