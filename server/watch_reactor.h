// One Watch stream (gRPC callback API, so a thousand watchers need no thousand threads). Latest
// wins: at most one event is in flight per stream; when it has been written, the reactor picks the
// next subscription that has a newer state than it last sent and is within its rate, round robin,
// and builds (or takes from the session's cache) that state's event. A client that reads nothing
// holds one event on the server, never a queue.
#pragma once

#include "lightscope/v1/sessions.pb.h"
#include "server/metrics.h"
#include "server/options.h"
#include "server/session.h"

#include <atomic>
#include <chrono>
#include <grpcpp/support/server_callback.h>
#include <map>
#include <memory>
#include <mutex>
#include <optional>

namespace ls::server {

class WatchReactor final : public grpc::ServerWriteReactor<pb::Event>, public SessionWatcher {
public:
    // The request must be validated (validateWatchRequest). Throws RESOURCE_EXHAUSTED at
    // --max-watchers.
    WatchReactor(std::shared_ptr<Session> session, pb::WatchRequest request, const Limits& limits,
                 Metrics& metrics);
    // Registers with the session and sends the current state.
    void start();

    void wake() override;
    void sessionClosed(bool shuttingDown) override;

    void OnWriteDone(bool ok) override;
    void OnCancel() override;
    void OnDone() override;

private:
    struct Channel {
        uint64_t version = 0; // session version of the last state sent
        std::chrono::steady_clock::time_point sent{};
        uint64_t step = 0; // tapered frames: the step sent (frame_taper.h)
    };
    void schedule();
    void sendNext(); // with mutex_ held
    std::shared_ptr<const pb::Event> nextEvent();
    // Records the scene version sent; the SceneChanged event for it (none for the first).
    std::shared_ptr<const pb::Event> announce(uint64_t sceneVersion);
    // Records the tools version sent; the ToolsChanged event for it (none for the first, unless
    // the client said which version it has).
    std::shared_ptr<const pb::Event> announceTools(uint64_t toolsVersion);
    std::vector<std::pair<std::string, double>> channels() const; // key, min interval (s)
    pb::Event build(const std::string& key) const;
    void finish(grpc::Status status);

    std::shared_ptr<Session> session_;
    const pb::WatchRequest request_;
    const Limits& limits_;
    Metrics& metrics_;
    const std::string frameKey_, probeKey_, pathsKey_; // event cache keys (event_cache_key.h)
    std::mutex mutex_;
    std::atomic<bool> pending_{false}, writing_{false};
    bool finished_ = false;
    std::optional<grpc::Status> finishStatus_;
    std::shared_ptr<const pb::Event> inFlight_;
    std::map<std::string, Channel> sent_;
    uint64_t sceneVersionSent_ = 0;
    uint64_t toolsVersionSent_; // the client's at the start (WatchRequest.tools_version)
    size_t cursor_ = 0;
};

// Throws ApiError (INVALID_ARGUMENT naming the field) for a bad subscription.
void validateWatchRequest(const pb::WatchRequest& request, const Limits& limits);

} // namespace ls::server
