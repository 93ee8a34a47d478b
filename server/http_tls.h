// TLS on the HTTP port, with OpenSSL (the library cpp-httplib is built with): a server context
// from the same PEM files as the gRPC port (--tls-cert, --tls-key; with --tls-client-ca the
// handshake requires a client certificate of those CAs), and per connection a non-blocking TLS
// session whose handshake, reads and writes wait through the caller's deadline-aware wait, so
// that a peer trickling a TLS record byte by byte cannot hold a worker past the request deadline.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <sys/types.h>

struct ssl_st;
struct ssl_ctx_st;

namespace ls::server {

struct HttpTlsFiles {
    std::filesystem::path cert, key; // empty: plaintext HTTP
    std::filesystem::path clientCa;  // empty: no client certificate asked for
    bool enabled() const { return !cert.empty(); }
};

// Waits for poll(2) events on the connection's socket; false: give up (deadline, stop).
using SocketWait = std::function<bool(short events)>;

class HttpTlsContext {
public:
    // Throws std::runtime_error naming the file and OpenSSL's reason if one cannot be used.
    explicit HttpTlsContext(const HttpTlsFiles& files);
    ~HttpTlsContext();
    HttpTlsContext(const HttpTlsContext&) = delete;
    HttpTlsContext& operator=(const HttpTlsContext&) = delete;
    ssl_ctx_st* get() const { return context_; }

private:
    ssl_ctx_st* context_ = nullptr;
};

// One connection's TLS session. Puts the socket in non-blocking mode.
class TlsConnection {
public:
    TlsConnection(const HttpTlsContext& context, int fd);
    ~TlsConnection(); // sends close_notify when it can without waiting
    TlsConnection(const TlsConnection&) = delete;
    TlsConnection& operator=(const TlsConnection&) = delete;

    bool handshake(const SocketWait& wait);
    // Like recv/send: bytes moved, 0 when the peer closed, -1 on error or when `wait` gave up.
    ssize_t read(char* data, size_t size, const SocketWait& wait);
    ssize_t write(const char* data, size_t size, const SocketWait& wait);
    bool hasBufferedData() const; // decrypted bytes ready without reading the socket

private:
    // Runs `step` (an SSL_* call) until it succeeds, waiting for what OpenSSL asks for.
    int retry(const std::function<int()>& step, const SocketWait& wait);

    ssl_st* ssl_ = nullptr;
};

} // namespace ls::server
