// gRPC-Web wire format without a server: frames and trailers byte for byte, request parsing and
// its errors, base64 (RFC 4648 vectors, concatenated padded pieces) and grpc-timeout units.
#include "server/grpc_web_frames.h"

#include <gtest/gtest.h>

namespace ls::server::grpcweb {
namespace {

using namespace std::chrono_literals;

TEST(GrpcWebFrames, DataAndTrailersFramesAreLengthPrefixed) {
    EXPECT_EQ(dataFrame("abc"), std::string("\0\0\0\0\3abc", 8));
    EXPECT_EQ(dataFrame(""), std::string("\0\0\0\0\0", 5));
    const std::string trailers = trailersFrame(5, "no session 'x'\n100%");
    const std::string block = "grpc-status:5\r\ngrpc-message:no session 'x'%0A100%25\r\n";
    EXPECT_EQ(trailers, std::string("\x80\0\0\0", 4) + char(block.size()) + block);
    EXPECT_EQ(trailersFrame(0, ""), std::string("\x80\0\0\0\x0f", 5) + "grpc-status:0\r\n");
}

TEST(GrpcWebFrames, RequestFramesParseOrNameTheProblem) {
    const std::string two = dataFrame("first") + dataFrame("");
    const auto messages = parseRequestFrames(two, 100);
    ASSERT_EQ(messages.size(), 2u);
    EXPECT_EQ(messages[0], "first");
    EXPECT_EQ(messages[1], "");
    EXPECT_TRUE(parseRequestFrames("", 100).empty());
    EXPECT_THROW(parseRequestFrames(std::string("\0\0\0", 3), 100), std::invalid_argument);
    EXPECT_THROW(parseRequestFrames(std::string("\0\0\0\0\x09", 5) + "short", 100),
                 std::invalid_argument);
    EXPECT_THROW(parseRequestFrames(std::string("\x01\0\0\0\0", 5), 100), std::invalid_argument);
    EXPECT_THROW(parseRequestFrames(trailersFrame(0, ""), 100), std::invalid_argument);
    EXPECT_THROW(parseRequestFrames(dataFrame(std::string(101, 'x')), 100), std::length_error);
    EXPECT_EQ(parseRequestFrames(dataFrame(std::string(100, 'x')), 100).size(), 1u);
}

TEST(GrpcWebFrames, Base64FollowsRfc4648AndAcceptsPaddedPieces) {
    const std::pair<const char*, const char*> vectors[] = {{"", ""},
                                                           {"f", "Zg=="},
                                                           {"fo", "Zm8="},
                                                           {"foo", "Zm9v"},
                                                           {"foob", "Zm9vYg=="},
                                                           {"fooba", "Zm9vYmE="},
                                                           {"foobar", "Zm9vYmFy"}};
    for (const auto& [plain, encoded] : vectors) {
        EXPECT_EQ(base64Encode(plain), encoded);
        EXPECT_EQ(base64Decode(encoded), plain);
    }
    std::string bytes;
    for (int i = 0; i < 256; ++i) {
        bytes.push_back(char(i));
    }
    EXPECT_EQ(base64Decode(base64Encode(bytes)), bytes);
    EXPECT_EQ(base64Decode("Zg==Zm8=Zm9v"), "ffofoo"); // one piece per frame, as servers send
    for (const char* bad : {"Zg=", "Z", "Zm9v!", "=Zg=", "Zg=a"}) {
        EXPECT_THROW(base64Decode(bad), std::invalid_argument) << bad;
    }
}

TEST(GrpcWebFrames, GrpcTimeoutHasSixUnitsAndAtMostEightDigits) {
    EXPECT_EQ(parseTimeout("1H"), std::chrono::nanoseconds(1h));
    EXPECT_EQ(parseTimeout("2M"), std::chrono::nanoseconds(2min));
    EXPECT_EQ(parseTimeout("3S"), std::chrono::nanoseconds(3s));
    EXPECT_EQ(parseTimeout("1500m"), std::chrono::nanoseconds(1500ms));
    EXPECT_EQ(parseTimeout("7u"), std::chrono::nanoseconds(7us));
    EXPECT_EQ(parseTimeout("9n"), std::chrono::nanoseconds(9));
    EXPECT_GT(parseTimeout("99999999H")->count(), 0); // saturates instead of overflowing
    for (const char* bad : {"", "S", "10", "10s", "-1S", "123456789S", "1.5S"}) {
        EXPECT_FALSE(parseTimeout(bad)) << bad;
    }
}

} // namespace
} // namespace ls::server::grpcweb
