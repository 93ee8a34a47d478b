// The listen guard and TLS on real server processes with certificates made for the test: a
// non-loopback address needs a token over TLS (or --insecure) or mutual TLS, and exits non-zero
// saying why otherwise; mutual TLS admits only client certificates of its CA; on a TLS port a
// peer without a token is refused inside gRPC before its request reaches the services.
#include "server/credential_flags.h"
#include "server/generic_calls.h"
#include "server/server_process.h"
#include "server/test_certificates.h"

#include <gtest/gtest.h>

namespace ls::test {
namespace {

constexpr const char* kToken = "tls-test-token-0123456789";

std::string tokenFile() {
    return tokenFileFlag(kToken);
}

std::vector<std::string> operator+(std::vector<std::string> a, const std::vector<std::string>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

grpc::Status listScenes(const std::shared_ptr<grpc::Channel>& channel, bool withToken) {
    grpc::ClientContext c;
    c.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(60));
    if (withToken) {
        c.AddMetadata("authorization", std::string("Bearer ") + kToken);
    }
    pb::ListScenesResponse list;
    return pb::SceneService::NewStub(channel)->ListScenes(&c, {}, &list);
}

TEST(TlsGuard, NonLoopbackNeedsATokenOverTlsOrMutualTls) {
    const TestCertificates certs = makeTestCertificates();
    const std::vector<std::string> anyAddress{"--listen=0.0.0.0:0"};
    const std::vector<std::string> clientCa{"--tls-client-ca=" + certs.caCert.string()};
    expectRefused(anyAddress, "without --token-file or mutual TLS");
    expectRefused(anyAddress + std::vector<std::string>{"--insecure"},
                  "without --token-file or mutual TLS");
    expectRefused(anyAddress + tlsFlags(certs), "TLS alone encrypts but lets anyone in");
    expectRefused(anyAddress + std::vector<std::string>{tokenFile()},
                  "bearer tokens over plaintext");
    expectRefused(clientCa, "--tls-client-ca needs --tls-cert");

    EXPECT_TRUE(
        ServerProcess(anyAddress + std::vector<std::string>{tokenFile(), "--insecure"}).running());
    EXPECT_TRUE(ServerProcess(anyAddress + tlsFlags(certs) + std::vector<std::string>{tokenFile()})
                    .running());
    EXPECT_TRUE(ServerProcess(anyAddress + tlsFlags(certs) + clientCa).running());
}

TEST(TlsMutual, OnlyClientCertificatesOfTheCaAreAdmitted) {
    const TestCertificates certs = makeTestCertificates();
    ServerProcess server(tlsFlags(certs) +
                         std::vector<std::string>{"--tls-client-ca=" + certs.caCert.string()});
    EXPECT_NE(server.output().find("mutual TLS"), std::string::npos);
    EXPECT_TRUE(
        listScenes(tlsChannel(server.address(), certs, ClientCertificate::Trusted), false).ok());
    for (const auto client : {ClientCertificate::None, ClientCertificate::Rogue}) {
        const grpc::Status s = listScenes(tlsChannel(server.address(), certs, client), false);
        EXPECT_EQ(s.error_code(), grpc::StatusCode::UNAVAILABLE) << s.error_message();
    }
    EXPECT_EQ(server.output().find("method=ListScenes status=UNAUTHENTICATED"), std::string::npos);
}

TEST(TlsTokens, APeerWithoutTokenIsRefusedBeforeItsMessageReachesTheServices) {
    const TestCertificates certs = makeTestCertificates();
    ServerProcess server(tlsFlags(certs) + std::vector<std::string>{tokenFile()});
    const auto channel = tlsChannel(server.address(), certs);
    pb::UploadPartRequest part;
    part.set_upload_id("1-2");
    part.set_data(std::string(1u << 20, 'x'));
    pb::UploadPartResponse done;
    grpc::ClientContext c;
    c.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(60));
    const grpc::Status refused = pb::SceneService::NewStub(channel)->UploadPart(&c, part, &done);
    EXPECT_EQ(refused.error_code(), grpc::StatusCode::UNAUTHENTICATED) << refused.error_message();
    EXPECT_EQ(listScenes(channel, false).error_code(), grpc::StatusCode::UNAUTHENTICATED);
    EXPECT_TRUE(listScenes(channel, true).ok());
    std::string health;
    EXPECT_TRUE(healthCheck(channel, "", health).ok()); // open without a token here too
    EXPECT_EQ(health, std::string("\x08\x01", 2));
    // gRPC core refused them (auth_processor.h): the services never saw the calls.
    EXPECT_EQ(server.output().find("method=UploadPart"), std::string::npos);
    EXPECT_EQ(server.output().find("method=ListScenes status=UNAUTHENTICATED"), std::string::npos);
}

} // namespace
} // namespace ls::test
