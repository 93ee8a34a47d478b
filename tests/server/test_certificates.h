// Certificates for TLS tests, made with the openssl CLI in a scratch folder: a CA, a server
// certificate for 127.0.0.1/localhost, a client certificate from the same CA, and a client
// certificate from another CA (which the server must refuse); plus client channels using them.
#pragma once

#include <filesystem>
#include <grpcpp/grpcpp.h>
#include <memory>
#include <string>

namespace ls::test {

struct TestCertificates {
    std::filesystem::path caCert, serverCert, serverKey, clientCert, clientKey;
    std::filesystem::path rogueClientCert, rogueClientKey; // signed by another CA
};

// Throws std::runtime_error if openssl fails.
TestCertificates makeTestCertificates();

enum class ClientCertificate { None, Trusted, Rogue };

// A TLS channel to `address` that trusts the test CA and presents the chosen client certificate.
std::shared_ptr<grpc::Channel> tlsChannel(const std::string& address, const TestCertificates& c,
                                          ClientCertificate client = ClientCertificate::None);

} // namespace ls::test
