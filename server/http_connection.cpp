// Connection handling of the HTTP port; see http_connection.h.
#include "server/http_connection.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <optional>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

namespace ls::server {

namespace {

using Clock = std::chrono::steady_clock;
constexpr std::chrono::milliseconds kSlice{100}; // how often a waiting worker checks for stop

void addressOf(const sockaddr_storage& a, std::string& ip, int& port) {
    char text[INET6_ADDRSTRLEN] = {};
    if (a.ss_family == AF_INET6) {
        const auto& v6 = reinterpret_cast<const sockaddr_in6&>(a);
        inet_ntop(AF_INET6, &v6.sin6_addr, text, sizeof text);
        port = ntohs(v6.sin6_port);
    } else {
        const auto& v4 = reinterpret_cast<const sockaddr_in&>(a);
        inet_ntop(AF_INET, &v4.sin_addr, text, sizeof text);
        port = ntohs(v4.sin_port);
    }
    ip = text;
}

// A socket (plain or TLS) as httplib's Stream, with the deadline of the request being read.
class DeadlineStream final : public httplib::Stream {
public:
    DeadlineStream(int fd, const BoundedHttpServer& server, TlsConnection* tls)
        : fd_(fd), server_(server), tls_(tls) {}

    // A new request starts: all of it must be read by now + the request deadline.
    void beginRequest() { deadline_ = Clock::now() + server_.limits().requestDeadline; }

    // Waits up to `limit` (in slices, so that a stopping server is noticed) for `events`.
    bool waitFor(short events, Clock::time_point limit) const {
        while (!server_.stopping()) {
            const auto left = limit - Clock::now();
            if (left <= Clock::duration::zero()) {
                return false;
            }
            const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(left);
            pollfd p{fd_, events, 0};
            const int n = ::poll(&p, 1, int(std::min(ms, kSlice).count()) + 1);
            if (n > 0) {
                return true;
            }
            if (n < 0 && errno != EINTR) {
                return false;
            }
        }
        return false;
    }

    // Waits for `events` while reading a request: up to the I/O timeout, and never past the
    // request's deadline.
    bool waitToRead(short events) const {
        if (waitFor(events, std::min(deadline_, Clock::now() + server_.limits().ioTimeout))) {
            return true;
        }
        expired_ = expired_ || Clock::now() >= deadline_;
        return false;
    }

    bool waitToWrite(short events) const {
        return waitFor(events, Clock::now() + server_.limits().ioTimeout);
    }

    bool is_readable() const override {
        return (tls_ != nullptr && tls_->hasBufferedData()) || waitToRead(POLLIN);
    }

    // Whether a read failed because the request's deadline had passed.
    bool expired() const { return expired_; }

    // Writable and the peer still there: a closed peer makes the socket readable with EOF.
    bool is_writable() const override {
        if (!waitToWrite(POLLOUT)) {
            return false;
        }
        char byte;
        const ssize_t n = ::recv(fd_, &byte, 1, MSG_PEEK | MSG_DONTWAIT);
        return n > 0 || (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK));
    }

    ssize_t read(char* ptr, size_t size) override {
        if (tls_ != nullptr) {
            return tls_->read(ptr, size, [this](short events) { return waitToRead(events); });
        }
        if (!waitToRead(POLLIN)) {
            return -1;
        }
        return ::recv(fd_, ptr, size, 0);
    }

    ssize_t write(const char* ptr, size_t size) override {
        if (tls_ != nullptr) {
            return tls_->write(ptr, size, [this](short events) { return waitToWrite(events); });
        }
        if (!waitToWrite(POLLOUT)) {
            return -1;
        }
        return ::send(fd_, ptr, size, MSG_NOSIGNAL);
    }

    void get_remote_ip_and_port(std::string& ip, int& port) const override {
        sockaddr_storage a{};
        socklen_t n = sizeof a;
        ::getpeername(fd_, reinterpret_cast<sockaddr*>(&a), &n);
        addressOf(a, ip, port);
    }

    void get_local_ip_and_port(std::string& ip, int& port) const override {
        sockaddr_storage a{};
        socklen_t n = sizeof a;
        ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &n);
        addressOf(a, ip, port);
    }

    socket_t socket() const override { return fd_; }

private:
    int fd_;
    const BoundedHttpServer& server_;
    TlsConnection* tls_; // null: plaintext
    Clock::time_point deadline_ = Clock::now();
    mutable bool expired_ = false;
};

} // namespace

BoundedHttpServer::BoundedHttpServer(HttpConnectionLimits limits,
                                     std::shared_ptr<const HttpTlsContext> tls)
    : limits_(limits), tls_(std::move(tls)) {
    const size_t workers = limits_.workers;
    new_task_queue = [workers] { return new httplib::ThreadPool(workers); };
    // SO_REUSEADDR only: httplib's default adds SO_REUSEPORT, with which a second server on a port
    // in use would start and take a share of its connections.
    set_socket_options([](socket_t sock) {
        const int one = 1;
        ::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    });
    // What the Keep-Alive response header announces; process_and_close_socket enforces it.
    set_keep_alive_max_count(limits_.keepAliveRequests);
    set_keep_alive_timeout(std::max<time_t>(1, limits_.keepAliveIdle.count() / 1000));
}

bool BoundedHttpServer::process_and_close_socket(socket_t sock) {
    // Responses go out in pieces (headers, frames, the trailers): without this, Nagle's algorithm
    // holds each small piece for the peer's delayed ACK, 40 ms or more per unary call.
    const int one = 1;
    ::setsockopt(sock, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    std::optional<TlsConnection> tls;
    if (tls_) {
        tls.emplace(*tls_, sock);
    }
    DeadlineStream stream(sock, *this, tls ? &*tls : nullptr);
    stream.beginRequest(); // the handshake counts as part of the first request
    bool ok = !tls || tls->handshake([&](short events) { return stream.waitToRead(events); });
    for (size_t served = 0; ok && served < limits_.keepAliveRequests; ++served) {
        const bool buffered = tls && tls->hasBufferedData();
        if (!buffered && !stream.waitFor(POLLIN, Clock::now() + limits_.keepAliveIdle)) {
            break; // idle too long, or stopping
        }
        stream.beginRequest();
        bool closed = false;
        const bool last = served + 1 == limits_.keepAliveRequests;
        ok = process_request(stream, last, closed, [](httplib::Request&) {});
        if (!ok || closed || stream.expired()) {
            break; // a client that missed a deadline gets its 400 and loses the connection
        }
    }
    tls.reset(); // close_notify before the socket goes
    ::shutdown(sock, SHUT_RDWR);
    ::close(sock);
    return ok;
}

} // namespace ls::server
