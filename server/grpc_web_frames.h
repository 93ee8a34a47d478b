// The gRPC-Web wire format, apart from any transport: length-prefixed frames (flag byte, 4-byte
// big-endian length), the trailers frame (flag 0x80) with grpc-status and a percent-encoded
// grpc-message, the base64 body of application/grpc-web-text, and the grpc-timeout header.
// Spec: https://github.com/grpc/grpc/blob/master/doc/PROTOCOL-WEB.md and PROTOCOL-HTTP2.md.
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ls::server::grpcweb {

inline constexpr uint8_t kTrailersFlag = 0x80;
inline constexpr size_t kFrameHeaderBytes = 5;

// One data frame (flag 0) holding `message`.
std::string dataFrame(std::string_view message);

// The trailers frame: "grpc-status:N\r\ngrpc-message:...\r\n" behind flag 0x80.
std::string trailersFrame(int code, std::string_view message);

// The data frames of a request body, in order. Throws std::invalid_argument when the body is
// not a sequence of whole frames (naming what is wrong), holds a trailers or compressed frame,
// or a frame is longer than `maxMessageBytes` (std::length_error, so it can be told apart).
std::vector<std::string_view> parseRequestFrames(std::string_view body, size_t maxMessageBytes);

// grpc-message is percent-encoded: bytes outside 0x20..0x7E and '%' become %XX.
std::string percentEncode(std::string_view text);

// RFC 4648 base64 with padding. decode throws std::invalid_argument on a bad character or
// length; it accepts several padded pieces one after another, as grpc-web-text bodies may be.
std::string base64Encode(std::string_view bytes);
std::string base64Decode(std::string_view text);

// A grpc-timeout value ("100m", "5S", "1H"; at most 8 digits and a unit of H M S m u n) as a
// duration; nullopt if malformed.
std::optional<std::chrono::nanoseconds> parseTimeout(std::string_view value);

} // namespace ls::server::grpcweb
