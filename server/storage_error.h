// How a failure of the server's own storage (the data directory) reaches a client: a full disk or
// an exhausted quota is RESOURCE_EXHAUSTED (the client may retry later); anything else is INTERNAL.
// The client's message never names a server path; the full detail goes to the server's log.
#pragma once

#include "server/api_error.h"

#include <string_view>
#include <system_error>

namespace ls::server {

// `action` completes "the server could not ...", `detail` (paths, errno text) is only logged.
ApiError storageError(const std::error_code& error, std::string_view action,
                      std::string_view detail);

} // namespace ls::server
