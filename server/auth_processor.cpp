// The in-core token check of TLS ports; see auth_processor.h.
#include "server/auth_processor.h"

namespace ls::server {

grpc::Status TokenAuthProcessor::Process(const InputMetadata& metadata, grpc::AuthContext*,
                                         OutputMetadata*, OutputMetadata*) {
    const auto path = metadata.find(":path");
    const std::string_view method =
        path == metadata.end() ? std::string_view()
                               : std::string_view(path->second.data(), path->second.size());
    return auth_.check(method, metadata);
}

} // namespace ls::server
