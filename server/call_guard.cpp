// Status mapping and call logging; see call_guard.h.
#include "server/call_guard.h"

#include "device/device_memory_error.h"
#include "scene/gltf_loader.h"
#include "select/selection.h"
#include "server/bridged_peer.h"
#include "server/storage_error.h"

#include <filesystem>
#include <spdlog/spdlog.h>

namespace ls::server {

namespace {

grpc::StatusCode codeOf(ApiCode code) {
    switch (code) {
    case ApiCode::InvalidArgument:
        return grpc::StatusCode::INVALID_ARGUMENT;
    case ApiCode::NotFound:
        return grpc::StatusCode::NOT_FOUND;
    case ApiCode::ResourceExhausted:
        return grpc::StatusCode::RESOURCE_EXHAUSTED;
    case ApiCode::FailedPrecondition:
        return grpc::StatusCode::FAILED_PRECONDITION;
    case ApiCode::DataLoss:
        return grpc::StatusCode::DATA_LOSS;
    case ApiCode::Unauthenticated:
        return grpc::StatusCode::UNAUTHENTICATED;
    case ApiCode::Unavailable:
        return grpc::StatusCode::UNAVAILABLE;
    case ApiCode::Cancelled:
        return grpc::StatusCode::CANCELLED;
    case ApiCode::Internal:
        return grpc::StatusCode::INTERNAL;
    }
    return grpc::StatusCode::INTERNAL;
}

const char* statusName(grpc::StatusCode code) {
    static constexpr const char* names[] = {"OK",
                                            "CANCELLED",
                                            "UNKNOWN",
                                            "INVALID_ARGUMENT",
                                            "DEADLINE_EXCEEDED",
                                            "NOT_FOUND",
                                            "ALREADY_EXISTS",
                                            "PERMISSION_DENIED",
                                            "RESOURCE_EXHAUSTED",
                                            "FAILED_PRECONDITION",
                                            "ABORTED",
                                            "OUT_OF_RANGE",
                                            "UNIMPLEMENTED",
                                            "INTERNAL",
                                            "UNAVAILABLE",
                                            "DATA_LOSS",
                                            "UNAUTHENTICATED"};
    const auto i = size_t(code);
    return i < std::size(names) ? names[i] : "UNKNOWN";
}

} // namespace

grpc::Status statusOf(std::exception_ptr error) {
    try {
        std::rethrow_exception(error);
    } catch (const ApiError& e) {
        return {codeOf(e.code()), e.what()};
    } catch (const DeviceMemoryError& e) { // names the device and the sizes
        return {grpc::StatusCode::RESOURCE_EXHAUSTED, e.what()};
    } catch (const SceneError& e) {
        return {grpc::StatusCode::INVALID_ARGUMENT, e.what()};
    } catch (const std::invalid_argument& e) { // SelectionError and engine validation
        return {grpc::StatusCode::INVALID_ARGUMENT, e.what()};
    } catch (const std::filesystem::filesystem_error& e) {
        const ApiError mapped = storageError(e.code(), "use its data directory", e.what());
        return {codeOf(mapped.code()), mapped.what()};
    } catch (const std::bad_alloc&) {
        return {grpc::StatusCode::RESOURCE_EXHAUSTED, "the server ran out of memory for this call"};
    } catch (const std::exception& e) { // a server defect: the detail may name server paths
        spdlog::error("internal error: {}", e.what());
        return {grpc::StatusCode::INTERNAL, "internal server error (see the server's log)"};
    } catch (...) {
        return {grpc::StatusCode::INTERNAL, "unknown error"};
    }
}

grpc::Status stillWanted(grpc::CallbackServerContext& context) {
    if (context.deadline() < std::chrono::system_clock::now()) {
        return {grpc::StatusCode::DEADLINE_EXCEEDED, "the call's deadline passed before it ran"};
    }
    if (context.IsCancelled()) {
        return {grpc::StatusCode::CANCELLED, "the client cancelled the call"};
    }
    return grpc::Status::OK;
}

void logCall(Metrics& metrics, std::string_view method, const grpc::ServerContextBase& context,
             const grpc::Status& status, std::chrono::steady_clock::time_point start) {
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    ++metrics.calls;
    if (status.ok()) {
        spdlog::info("call method={} status=OK duration_ms={:.2f} peer={}", method, ms,
                     peerOf(context));
    } else {
        ++metrics.failedCalls;
        spdlog::warn("call method={} status={} duration_ms={:.2f} peer={} message=\"{}\"", method,
                     statusName(status.error_code()), ms, peerOf(context), status.error_message());
    }
}

} // namespace ls::server
