// The HTTP port against careless and hostile clients, on a real server process: slow-loris
// clients, a body that never arrives, huge headers, malformed gRPC-Web frames and silent
// connections must neither block /healthz (answered in under 1 s meanwhile) nor shutdown (SIGTERM
// exits within 10 s); the whole-request deadline closes a trickling client; and the page's files
// are served with their content types and caching, gzip-encoded for clients that take it (never
// Brotli made per request), and never from outside the web root.
#include "server/server_process.h"

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <poll.h>
#include <sys/socket.h>
#include <thread>
#include <unistd.h>
#include <zlib.h>

namespace ls::test {
namespace {

using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

void sendText(int fd, const std::string& text) {
    ::send(fd, text.data(), text.size(), MSG_NOSIGNAL);
}

// Reads until the peer closes or `timeout` passes; returns what arrived.
std::string readUntilClosed(int fd, std::chrono::milliseconds timeout, bool* closed = nullptr) {
    std::string reply;
    const auto end = Clock::now() + timeout;
    char buffer[4096];
    while (Clock::now() < end) {
        pollfd p{fd, POLLIN, 0};
        if (::poll(&p, 1, 50) <= 0) {
            continue;
        }
        const ssize_t n = ::recv(fd, buffer, sizeof buffer, 0);
        if (n <= 0) {
            if (closed) {
                *closed = true;
            }
            break;
        }
        reply.append(buffer, size_t(n));
    }
    return reply;
}

// One full request on a fresh connection; the whole reply (headers and body).
std::string roundTrip(int port, const std::string& request) {
    const int fd = connectLoopback(port);
    sendText(fd, request);
    std::string reply = readUntilClosed(fd, std::chrono::seconds(10));
    ::close(fd);
    return reply;
}

double healthzMilliseconds(int port) {
    const auto start = Clock::now();
    const std::string body = httpGet(port, "/healthz");
    EXPECT_EQ(body, "ok\n");
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

std::string grpcWebPost(const std::string& method, const std::string& body,
                        const std::string& type = "application/grpc-web+proto") {
    return "POST " + method + " HTTP/1.1\r\nHost: x\r\nContent-Type: " + type +
           "\r\nContent-Length: " + std::to_string(body.size()) + "\r\nConnection: close\r\n\r\n" +
           body;
}

TEST(HttpPort, HostileClientsBlockNeitherHealthNorShutdown) {
    ServerProcess server;
    const int port = server.httpPort();
    std::vector<int> held;
    // Slow loris: a request line and a header byte now and then, never the blank line.
    for (int i = 0; i < 6; ++i) {
        held.push_back(connectLoopback(port));
        sendText(held.back(), "GET /healthz HTTP/1.1\r\nHost: x\r\nX-Slow: ");
    }
    // A body announced and never sent, and connections that say nothing at all.
    for (int i = 0; i < 3; ++i) {
        held.push_back(connectLoopback(port));
        const std::string request =
            grpcWebPost("/lightscope.v1.SessionService/ListSessions", std::string(1000, '\0'));
        sendText(held.back(), request.substr(0, request.size() - 1000)); // the headers alone
    }
    for (int i = 0; i < 3; ++i) {
        held.push_back(connectLoopback(port));
    }
    std::atomic<bool> trickling{true};
    std::thread trickle([&] {
        while (trickling) {
            for (int i = 0; i < 6; ++i) {
                sendText(held[size_t(i)], "a");
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(300));
        }
    });

    // A header line over the library's 8 KiB limit is refused, not buffered.
    const std::string huge =
        roundTrip(port, "GET /healthz HTTP/1.1\r\nHost: x\r\nX-Big: " + std::string(64 << 10, 'b') +
                            "\r\n\r\n");
    EXPECT_EQ(huge.find("200 OK"), std::string::npos) << huge.substr(0, 200);

    // Malformed gRPC-Web: truncated frame header, a length beyond the body, a compressed frame,
    // bad base64, two messages, an unknown content type.
    const std::string method = "/lightscope.v1.SessionService/ListSessions";
    const struct {
        std::string body, type, expect;
    } bad[] = {
        {std::string("\0\0\0", 3), "application/grpc-web+proto", "grpc-status: 3"},
        {std::string("\0\0\0\0\x10", 5) + "abc", "application/grpc-web+proto", "grpc-status: 3"},
        {std::string("\x01\0\0\0\0", 5), "application/grpc-web+proto", "grpc-status: 3"},
        {"@@@@", "application/grpc-web-text", "grpc-status: 3"},
        {std::string(10, '\0'), "application/grpc-web+proto", "grpc-status: 3"},
        {"x", "text/plain", "415"},
    };
    for (const auto& b : bad) {
        const std::string reply = roundTrip(port, grpcWebPost(method, b.body, b.type));
        EXPECT_NE(reply.find(b.expect), std::string::npos) << b.type << "\n" << reply;
    }
    // A truncated body: Content-Length says 1000, 10 bytes arrive, then the client closes.
    {
        const int fd = connectLoopback(port);
        std::string request = grpcWebPost(method, std::string(1000, '\0'));
        sendText(fd, request.substr(0, request.size() - 990));
        ::shutdown(fd, SHUT_WR);
        readUntilClosed(fd, std::chrono::seconds(5));
        ::close(fd);
    }

    std::vector<double> ms;
    for (int i = 0; i < 5; ++i) {
        ms.push_back(healthzMilliseconds(port));
    }
    for (double m : ms) {
        EXPECT_LT(m, 1000.0) << "/healthz with 12 hostile connections open";
    }
    EXPECT_TRUE(server.running());

    const auto stopping = Clock::now();
    EXPECT_EQ(server.stop(), 0);
    EXPECT_LT(Clock::now() - stopping, std::chrono::seconds(10));
    trickling = false;
    trickle.join();
    for (int fd : held) {
        ::close(fd);
    }
}

TEST(HttpPort, TheWholeRequestDeadlineClosesATricklingClient) {
    ServerProcess server({"--http-request-timeout=1"});
    const int fd = connectLoopback(server.httpPort());
    sendText(fd, "GET /healthz HTTP/1.1\r\nHost: x\r\n");
    const auto start = Clock::now();
    bool closed = false;
    // A byte every 200 ms: each read is quick, but the request never completes.
    while (!closed && Clock::now() - start < std::chrono::seconds(15)) {
        sendText(fd, "X");
        readUntilClosed(fd, std::chrono::milliseconds(200), &closed);
    }
    ::close(fd);
    EXPECT_TRUE(closed);
    const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
    EXPECT_GT(seconds, 0.8);
    EXPECT_LT(seconds, 10.0); // far less than a per-read timeout would allow (forever)
}

// The body of an HTTP reply (after the blank line).
std::string bodyOf(const std::string& reply) {
    const size_t at = reply.find("\r\n\r\n");
    return at == std::string::npos ? std::string() : reply.substr(at + 4);
}

// A gzip stream decoded with zlib ("" if it is not one).
std::string gunzip(const std::string& gzip) {
    z_stream z{};
    if (inflateInit2(&z, 15 + 16) != Z_OK) {
        return {};
    }
    std::string out(1 << 20, '\0');
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(gzip.data()));
    z.avail_in = uInt(gzip.size());
    z.next_out = reinterpret_cast<Bytef*>(out.data());
    z.avail_out = uInt(out.size());
    const int result = inflate(&z, Z_FINISH);
    out.resize(z.total_out);
    inflateEnd(&z);
    return result == Z_STREAM_END ? out : std::string();
}

TEST(HttpPort, ServesThePageWithContentTypesAndCaching) {
    const fs::path root =
        fs::temp_directory_path() / ("lightscope-web-" + std::to_string(getpid()));
    fs::create_directories(root / "assets");
    std::ofstream(root / "index.html") << "<!doctype html><title>Lightscope</title>";
    std::string js;
    for (int i = 0; i < 2000; ++i) {
        js += "console.log('lightscope " + std::to_string(i) + "');\n";
    }
    std::ofstream(root / "assets" / "index-3f9a1c.js") << js;
    std::ofstream(root.parent_path() / "secret.txt") << "not for the web";
    ServerProcess server({"--web-root=" + root.string()});
    const int port = server.httpPort();
    const auto get = [&](const std::string& path, const std::string& headers = "") {
        return roundTrip(port, "GET " + path + " HTTP/1.1\r\nHost: x\r\n" + headers +
                                   "Connection: close\r\n\r\n");
    };

    const std::string index = get("/");
    EXPECT_NE(index.find("200 OK"), std::string::npos) << index;
    EXPECT_NE(index.find("Content-Type: text/html"), std::string::npos) << index;
    EXPECT_NE(index.find("Cache-Control: no-cache"), std::string::npos) << index;
    EXPECT_NE(index.find("<title>Lightscope</title>"), std::string::npos);

    const std::string script = get("/assets/index-3f9a1c.js");
    EXPECT_NE(script.find("Content-Type: text/javascript"), std::string::npos) << script;
    EXPECT_NE(script.find("max-age=31536000, immutable"), std::string::npos) << script;
    EXPECT_EQ(bodyOf(script), js);
    // A browser's Accept-Encoding: gzip, which decodes to the file; a client that takes only
    // Brotli, or refuses gzip, gets the file as it is.
    const std::string browser =
        get("/assets/index-3f9a1c.js", "Accept-Encoding: gzip, deflate, br, zstd\r\n");
    EXPECT_NE(browser.find("Content-Encoding: gzip"), std::string::npos) << browser.substr(0, 400);
    EXPECT_NE(browser.find("Vary: Accept-Encoding"), std::string::npos) << browser.substr(0, 400);
    EXPECT_LT(bodyOf(browser).size(), js.size() / 4);
    EXPECT_EQ(gunzip(bodyOf(browser)), js);
    for (const std::string accept : {"br", "gzip;q=0, br", "identity"}) {
        const std::string plain =
            get("/assets/index-3f9a1c.js", "Accept-Encoding: " + accept + "\r\n");
        EXPECT_EQ(plain.find("Content-Encoding"), std::string::npos) << accept << "\n"
                                                                     << plain.substr(0, 400);
        EXPECT_EQ(bodyOf(plain), js) << accept;
    }
    // A byte range is of the file as it is.
    const std::string range =
        get("/assets/index-3f9a1c.js", "Accept-Encoding: gzip\r\nRange: bytes=0-10\r\n");
    EXPECT_NE(range.find("206"), std::string::npos) << range.substr(0, 400);
    EXPECT_EQ(bodyOf(range), js.substr(0, 11));

    const std::string route = get("/session/abc"); // a route of the page: index.html
    EXPECT_NE(route.find("<title>Lightscope</title>"), std::string::npos) << route;
    EXPECT_NE(get("/assets/missing.js").find("404"), std::string::npos);
    for (const std::string escape :
         {"/../secret.txt", "/assets/../../secret.txt", "/%2e%2e/secret.txt"}) {
        const std::string reply = get(escape);
        EXPECT_EQ(reply.find("not for the web"), std::string::npos) << escape << "\n" << reply;
    }
    // The metrics and health routes stay what they were.
    EXPECT_EQ(httpGet(port, "/healthz"), "ok\n");
    EXPECT_NE(httpGet(port, "/metrics").find("lightscope_sessions"), std::string::npos);
    server.stop();
    fs::remove_all(root);
    fs::remove(root.parent_path() / "secret.txt");
}

} // namespace
} // namespace ls::test
