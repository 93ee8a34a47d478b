// TLS on the HTTP port, on real server processes with certificates made for the test: with
// --tls-cert/--tls-key the page, /healthz and the gRPC-Web bridge are served over HTTPS only
// (a plaintext request gets no answer), bearer tokens apply to bridged calls, --tls-client-ca
// admits only client certificates of its CA, a peer that never finishes its handshake is cut off
// by the request deadline without blocking others, and a non-loopback --http needs the same
// credential as --listen. The log names the browser as the peer of a bridged call.
#include "server/credential_flags.h"
#include "server/server_process.h"

#include <chrono>
#include <csignal>
#include <gtest/gtest.h>
#include <httplib.h>
#include <poll.h>
#include <sys/socket.h>
#include <thread>
#include <unistd.h>

namespace ls::test {
namespace {

using Clock = std::chrono::steady_clock;
constexpr const char* kToken = "https-test-token-0123456789";

std::string tokenFile() {
    return tokenFileFlag(kToken);
}

// An HTTPS client of the test server that verifies its certificate against the test CA.
std::unique_ptr<httplib::SSLClient>
httpsClient(const ServerProcess& server, const TestCertificates& c,
            ClientCertificate client = ClientCertificate::None) {
    std::signal(SIGPIPE, SIG_IGN); // a refused handshake closes the socket under SSL_write
    std::unique_ptr<httplib::SSLClient> https;
    if (client == ClientCertificate::None) {
        https = std::make_unique<httplib::SSLClient>("127.0.0.1", server.httpPort());
    } else {
        const bool trusted = client == ClientCertificate::Trusted;
        https = std::make_unique<httplib::SSLClient>(
            "127.0.0.1", server.httpPort(), (trusted ? c.clientCert : c.rogueClientCert).string(),
            (trusted ? c.clientKey : c.rogueClientKey).string());
    }
    https->set_ca_cert_path(c.caCert.c_str());
    https->enable_server_certificate_verification(true);
    https->set_connection_timeout(30);
    https->set_read_timeout(30);
    return https;
}

// A unary gRPC-Web call of ListScenes (an empty request message) over HTTPS.
// `forgedPeer`: a client's attempt to name the peer the server logs.
httplib::Result listScenes(httplib::SSLClient& https, const std::string& token,
                           const std::string& forgedPeer = "") {
    httplib::Headers headers{{"x-grpc-web", "1"}};
    if (!forgedPeer.empty()) {
        headers.emplace("x-lightscope-bridged-peer", forgedPeer);
    }
    if (!token.empty()) {
        headers.emplace("authorization", "Bearer " + token);
    }
    return https.Post("/lightscope.v1.SceneService/ListScenes", headers, std::string(5, '\0'),
                      "application/grpc-web+proto");
}

TEST(HttpsPort, ServesHealthAndTheBridgeOverTlsOnly) {
    const TestCertificates certs = makeTestCertificates();
    ServerProcess server(tlsFlags(certs, {tokenFile()}));
    EXPECT_NE(server.output().find("gRPC-Web on https://127.0.0.1:"), std::string::npos);

    const auto https = httpsClient(server, certs);
    const auto health = https->Get("/healthz");
    ASSERT_TRUE(health) << httplib::to_string(health.error());
    EXPECT_EQ(health->status, 200);
    EXPECT_EQ(health->body, "ok\n");

    // Bridged calls: the token applies as on the gRPC port (trailers-only refusal without it).
    const auto refused = listScenes(*https, "");
    ASSERT_TRUE(refused);
    EXPECT_EQ(refused->get_header_value("grpc-status"), "16");
    const auto listed = listScenes(*https, kToken, "ipv4:6.6.6.6:1");
    ASSERT_TRUE(listed);
    EXPECT_EQ(listed->status, 200);
    EXPECT_NE(listed->body.find("grpc-status:0"), std::string::npos);
    // The log names the browser as the peer of the bridged call; a forged name is dropped.
    std::string log;
    for (int i = 0; i < 100 && log.find("method=ListScenes status=OK") == std::string::npos; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        log = server.output();
    }
    EXPECT_NE(log.find("status=OK duration_ms="), std::string::npos) << log;
    EXPECT_NE(log.find("peer=grpc-web:ipv4:127.0.0.1:"), std::string::npos) << log;
    EXPECT_EQ(log.find("6.6.6.6"), std::string::npos) << log;

    // A plaintext request to the TLS port is not answered with a page.
    const int fd = connectLoopback(server.httpPort());
    const std::string plain = "GET /healthz HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n";
    ::send(fd, plain.data(), plain.size(), MSG_NOSIGNAL);
    std::string reply;
    char buffer[512];
    for (ssize_t n; (n = ::recv(fd, buffer, sizeof buffer, 0)) > 0;) {
        reply.append(buffer, size_t(n));
    }
    ::close(fd);
    EXPECT_EQ(reply.find("200 OK"), std::string::npos) << reply;
}

TEST(HttpsPort, MutualTlsAdmitsOnlyClientCertificatesOfTheCa) {
    const TestCertificates certs = makeTestCertificates();
    ServerProcess server(tlsFlags(certs, {"--tls-client-ca=" + certs.caCert.string()}));
    const auto trusted = httpsClient(server, certs, ClientCertificate::Trusted)->Get("/healthz");
    ASSERT_TRUE(trusted) << httplib::to_string(trusted.error());
    EXPECT_EQ(trusted->status, 200);
    for (const auto client : {ClientCertificate::None, ClientCertificate::Rogue}) {
        const auto refused = httpsClient(server, certs, client)->Get("/healthz");
        EXPECT_FALSE(refused) << "answered with status " << refused->status;
    }
}

TEST(HttpsPort, AStalledHandshakeIsCutOffByTheRequestDeadline) {
    const TestCertificates certs = makeTestCertificates();
    ServerProcess server(tlsFlags(certs, {"--http-request-timeout=1"}));
    // Half a ClientHello's record header, then silence.
    const int fd = connectLoopback(server.httpPort());
    ::send(fd, "\x16\x03", 2, MSG_NOSIGNAL);
    const auto https = httpsClient(server, certs);
    const auto health = https->Get("/healthz"); // another client is served meanwhile
    ASSERT_TRUE(health) << httplib::to_string(health.error());
    EXPECT_EQ(health->status, 200);
    const auto start = Clock::now();
    pollfd p{fd, POLLIN, 0};
    ASSERT_EQ(::poll(&p, 1, 20'000), 1) << "the stalled peer was never cut off";
    char byte;
    EXPECT_LE(::recv(fd, &byte, 1, 0), 0); // closed, no HTTP answer
    EXPECT_LT(std::chrono::duration<double>(Clock::now() - start).count(), 20.0);
    ::close(fd);
}

TEST(HttpsPort, NonLoopbackHttpNeedsTheSameCredentialAsTheGrpcPort) {
    const TestCertificates certs = makeTestCertificates();
    const std::string anyHttp = "--http=0.0.0.0:0";
    expectRefused({anyHttp}, "serve HTTP (gRPC-Web, the page) on 0.0.0.0");
    expectRefused({anyHttp, tokenFile()}, "bearer tokens over plaintext");
    EXPECT_TRUE(ServerProcess({anyHttp, tokenFile(), "--insecure"}).running());
    EXPECT_TRUE(ServerProcess(tlsFlags(certs, {anyHttp, tokenFile()})).running());
    EXPECT_TRUE(
        ServerProcess(tlsFlags(certs, {anyHttp, "--tls-client-ca=" + certs.caCert.string()}))
            .running());
}

} // namespace
} // namespace ls::test
