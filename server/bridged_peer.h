// The peer of a call as the logs name it. A call bridged from gRPC-Web arrives on the in-process
// channel, whose peer says nothing; the bridge names the browser's address in a metadata entry
// that it alone sets (it drops the header of that name from HTTP requests), and only calls whose
// transport is not a network socket are believed, so a network client cannot forge it.
#pragma once

#include <grpcpp/client_context.h>
#include <grpcpp/server_context.h>
#include <string>
#include <string_view>

namespace ls::server {

inline constexpr std::string_view kBridgedPeerKey = "x-lightscope-bridged-peer";

// Names the HTTP client at `ip`:`port` as the peer of a bridged call.
void nameBridgedPeer(grpc::ClientContext& call, const std::string& ip, int port);

// The call's peer, e.g. "ipv4:10.0.0.7:51234", or "grpc-web:ipv4:10.0.0.7:51234" when bridged.
std::string peerOf(const grpc::ServerContextBase& context);

} // namespace ls::server
