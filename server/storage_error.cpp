// Storage failures as client statuses; see storage_error.h.
#include "server/storage_error.h"

#include <cerrno>
#include <spdlog/spdlog.h>

namespace ls::server {

ApiError storageError(const std::error_code& error, std::string_view action,
                      std::string_view detail) {
    const std::string what = "the server could not " + std::string(action);
    if (error == std::errc::no_space_on_device ||
        error == std::error_condition(EDQUOT, std::generic_category())) {
        spdlog::warn("storage full: {}: {}", detail, error.message());
        return {ApiCode::ResourceExhausted, what + ": its disk is full; try again later"};
    }
    spdlog::error("storage error: {}: {}", detail, error.message());
    return {ApiCode::Internal, what + " (" + error.message() + "; see the server's log)"};
}

} // namespace ls::server
