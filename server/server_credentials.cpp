// Credentials of the gRPC port; see server_credentials.h.
#include "server/server_credentials.h"

#include "server/auth_processor.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace ls::server {

namespace {

std::string readFile(const std::string& path, const char* option) {
    std::ifstream in(path);
    if (!in) {
        throw std::runtime_error(std::string(option) + " " + path + ": cannot be read");
    }
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

} // namespace

std::shared_ptr<grpc::ServerCredentials> serverCredentials(const ServerOptions& o,
                                                           const TokenAuth& auth) {
    if (o.tlsCert.empty()) {
        return grpc::InsecureServerCredentials();
    }
    grpc::SslServerCredentialsOptions ssl;
    ssl.pem_key_cert_pairs.push_back(
        {readFile(o.tlsKey, "--tls-key"), readFile(o.tlsCert, "--tls-cert")});
    if (!o.tlsClientCa.empty()) {
        ssl.pem_root_certs = readFile(o.tlsClientCa, "--tls-client-ca");
        ssl.client_certificate_request = GRPC_SSL_REQUEST_AND_REQUIRE_CLIENT_CERTIFICATE_AND_VERIFY;
    }
    auto credentials = grpc::SslServerCredentials(ssl);
    if (auth.enabled()) {
        credentials->SetAuthMetadataProcessor(std::make_shared<TokenAuthProcessor>(auth));
    }
    return credentials;
}

} // namespace ls::server
