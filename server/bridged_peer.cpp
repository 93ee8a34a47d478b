// Peers of calls, bridged or not; see bridged_peer.h.
#include "server/bridged_peer.h"

namespace ls::server {

void nameBridgedPeer(grpc::ClientContext& call, const std::string& ip, int port) {
    const bool v6 = ip.find(':') != std::string::npos;
    call.AddMetadata(std::string(kBridgedPeerKey),
                     (v6 ? "ipv6:[" + ip + "]:" : "ipv4:" + ip + ":") + std::to_string(port));
}

std::string peerOf(const grpc::ServerContextBase& context) {
    std::string peer = context.peer();
    const bool network =
        peer.starts_with("ipv4:") || peer.starts_with("ipv6:") || peer.starts_with("unix:");
    if (!network) {
        const auto& metadata = context.client_metadata();
        const auto it =
            metadata.find(grpc::string_ref(kBridgedPeerKey.data(), kBridgedPeerKey.size()));
        if (it != metadata.end()) {
            return "grpc-web:" + std::string(it->second.data(), it->second.size());
        }
    }
    return peer;
}

} // namespace ls::server
