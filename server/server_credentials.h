// The gRPC port's credentials: plaintext, TLS (--tls-cert/--tls-key), or mutual TLS
// (--tls-client-ca: the handshake requires a client certificate that chains to those CAs, so a
// peer without one is refused before any call). With TLS and a token file, the token is also
// checked inside gRPC core before a request is parsed (auth_processor.h).
#pragma once

#include "server/auth.h"
#include "server/options.h"

#include <grpcpp/security/server_credentials.h>
#include <memory>

namespace ls::server {

// Throws std::runtime_error when a PEM file cannot be read.
std::shared_ptr<grpc::ServerCredentials> serverCredentials(const ServerOptions& options,
                                                           const TokenAuth& auth);

} // namespace ls::server
