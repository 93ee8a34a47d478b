// Test certificates; see test_certificates.h.
#include "server/test_certificates.h"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

namespace ls::test {

namespace fs = std::filesystem;

namespace {

void openssl(const std::string& arguments) {
    const std::string command = "openssl " + arguments + " >/dev/null 2>&1";
    if (std::system(command.c_str()) != 0) {
        throw std::runtime_error("failed: " + command);
    }
}

// A key and a certificate signed by `ca` (or self-signed when `ca` is empty).
void certificate(const fs::path& dir, const std::string& name, const std::string& subject,
                 const std::string& ca, const std::string& extensions) {
    const std::string key = (dir / (name + ".key")).string();
    const std::string cert = (dir / (name + ".pem")).string();
    const std::string ext = (dir / (name + ".ext")).string();
    std::ofstream(ext) << extensions << "\n";
    if (ca.empty()) {
        openssl("req -x509 -newkey rsa:2048 -nodes -days 2 -subj '" + subject + "' -keyout " + key +
                " -out " + cert +
                " -addext basicConstraints=critical,CA:TRUE -addext "
                "keyUsage=critical,keyCertSign,cRLSign");
        return;
    }
    const std::string csr = (dir / (name + ".csr")).string();
    openssl("req -newkey rsa:2048 -nodes -subj '" + subject + "' -keyout " + key + " -out " + csr);
    openssl("x509 -req -in " + csr + " -CA " + (dir / (ca + ".pem")).string() + " -CAkey " +
            (dir / (ca + ".key")).string() + " -CAcreateserial -days 2 -extfile " + ext + " -out " +
            cert);
}

std::string readFile(const fs::path& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

} // namespace

TestCertificates makeTestCertificates() {
    // A new folder each time: one left by an earlier process of the same pid holds other keys.
    std::string pattern = (fs::temp_directory_path() / "lightscope-certs-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) {
        throw std::runtime_error("cannot create a folder for the test certificates");
    }
    const fs::path dir = pattern;
    certificate(dir, "ca", "/CN=lightscope test CA", "", "");
    certificate(dir, "rogue-ca", "/CN=some other CA", "", "");
    certificate(dir, "server", "/CN=localhost", "ca",
                "subjectAltName=IP:127.0.0.1,DNS:localhost\nextendedKeyUsage=serverAuth");
    certificate(dir, "client", "/CN=lightscope test client", "ca", "extendedKeyUsage=clientAuth");
    certificate(dir, "rogue", "/CN=lightscope test client", "rogue-ca",
                "extendedKeyUsage=clientAuth");
    return {dir / "ca.pem",     dir / "server.pem", dir / "server.key", dir / "client.pem",
            dir / "client.key", dir / "rogue.pem",  dir / "rogue.key"};
}

std::shared_ptr<grpc::Channel> tlsChannel(const std::string& address, const TestCertificates& c,
                                          ClientCertificate client) {
    grpc::SslCredentialsOptions ssl;
    ssl.pem_root_certs = readFile(c.caCert);
    if (client == ClientCertificate::Trusted) {
        ssl.pem_cert_chain = readFile(c.clientCert);
        ssl.pem_private_key = readFile(c.clientKey);
    } else if (client == ClientCertificate::Rogue) {
        ssl.pem_cert_chain = readFile(c.rogueClientCert);
        ssl.pem_private_key = readFile(c.rogueClientKey);
    }
    grpc::ChannelArguments args;
    args.SetInt("lightscope.test.client", int(client)); // a connection of its own per identity
    return grpc::CreateCustomChannel(address, grpc::SslCredentials(ssl), args);
}

} // namespace ls::test
