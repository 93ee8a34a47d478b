// All sessions of the server and the scheduler that runs them: one thread drives the shared
// render threads, each time giving the next pass to the running session that has had the least
// compute time (fair share between sessions, whatever their pass sizes). A ticker wakes watchers
// whose rate limit held an event back, and closes sessions idle for --session-idle-timeout.
#pragma once

#include "core/thread_pool.h"
#include "server/metrics.h"
#include "server/options.h"
#include "server/session.h"

#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

namespace ls::server {

class SessionManager {
public:
    SessionManager(const ServerOptions& options, Metrics& metrics);
    ~SessionManager(); // stops (see shutdown)

    // Throws RESOURCE_EXHAUSTED at --max-sessions.
    std::shared_ptr<Session> create(const std::string& sceneId, const Scene& scene,
                                    const RenderSettings& engine, pb::RenderSettings settings,
                                    std::optional<Camera> camera, bool paused);
    // Throws NOT_FOUND for an unknown or closed session.
    std::shared_ptr<Session> get(const std::string& id) const;
    std::vector<std::shared_ptr<Session>> list() const;
    void close(const std::string& id);
    // Whether any open session renders the scene (it cannot be deleted then).
    bool sceneInUse(const std::string& sceneId) const;
    // Wakes the scheduler after a change (resume, new camera, ...).
    void notify();

    size_t count() const;
    double photonsPerSecond() const; // all running sessions together
    ThreadPool& pool() { return pool_; }

    // Ends every stream with UNAVAILABLE, closes all sessions and stops the threads.
    void shutdown();

private:
    void schedulerLoop();
    void tickerLoop();
    std::shared_ptr<Session> nextRunnable();

    const ServerOptions& options_;
    Metrics& metrics_;
    ThreadPool pool_;
    mutable std::mutex mutex_;
    std::condition_variable wake_;
    std::map<std::string, std::shared_ptr<Session>> sessions_;
    uint64_t nextId_ = 1;
    bool stopping_ = false;
    std::thread scheduler_, ticker_;
};

} // namespace ls::server
