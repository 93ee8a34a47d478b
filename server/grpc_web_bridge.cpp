// The gRPC-Web bridge; see grpc_web_bridge.h.
#include "server/grpc_web_bridge.h"

#include "server/bridged_peer.h"
#include "server/grpc_web_frames.h"

#include <array>
#include <condition_variable>
#include <grpcpp/client_context.h>
#include <grpcpp/generic/generic_stub.h>
#include <grpcpp/support/byte_buffer.h>
#include <mutex>
#include <spdlog/spdlog.h>

namespace ls::server {

namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kLivenessCheck = std::chrono::milliseconds(100); // how soon a gone browser is seen
constexpr auto kFirstMessageWait = std::chrono::milliseconds(500); // for a trailers-only error

constexpr std::string_view kBinaryType = "application/grpc-web+proto";
constexpr std::string_view kTextType = "application/grpc-web-text+proto";

// HTTP-level request headers that are not call metadata.
constexpr std::array<std::string_view, 22> kHttpOnlyHeaders = {"accept",
                                                               "accept-encoding",
                                                               "accept-language",
                                                               "cache-control",
                                                               "connection",
                                                               "content-length",
                                                               "content-type",
                                                               "cookie",
                                                               "expect",
                                                               "grpc-timeout",
                                                               "host",
                                                               "keep-alive",
                                                               "origin",
                                                               "pragma",
                                                               "referer",
                                                               "te",
                                                               "transfer-encoding",
                                                               "upgrade",
                                                               "user-agent",
                                                               "x-grpc-web",
                                                               "x-user-agent",
                                                               "priority"};

std::string lower(std::string_view text) {
    std::string s(text);
    for (char& c : s) {
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    return s;
}

bool isMetadataKey(std::string_view key) {
    return !key.empty() && std::all_of(key.begin(), key.end(), [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '_' || c == '.';
    });
}

bool isPrintable(std::string_view value) {
    return std::all_of(value.begin(), value.end(), [](char c) { return c >= 0x20 && c <= 0x7E; });
}

// Copies the request headers that are call metadata onto `context`.
void forwardMetadata(const httplib::Headers& headers, grpc::ClientContext& context) {
    for (const auto& [name, value] : headers) {
        const std::string key = lower(name);
        const bool httpOnly = std::find(kHttpOnlyHeaders.begin(), kHttpOnlyHeaders.end(), key) !=
                              kHttpOnlyHeaders.end();
        const bool binary = key.size() > 4 && key.ends_with("-bin");
        if (httpOnly || key.starts_with("sec-") || key.starts_with("grpc-") ||
            key.starts_with("access-control-") || key == "remote_addr" || key == "remote_port" ||
            key == "local_addr" || key == "local_port" || key == kBridgedPeerKey ||
            !isMetadataKey(key) || (!binary && !isPrintable(value))) {
            continue;
        }
        context.AddMetadata(key, value);
    }
}

std::string bytesOf(const grpc::ByteBuffer& buffer) {
    std::vector<grpc::Slice> slices;
    std::string out;
    if (buffer.Dump(&slices).ok()) {
        out.reserve(buffer.Length());
        for (const grpc::Slice& s : slices) {
            out.append(reinterpret_cast<const char*>(s.begin()), s.size());
        }
    }
    return out;
}

// A trailers-only response: the status in the HTTP headers and no body.
void trailersOnly(httplib::Response& response, std::string_view type, int code,
                  std::string_view message) {
    response.status = 200;
    response.set_header("grpc-status", std::to_string(code));
    if (!message.empty()) {
        response.set_header("grpc-message", grpcweb::percentEncode(message));
    }
    response.set_content("", std::string(type));
}

} // namespace

// One bridged call: the generic bidi reactor (one write, then reads one at a time, each asked
// for by the HTTP side once it has written the last) and the hand-over to the HTTP worker.
struct GrpcWebBridge::Call final : grpc::ClientBidiReactor<grpc::ByteBuffer, grpc::ByteBuffer> {
    enum class Next { Message, Done, Gone, Later };

    Call(const GrpcWebBridge& owner, std::string_view message) : bridge(owner) {
        const grpc::Slice slice(message.data(), message.size());
        request = grpc::ByteBuffer(&slice, 1);
    }

    void start(const std::string& method, std::shared_ptr<Call> keep) {
        self = std::move(keep); // alive until OnDone, whoever else lets go
        grpc::GenericStub stub(bridge.channel_);
        stub.PrepareBidiStreamingCall(&context, method, grpc::StubOptions(), this);
        AddHold(); // released when reads are over, so OnDone waits for the HTTP side
        StartWriteLast(&request, grpc::WriteOptions());
        StartRead(&incoming);
        StartCall();
    }

    void OnReadDone(bool ok) override {
        {
            std::lock_guard lock(mutex);
            (ok ? haveMessage : readsOver) = true;
        }
        changed.notify_all();
        if (!ok) {
            RemoveHold();
        }
    }

    void OnDone(const grpc::Status& s) override {
        std::shared_ptr<Call> keep;
        {
            std::lock_guard lock(mutex);
            status = s;
            done = true;
            keep = std::move(self);
        }
        changed.notify_all();
    } // `keep` may be the last owner: nothing touches the call after this

    // Waits for the next message or the end, until `until` (then Later); `alive` says whether
    // the browser is still there (if not, or the bridge stops, the call is cancelled: Gone).
    template <class Alive>
    Next wait(Alive&& alive, Clock::time_point until = Clock::time_point::max()) {
        std::unique_lock lock(mutex);
        while (!haveMessage && !done) {
            if (Clock::now() >= until) {
                return Next::Later;
            }
            if (changed.wait_for(lock, kLivenessCheck) == std::cv_status::timeout &&
                (bridge.stopping_ || !alive())) {
                lock.unlock();
                context.TryCancel();
                return Next::Gone;
            }
        }
        return haveMessage ? Next::Message : Next::Done;
    }

    // The message that arrived, as bytes; asks for the next one.
    std::string take() {
        std::string bytes;
        {
            std::lock_guard lock(mutex);
            bytes = bytesOf(incoming);
            haveMessage = false;
        }
        StartRead(&incoming);
        return bytes;
    }

    grpc::Status finalStatus() {
        std::lock_guard lock(mutex);
        return status;
    }

    const GrpcWebBridge& bridge;
    grpc::ClientContext context;
    grpc::ByteBuffer request, incoming;
    std::mutex mutex;
    std::condition_variable changed;
    bool haveMessage = false, readsOver = false, done = false;
    grpc::Status status;
    std::shared_ptr<Call> self;
};

GrpcWebBridge::GrpcWebBridge(std::shared_ptr<grpc::Channel> channel, GrpcWebOptions options)
    : channel_(std::move(channel)), options_(std::move(options)) {}

GrpcWebBridge::~GrpcWebBridge() {
    stop();
}

void GrpcWebBridge::stop() {
    stopping_ = true;
}

void GrpcWebBridge::install(BoundedHttpServer& server) {
    static const std::string kRoute = R"(/[A-Za-z_][A-Za-z0-9_.]*/[A-Za-z_][A-Za-z0-9_]*)";
    server.Post(kRoute, [this](const httplib::Request& q, httplib::Response& r) { handle(q, r); });
    server.Options(kRoute, [this](const httplib::Request& q, httplib::Response& r) {
        addCors(q, r);
        const bool allowed = r.has_header("Access-Control-Allow-Origin");
        r.status = allowed ? 204 : 403;
        if (allowed) {
            r.set_header("Access-Control-Allow-Methods", "POST");
            r.set_header("Access-Control-Allow-Headers",
                         "content-type, x-grpc-web, x-user-agent, grpc-timeout, authorization");
            r.set_header("Access-Control-Max-Age", "600");
        }
    });
    // A body over the payload limit is refused by httplib before any handler: say so in the
    // gRPC-Web way, so that the client sees RESOURCE_EXHAUSTED, not an HTTP error.
    const size_t maxBody = (options_.maxMessageBytes + grpcweb::kFrameHeaderBytes) * 4 / 3 + 4;
    server.set_payload_max_length(maxBody);
    const httplib::Server::HandlerWithResponse tooLarge = [this](const httplib::Request& q,
                                                                 httplib::Response& r) {
        if (r.status != 413 ||
            !q.get_header_value("Content-Type").starts_with("application/grpc-web")) {
            return httplib::Server::HandlerResponse::Unhandled;
        }
        addCors(q, r);
        trailersOnly(r, kBinaryType, int(grpc::StatusCode::RESOURCE_EXHAUSTED),
                     "grpc-web: the request is over the limit of " +
                         std::to_string(options_.maxMessageBytes) + " bytes per message");
        return httplib::Server::HandlerResponse::Handled;
    };
    server.set_error_handler(tooLarge);
}

void GrpcWebBridge::addCors(const httplib::Request& request, httplib::Response& response) const {
    const std::string origin = request.get_header_value("Origin");
    if (origin.empty() || options_.corsOrigin.empty() ||
        (options_.corsOrigin != "*" && options_.corsOrigin != origin)) {
        return;
    }
    response.set_header("Access-Control-Allow-Origin", origin);
    response.set_header("Vary", "Origin");
    response.set_header("Access-Control-Expose-Headers",
                        "grpc-status, grpc-message, grpc-status-details-bin");
}

void GrpcWebBridge::handle(const httplib::Request& request, httplib::Response& response) {
    addCors(request, response);
    const std::string type = request.get_header_value("Content-Type");
    const bool text = type.starts_with("application/grpc-web-text");
    if (!text && type != "application/grpc-web" && !type.starts_with(kBinaryType)) {
        response.status = 415;
        response.set_content("expected application/grpc-web+proto or grpc-web-text\n",
                             "text/plain");
        return;
    }
    const std::string_view responseType = text ? kTextType : kBinaryType;
    const auto fail = [&](grpc::StatusCode code, const std::string& message) {
        trailersOnly(response, responseType, int(code), message);
    };
    if (stopping_) {
        return fail(grpc::StatusCode::UNAVAILABLE, "the server is shutting down");
    }
    std::string decoded;
    std::vector<std::string_view> messages;
    try {
        if (text) {
            decoded = grpcweb::base64Decode(request.body);
        }
        messages =
            grpcweb::parseRequestFrames(text ? decoded : request.body, options_.maxMessageBytes);
    } catch (const std::length_error& e) {
        return fail(grpc::StatusCode::RESOURCE_EXHAUSTED, e.what());
    } catch (const std::invalid_argument& e) {
        return fail(grpc::StatusCode::INVALID_ARGUMENT, e.what());
    }
    if (messages.size() != 1) {
        return fail(grpc::StatusCode::INVALID_ARGUMENT,
                    "grpc-web: expected one request message, got " +
                        std::to_string(messages.size()));
    }
    if (open_.fetch_add(1) >= options_.maxStreams) {
        --open_;
        return fail(grpc::StatusCode::RESOURCE_EXHAUSTED,
                    "the HTTP port serves at most " + std::to_string(options_.maxStreams) +
                        " gRPC-Web calls at once (--http-threads)");
    }
    auto call = std::make_shared<Call>(*this, messages.front());
    std::optional<std::chrono::nanoseconds> timeout;
    if (request.has_header("grpc-timeout")) {
        timeout = grpcweb::parseTimeout(request.get_header_value("grpc-timeout"));
        if (!timeout) {
            --open_;
            return fail(grpc::StatusCode::INVALID_ARGUMENT, "grpc-web: malformed grpc-timeout");
        }
        call->context.set_deadline(std::chrono::system_clock::now() + *timeout);
    }
    forwardMetadata(request.headers, call->context);
    nameBridgedPeer(call->context, request.remote_addr, request.remote_port);
    call->start(request.path, call);

    // An end before any message (within a short wait) is answered trailers-only; otherwise the
    // headers go out and the frames follow.
    const auto unknown = [] { return true; }; // the socket is not reachable from here
    switch (call->wait(unknown, Clock::now() + kFirstMessageWait)) {
    case Call::Next::Done: {
        --open_;
        const grpc::Status status = call->finalStatus();
        return fail(status.error_code(), status.error_message());
    }
    case Call::Next::Gone:
        --open_;
        return fail(grpc::StatusCode::UNAVAILABLE, "the server is shutting down");
    case Call::Next::Message:
    case Call::Next::Later:
        break;
    }
    const auto encode = [text](std::string frame) {
        return text ? grpcweb::base64Encode(frame) : frame;
    };
    response.set_header("grpc-accept-encoding", "identity");
    response.set_chunked_content_provider(
        std::string(responseType),
        [call, encode](size_t, httplib::DataSink& sink) {
            const auto alive = [&sink] { return sink.is_writable(); };
            const Call::Next next = call->wait(alive);
            if (next == Call::Next::Gone) {
                return false; // cancelled; the worker closes the connection
            }
            if (next == Call::Next::Done) {
                const grpc::Status status = call->finalStatus();
                const std::string trailers = encode(
                    grpcweb::trailersFrame(int(status.error_code()), status.error_message()));
                sink.write(trailers.data(), trailers.size());
                sink.done();
                return true;
            }
            const std::string frame = encode(grpcweb::dataFrame(call->take()));
            if (!sink.write(frame.data(), frame.size())) {
                call->context.TryCancel();
                return false;
            }
            return true;
        },
        [this, call](bool) {
            call->context.TryCancel(); // a no-op when the call has ended
            --open_;
        });
}

} // namespace ls::server
