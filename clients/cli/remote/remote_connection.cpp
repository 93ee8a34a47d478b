// The server connection and the error line; see remote_connection.h.
#include "remote_connection.h"

#include <cstdio>
#include <fstream>
#include <grpcpp/create_channel.h>
#include <grpcpp/security/credentials.h>
#include <sstream>

namespace ls::cli {

namespace {

std::string readFile(const std::string& path, const std::string& option) {
    std::ifstream in(path);
    if (!in) {
        throw std::runtime_error(option + " " + path + ": cannot be read");
    }
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

// The first line of a token file that is neither blank nor a '#' comment, trimmed.
std::string tokenFromFile(const std::string& path) {
    std::stringstream lines(readFile(path, "--token-file"));
    std::string line;
    while (std::getline(lines, line)) {
        line = line.substr(0, line.find('#'));
        const auto begin = line.find_first_not_of(" \t\r");
        if (begin != std::string::npos) {
            return line.substr(begin, line.find_last_not_of(" \t\r") - begin + 1);
        }
    }
    throw std::runtime_error("--token-file " + path + ": holds no token");
}

} // namespace

const char* statusName(grpc::StatusCode code) {
    switch (code) {
    case grpc::StatusCode::OK:
        return "OK";
    case grpc::StatusCode::CANCELLED:
        return "CANCELLED";
    case grpc::StatusCode::UNKNOWN:
        return "UNKNOWN";
    case grpc::StatusCode::INVALID_ARGUMENT:
        return "INVALID_ARGUMENT";
    case grpc::StatusCode::DEADLINE_EXCEEDED:
        return "DEADLINE_EXCEEDED";
    case grpc::StatusCode::NOT_FOUND:
        return "NOT_FOUND";
    case grpc::StatusCode::ALREADY_EXISTS:
        return "ALREADY_EXISTS";
    case grpc::StatusCode::PERMISSION_DENIED:
        return "PERMISSION_DENIED";
    case grpc::StatusCode::RESOURCE_EXHAUSTED:
        return "RESOURCE_EXHAUSTED";
    case grpc::StatusCode::FAILED_PRECONDITION:
        return "FAILED_PRECONDITION";
    case grpc::StatusCode::ABORTED:
        return "ABORTED";
    case grpc::StatusCode::OUT_OF_RANGE:
        return "OUT_OF_RANGE";
    case grpc::StatusCode::UNIMPLEMENTED:
        return "UNIMPLEMENTED";
    case grpc::StatusCode::INTERNAL:
        return "INTERNAL";
    case grpc::StatusCode::UNAVAILABLE:
        return "UNAVAILABLE";
    case grpc::StatusCode::DATA_LOSS:
        return "DATA_LOSS";
    case grpc::StatusCode::UNAUTHENTICATED:
        return "UNAUTHENTICATED";
    default:
        return "UNKNOWN";
    }
}

RemoteError::RemoteError(const grpc::Status& status)
    : std::runtime_error(std::string(statusName(status.error_code())) + ": " +
                         status.error_message()),
      code_(status.error_code()) {}

void check(const grpc::Status& status) {
    if (!status.ok()) {
        throw RemoteError(status);
    }
}

Remote::Remote(const RemoteOptions& o) {
    std::string token = o.token;
    if (!o.tokenFile.empty()) {
        token = tokenFromFile(o.tokenFile);
    }
    if (!token.empty()) {
        authorization_ = "Bearer " + token;
    }
    std::shared_ptr<grpc::ChannelCredentials> credentials = grpc::InsecureChannelCredentials();
    if (!o.tlsCa.empty()) {
        grpc::SslCredentialsOptions ssl;
        ssl.pem_root_certs = readFile(o.tlsCa, "--tls-ca");
        credentials = grpc::SslCredentials(ssl);
    }
    grpc::ChannelArguments arguments;
    arguments.SetMaxReceiveMessageSize(256 << 20); // exports of large probes and volumes
    const auto channel = grpc::CreateCustomChannel(o.server, credentials, arguments);
    scenes_ = pb::SceneService::NewStub(channel);
    sessions_ = pb::SessionService::NewStub(channel);
}

std::unique_ptr<grpc::ClientContext> Remote::context(std::chrono::seconds timeout) const {
    auto ctx = std::make_unique<grpc::ClientContext>();
    if (!authorization_.empty()) {
        ctx->AddMetadata("authorization", authorization_);
    }
    if (timeout.count() > 0) {
        ctx->set_deadline(std::chrono::system_clock::now() + timeout);
    }
    return ctx;
}

CLI::App* addRemoteCommand(CLI::App& parent, const std::string& name, const std::string& help,
                           int& exitCode, std::function<int(Remote&)> body) {
    auto options = std::make_shared<RemoteOptions>();
    CLI::App* cmd = parent.add_subcommand(name, help);
    cmd->add_option("--server", options->server, "Server address host:port")
        ->envname("LIGHTSCOPE_SERVER")
        ->capture_default_str();
    cmd->add_option("--token", options->token, "Bearer token sent as 'authorization: Bearer TOKEN'")
        ->envname("LIGHTSCOPE_TOKEN");
    cmd->add_option("--token-file", options->tokenFile,
                    "File whose first non-comment line is the bearer token (wins over --token)");
    cmd->add_option("--tls-ca", options->tlsCa,
                    "Connect with TLS, trusting the CA certificates of this PEM file");
    cmd->callback([options, body = std::move(body), &exitCode] {
        try {
            Remote remote(*options);
            exitCode = body(remote);
        } catch (const std::exception& e) {
            std::fflush(stdout);
            std::fprintf(stderr, "error: %s\n", e.what());
            exitCode = 1;
        }
    });
    return cmd;
}

} // namespace ls::cli
