// The metrics/health HTTP endpoint; see http_server.h.
#include "server/http_server.h"

#include <arpa/inet.h>
#include <netdb.h>
#include <netinet/in.h>
#include <poll.h>
#include <stdexcept>
#include <sys/socket.h>
#include <unistd.h>

namespace ls::server {

namespace {

void sendAll(int fd, const std::string& data) {
    size_t sent = 0;
    while (sent < data.size()) {
        const ssize_t n = ::send(fd, data.data() + sent, data.size() - sent, MSG_NOSIGNAL);
        if (n <= 0) {
            return;
        }
        sent += size_t(n);
    }
}

std::string response(int code, const char* reason, const std::string& type,
                     const std::string& body) {
    return "HTTP/1.1 " + std::to_string(code) + " " + reason + "\r\nContent-Type: " + type +
           "\r\nContent-Length: " + std::to_string(body.size()) + "\r\nConnection: close\r\n\r\n" +
           body;
}

} // namespace

HttpServer::HttpServer(const std::string& address, Handler metrics) : metrics_(std::move(metrics)) {
    const auto colon = address.rfind(':');
    if (colon == std::string::npos) {
        throw std::runtime_error("--http " + address + ": expected host:port");
    }
    std::string host = address.substr(0, colon);
    if (host.size() >= 2 && host.front() == '[') {
        host = host.substr(1, host.size() - 2);
    }
    const std::string port = address.substr(colon + 1);
    addrinfo hints{}, *found = nullptr;
    hints.ai_family = AF_UNSPEC;
    hints.ai_socktype = SOCK_STREAM;
    hints.ai_flags = AI_PASSIVE;
    if (getaddrinfo(host.empty() ? nullptr : host.c_str(), port.c_str(), &hints, &found) != 0 ||
        !found) {
        throw std::runtime_error("--http " + address + ": cannot resolve the address");
    }
    socket_ = ::socket(found->ai_family, SOCK_STREAM | SOCK_CLOEXEC, 0);
    const int one = 1;
    setsockopt(socket_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    const bool bound = socket_ >= 0 && ::bind(socket_, found->ai_addr, found->ai_addrlen) == 0 &&
                       ::listen(socket_, 64) == 0;
    freeaddrinfo(found);
    if (!bound) {
        if (socket_ >= 0) {
            ::close(socket_);
        }
        throw std::runtime_error("--http " + address + ": cannot listen there (in use?)");
    }
    sockaddr_storage local{};
    socklen_t size = sizeof local;
    getsockname(socket_, reinterpret_cast<sockaddr*>(&local), &size);
    port_ = local.ss_family == AF_INET6 ? ntohs(reinterpret_cast<sockaddr_in6*>(&local)->sin6_port)
                                        : ntohs(reinterpret_cast<sockaddr_in*>(&local)->sin_port);
    thread_ = std::thread([this] { loop(); });
}

HttpServer::~HttpServer() {
    stop();
}

void HttpServer::stop() {
    stopping_ = true;
    if (thread_.joinable()) {
        thread_.join();
    }
    if (socket_ >= 0) {
        ::close(socket_);
        socket_ = -1;
    }
}

void HttpServer::loop() {
    while (!stopping_) {
        pollfd p{socket_, POLLIN, 0};
        if (::poll(&p, 1, 100) <= 0) {
            continue;
        }
        const int client = ::accept4(socket_, nullptr, nullptr, SOCK_CLOEXEC);
        if (client >= 0) {
            serve(client);
            ::close(client);
        }
    }
}

void HttpServer::serve(int client) {
    std::string request;
    char buffer[4096];
    while (request.find("\r\n\r\n") == std::string::npos && request.size() < 16384) {
        pollfd p{client, POLLIN, 0};
        if (::poll(&p, 1, 2000) <= 0) {
            return; // a client that sends nothing does not hold the thread
        }
        const ssize_t n = ::recv(client, buffer, sizeof buffer, 0);
        if (n <= 0) {
            return;
        }
        request.append(buffer, size_t(n));
    }
    const auto lineEnd = request.find("\r\n");
    const std::string line = request.substr(0, lineEnd);
    if (line.rfind("GET /metrics", 0) == 0) {
        sendAll(client, response(200, "OK", "text/plain; version=0.0.4", metrics_()));
    } else if (line.rfind("GET /healthz", 0) == 0) {
        sendAll(client, response(200, "OK", "text/plain", "ok\n"));
    } else {
        sendAll(client, response(404, "Not Found", "text/plain", "not found\n"));
    }
}

} // namespace ls::server
