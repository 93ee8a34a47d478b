// The gRPC port's connection bounds: a ResourceQuota over the memory of all connections' buffers
// (--grpc-memory: past it gRPC shrinks flow-control windows and drops connections), a limit on
// the calls open at once per connection (--max-streams-per-connection; further ones wait in the
// client), the closing of connections without calls (--connection-idle-timeout), a deadline for
// the TCP/TLS handshake, keepalive pings that drop dead peers, and a floor on how often a client
// may ping.
#pragma once

#include "server/options.h"

#include <grpcpp/server_builder.h>

namespace ls::server {

void applyConnectionLimits(grpc::ServerBuilder& builder, const ConnectionLimits& limits);

} // namespace ls::server
