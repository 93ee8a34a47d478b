// TLS on the HTTP port; see http_tls.h.
#include "server/http_tls.h"

#include <algorithm>
#include <climits>
#include <fcntl.h>
#include <openssl/err.h>
#include <openssl/ssl.h>
#include <poll.h>
#include <stdexcept>
#include <string>

namespace ls::server {

namespace {

// OpenSSL's reason for the last failure on this thread, e.g. "no such file".
std::string lastError() {
    const unsigned long code = ERR_get_error();
    ERR_clear_error();
    if (code == 0) {
        return "unknown error";
    }
    char text[256];
    ERR_error_string_n(code, text, sizeof text);
    return text;
}

void require(bool ok, const std::string& what) {
    if (!ok) {
        throw std::runtime_error("HTTP port TLS: " + what + ": " + lastError());
    }
}

} // namespace

HttpTlsContext::HttpTlsContext(const HttpTlsFiles& files)
    : context_(SSL_CTX_new(TLS_server_method())) {
    require(context_ != nullptr, "cannot create a TLS context");
    SSL_CTX_set_min_proto_version(context_, TLS1_2_VERSION);
    SSL_CTX_set_options(context_, SSL_OP_NO_RENEGOTIATION | SSL_OP_NO_COMPRESSION);
    // httplib writes what is left after a partial write, from the same buffer or a moved one.
    SSL_CTX_set_mode(context_, SSL_MODE_ENABLE_PARTIAL_WRITE | SSL_MODE_ACCEPT_MOVING_WRITE_BUFFER);
    require(SSL_CTX_use_certificate_chain_file(context_, files.cert.c_str()) == 1,
            "--tls-cert " + files.cert.string());
    require(SSL_CTX_use_PrivateKey_file(context_, files.key.c_str(), SSL_FILETYPE_PEM) == 1,
            "--tls-key " + files.key.string());
    require(SSL_CTX_check_private_key(context_) == 1,
            "--tls-key " + files.key.string() + " does not match --tls-cert");
    if (!files.clientCa.empty()) {
        const std::string ca = files.clientCa.string();
        require(SSL_CTX_load_verify_locations(context_, ca.c_str(), nullptr) == 1,
                "--tls-client-ca " + ca);
        STACK_OF(X509_NAME)* names = SSL_load_client_CA_file(ca.c_str());
        require(names != nullptr, "--tls-client-ca " + ca);
        SSL_CTX_set_client_CA_list(context_, names); // takes ownership
        SSL_CTX_set_verify(context_, SSL_VERIFY_PEER | SSL_VERIFY_FAIL_IF_NO_PEER_CERT, nullptr);
    }
}

HttpTlsContext::~HttpTlsContext() {
    SSL_CTX_free(context_);
}

TlsConnection::TlsConnection(const HttpTlsContext& context, int fd) : ssl_(SSL_new(context.get())) {
    ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
    if (ssl_ != nullptr) {
        SSL_set_fd(ssl_, fd);
    }
}

TlsConnection::~TlsConnection() {
    if (ssl_ != nullptr) {
        ERR_clear_error();
        SSL_shutdown(ssl_); // non-blocking: one try
        SSL_free(ssl_);
    }
    ERR_clear_error();
}

int TlsConnection::retry(const std::function<int()>& step, const SocketWait& wait) {
    if (ssl_ == nullptr) {
        return -1;
    }
    for (;;) {
        ERR_clear_error();
        const int n = step();
        if (n > 0) {
            return n;
        }
        switch (SSL_get_error(ssl_, n)) {
        case SSL_ERROR_WANT_READ:
            if (!wait(POLLIN)) {
                return -1;
            }
            break;
        case SSL_ERROR_WANT_WRITE:
            if (!wait(POLLOUT)) {
                return -1;
            }
            break;
        case SSL_ERROR_ZERO_RETURN:
            return 0; // close_notify from the peer
        default:
            ERR_clear_error();
            return -1; // a failed handshake, a reset connection, a bad record
        }
    }
}

bool TlsConnection::handshake(const SocketWait& wait) {
    return retry([this] { return SSL_accept(ssl_); }, wait) > 0;
}

ssize_t TlsConnection::read(char* data, size_t size, const SocketWait& wait) {
    const int n = int(std::min<size_t>(size, INT_MAX));
    return retry([&] { return SSL_read(ssl_, data, n); }, wait);
}

ssize_t TlsConnection::write(const char* data, size_t size, const SocketWait& wait) {
    const int n = int(std::min<size_t>(size, INT_MAX));
    return retry([&] { return SSL_write(ssl_, data, n); }, wait);
}

bool TlsConnection::hasBufferedData() const {
    return ssl_ != nullptr && SSL_pending(ssl_) > 0;
}

} // namespace ls::server
