// gRPC-Web framing, base64 and grpc-timeout; see grpc_web_frames.h.
#include "server/grpc_web_frames.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace ls::server::grpcweb {

namespace {

std::string frame(uint8_t flag, std::string_view payload) {
    const auto n = static_cast<uint32_t>(payload.size());
    std::string out;
    out.reserve(kFrameHeaderBytes + payload.size());
    out.push_back(static_cast<char>(flag));
    for (int shift = 24; shift >= 0; shift -= 8) {
        out.push_back(static_cast<char>((n >> shift) & 0xFF));
    }
    out.append(payload);
    return out;
}

constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

int base64Value(char c) {
    if (c >= 'A' && c <= 'Z') {
        return c - 'A';
    }
    if (c >= 'a' && c <= 'z') {
        return c - 'a' + 26;
    }
    if (c >= '0' && c <= '9') {
        return c - '0' + 52;
    }
    if (c == '+') {
        return 62;
    }
    if (c == '/') {
        return 63;
    }
    return -1;
}

} // namespace

std::string dataFrame(std::string_view message) {
    return frame(0, message);
}

std::string trailersFrame(int code, std::string_view message) {
    std::string block = "grpc-status:" + std::to_string(code) + "\r\n";
    if (!message.empty()) {
        block += "grpc-message:" + percentEncode(message) + "\r\n";
    }
    return frame(kTrailersFlag, block);
}

std::vector<std::string_view> parseRequestFrames(std::string_view body, size_t maxMessageBytes) {
    std::vector<std::string_view> messages;
    size_t at = 0;
    while (at < body.size()) {
        if (body.size() - at < kFrameHeaderBytes) {
            throw std::invalid_argument("grpc-web: truncated frame header at byte " +
                                        std::to_string(at));
        }
        const auto flag = static_cast<uint8_t>(body[at]);
        uint32_t length = 0;
        for (size_t i = 1; i < kFrameHeaderBytes; ++i) {
            length = (length << 8) | static_cast<uint8_t>(body[at + i]);
        }
        if (flag != 0) {
            throw std::invalid_argument(
                (flag & 1) != 0
                    ? "grpc-web: compressed frames are not accepted (send identity)"
                    : "grpc-web: unexpected frame flag " + std::to_string(flag) + " in a request");
        }
        if (length > maxMessageBytes) {
            throw std::length_error("grpc-web: message of " + std::to_string(length) +
                                    " bytes is over the limit of " +
                                    std::to_string(maxMessageBytes));
        }
        at += kFrameHeaderBytes;
        if (body.size() - at < length) {
            throw std::invalid_argument("grpc-web: truncated message: " + std::to_string(length) +
                                        " bytes announced, " + std::to_string(body.size() - at) +
                                        " sent");
        }
        messages.push_back(body.substr(at, length));
        at += length;
    }
    return messages;
}

std::string percentEncode(std::string_view text) {
    constexpr char hex[] = "0123456789ABCDEF";
    std::string out;
    out.reserve(text.size());
    for (const char c : text) {
        const auto byte = static_cast<unsigned char>(c);
        if (byte >= 0x20 && byte <= 0x7E && byte != '%') {
            out.push_back(c);
        } else {
            out.push_back('%');
            out.push_back(hex[byte >> 4]);
            out.push_back(hex[byte & 0xF]);
        }
    }
    return out;
}

std::string base64Encode(std::string_view bytes) {
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    for (size_t i = 0; i < bytes.size(); i += 3) {
        const size_t n = std::min<size_t>(3, bytes.size() - i);
        uint32_t v = 0;
        for (size_t k = 0; k < 3; ++k) {
            v = (v << 8) | (k < n ? static_cast<uint8_t>(bytes[i + k]) : 0u);
        }
        for (size_t k = 0; k < 4; ++k) {
            out.push_back(k <= n ? kAlphabet[(v >> (18 - 6 * k)) & 0x3F] : '=');
        }
    }
    return out;
}

std::string base64Decode(std::string_view text) {
    std::string out;
    out.reserve(text.size() / 4 * 3);
    uint32_t v = 0;
    int bits = 0; // valid bits in v
    int quad = 0; // characters of the current 4-character group, padding included
    int padding = 0;
    for (const char c : text) {
        if (c == '=') {
            if (quad < 2) {
                throw std::invalid_argument("grpc-web-text: misplaced '=' in base64");
            }
            ++padding;
        } else {
            const int value = base64Value(c);
            if (value < 0 || padding > 0) {
                throw std::invalid_argument("grpc-web-text: the body is not base64");
            }
            v = (v << 6) | uint32_t(value);
            bits += 6;
            if (bits >= 8) {
                bits -= 8;
                out.push_back(static_cast<char>((v >> bits) & 0xFF));
            }
        }
        if (++quad == 4) { // a group ends; a padded group also ends a piece
            quad = 0;
            padding = 0;
            bits = 0;
        }
    }
    if (quad != 0) {
        throw std::invalid_argument(
            "grpc-web-text: base64 of a length that is not a multiple of 4");
    }
    return out;
}

std::optional<std::chrono::nanoseconds> parseTimeout(std::string_view value) {
    if (value.size() < 2 || value.size() > 9) {
        return std::nullopt;
    }
    int64_t amount = 0;
    for (const char c : value.substr(0, value.size() - 1)) {
        if (c < '0' || c > '9') {
            return std::nullopt;
        }
        amount = amount * 10 + (c - '0');
    }
    int64_t nanosPerUnit = 0;
    switch (value.back()) {
    case 'H':
        nanosPerUnit = 3'600'000'000'000;
        break;
    case 'M':
        nanosPerUnit = 60'000'000'000;
        break;
    case 'S':
        nanosPerUnit = 1'000'000'000;
        break;
    case 'm':
        nanosPerUnit = 1'000'000;
        break;
    case 'u':
        nanosPerUnit = 1'000;
        break;
    case 'n':
        nanosPerUnit = 1;
        break;
    default:
        return std::nullopt;
    }
    // 99999999 H overflows 64 bits of nanoseconds; such a deadline is as good as none.
    const int64_t most = std::numeric_limits<int64_t>::max() / nanosPerUnit;
    return std::chrono::nanoseconds(std::min(amount, most) * nanosPerUnit);
}

} // namespace ls::server::grpcweb
