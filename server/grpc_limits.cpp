// Connection bounds of the gRPC port; see grpc_limits.h.
#include "server/grpc_limits.h"

#include <grpcpp/resource_quota.h>

namespace ls::server {

namespace {

constexpr int kHandshakeMs = 10'000;        // a connection must finish TCP + TLS setup in this
constexpr int kKeepaliveMs = 60'000;        // ping each connection this often...
constexpr int kKeepaliveTimeoutMs = 20'000; // ...and drop it if the ack takes longer
constexpr int kMinClientPingMs = 10'000;    // clients pinging more often get GOAWAY

} // namespace

void applyConnectionLimits(grpc::ServerBuilder& builder, const ConnectionLimits& limits) {
    grpc::ResourceQuota quota("lightscope-grpc");
    quota.Resize(size_t(limits.memoryBytes));
    builder.SetResourceQuota(quota);
    builder.AddChannelArgument(GRPC_ARG_MAX_CONCURRENT_STREAMS, int(limits.streamsPerConnection));
    builder.AddChannelArgument(GRPC_ARG_MAX_CONNECTION_IDLE_MS, int(limits.idleSeconds * 1000.0));
    builder.AddChannelArgument(GRPC_ARG_SERVER_HANDSHAKE_TIMEOUT_MS, kHandshakeMs);
    builder.AddChannelArgument(GRPC_ARG_KEEPALIVE_TIME_MS, kKeepaliveMs);
    builder.AddChannelArgument(GRPC_ARG_KEEPALIVE_TIMEOUT_MS, kKeepaliveTimeoutMs);
    builder.AddChannelArgument(GRPC_ARG_HTTP2_MIN_RECV_PING_INTERVAL_WITHOUT_DATA_MS,
                               kMinClientPingMs);
}

} // namespace ls::server
