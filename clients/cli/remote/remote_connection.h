// Talking to a lightscope-server: the connection options every remote subcommand shares
// (--server, --token / --token-file, --tls-ca, with their environment variables), the channel and
// stubs, per-call contexts carrying "authorization: Bearer <token>", and the one place where a
// failed call becomes the error line "error: CODE: message" and exit status 1.
#pragma once

#include "lightscope/v1/scenes.grpc.pb.h"
#include "lightscope/v1/sessions.grpc.pb.h"

#include <CLI/CLI.hpp>
#include <chrono>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace ls::cli {

namespace pb = ::lightscope::v1;

struct RemoteOptions {
    std::string server = "127.0.0.1:50051"; // host:port; LIGHTSCOPE_SERVER overrides
    std::string token;                      // LIGHTSCOPE_TOKEN
    std::string tokenFile;                  // first non-comment line
    std::string tlsCa;                      // PEM roots; empty = plaintext
};

// A failed call; what() is "CODE: message", e.g. "NOT_FOUND: session 'x' not found".
class RemoteError : public std::runtime_error {
public:
    explicit RemoteError(const grpc::Status& status);
    grpc::StatusCode code() const { return code_; }

private:
    grpc::StatusCode code_;
};

// The canonical name of a status code: "OK", "NOT_FOUND", "UNAUTHENTICATED", ...
const char* statusName(grpc::StatusCode code);

// Throws RemoteError unless `status` is OK.
void check(const grpc::Status& status);

// One connection to the server (the channel connects lazily, on the first call).
class Remote {
public:
    static constexpr std::chrono::seconds kCallTimeout{120};

    // Reads the token file and the CA file; throws std::runtime_error naming a bad one.
    explicit Remote(const RemoteOptions& options);

    pb::SceneService::Stub& scenes() { return *scenes_; }
    pb::SessionService::Stub& sessions() { return *sessions_; }

    // A context for one call with the bearer token; `timeout` zero means no deadline.
    std::unique_ptr<grpc::ClientContext> context(std::chrono::seconds timeout = kCallTimeout) const;

    // Runs one unary call and returns its response, or throws RemoteError:
    //   remote.call(&pb::SessionService::Stub::GetSession, ref)
    template <class Stub, class Request, class Response>
    Response call(grpc::Status (Stub::*method)(grpc::ClientContext*, const Request&, Response*),
                  const std::type_identity_t<Request>& request,
                  std::chrono::seconds timeout = kCallTimeout) {
        const auto ctx = context(timeout);
        Response response;
        check((stub<Stub>().*method)(ctx.get(), request, &response));
        return response;
    }

private:
    template <class Stub> Stub& stub() {
        if constexpr (std::is_same_v<Stub, pb::SceneService::Stub>) {
            return *scenes_;
        } else {
            return *sessions_;
        }
    }

    std::string authorization_; // "Bearer <token>", or empty
    std::unique_ptr<pb::SceneService::Stub> scenes_;
    std::unique_ptr<pb::SessionService::Stub> sessions_;
};

// Adds subcommand `name` to `parent` with the connection options. When it runs, `body` gets a
// Remote and returns the exit status; RemoteError or any other std::exception prints one line
// "error: <what>" on stderr and gives exit status 1. Returns the subcommand for its own options.
CLI::App* addRemoteCommand(CLI::App& parent, const std::string& name, const std::string& help,
                           int& exitCode, std::function<int(Remote&)> body);

} // namespace ls::cli
