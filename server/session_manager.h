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
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <thread>

namespace ls::server {

class SessionManager {
public:
    SessionManager(const ServerOptions& options, Metrics& metrics);
    ~SessionManager(); // stops (see shutdown)

    // A place for a session being created: it counts towards --max-sessions and keeps its scene in
    // use (removeScene refuses it) from reserve() until create() or until it is dropped.
    class Reservation {
    public:
        Reservation(Reservation&& other) noexcept;
        Reservation& operator=(Reservation&&) = delete;
        ~Reservation();
        const std::string& sceneId() const { return sceneId_; }

    private:
        friend class SessionManager;
        Reservation(SessionManager* manager, std::string sceneId);
        SessionManager* manager_;
        std::string sceneId_;
    };
    // Throws RESOURCE_EXHAUSTED at --max-sessions (open and reserved sessions together).
    Reservation reserve(const std::string& sceneId);
    // Builds the session (the accelerator, on the caller's thread) in its reserved place.
    std::shared_ptr<Session> create(Reservation place, const Scene& scene,
                                    const RenderSettings& engine, pb::RenderSettings settings,
                                    std::optional<Camera> camera, bool paused);
    // reserve() and create() in one, for a scene that cannot go meanwhile (the --demo session).
    std::shared_ptr<Session> create(const std::string& sceneId, const Scene& scene,
                                    const RenderSettings& engine, pb::RenderSettings settings,
                                    std::optional<Camera> camera, bool paused) {
        return create(reserve(sceneId), scene, engine, std::move(settings), camera, paused);
    }
    // Throws NOT_FOUND for an unknown or closed session.
    std::shared_ptr<Session> get(const std::string& id) const;
    std::vector<std::shared_ptr<Session>> list() const;
    void close(const std::string& id);
    // Calls `remove` unless an open or reserved session renders the scene (FAILED_PRECONDITION),
    // atomically with reserve(): no session can start on a scene while it is being removed.
    void removeScene(const std::string& sceneId, const std::function<void()>& remove);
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
    void closeIdle(); // sessions idle for --session-idle-timeout
    std::shared_ptr<Session> nextRunnable();

    const ServerOptions& options_;
    Metrics& metrics_;
    ThreadPool pool_;
    mutable std::mutex mutex_;
    std::condition_variable wake_;
    std::map<std::string, std::shared_ptr<Session>> sessions_;
    std::multiset<std::string> reserved_; // scene ids of the sessions being created
    uint64_t nextId_ = 1;
    bool stopping_ = false;
    std::thread scheduler_, ticker_;
};

} // namespace ls::server
