// All sessions of the server and the scheduler that runs them: one thread drives the shared
// render threads, each time giving the next pass to the running session that has had the least
// compute time (fair share between sessions, whatever their pass sizes). A ticker wakes watchers
// whose rate limit held an event back, and closes sessions idle for --session-idle-timeout. Each
// session's record (session_record.h) is saved in DATA/sessions by the ticker within a second of a
// change (not on the caller's thread: a camera drag is many changes), and at shutdown; it is
// removed when the session closes, but not when the server stops.
#pragma once

#include "core/thread_pool.h"
#include "device/device_spec.h"
#include "server/metrics.h"
#include "server/options.h"
#include "server/session.h"

#include <condition_variable>
#include <filesystem>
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
    // Builds the session (the accelerator, on the caller's thread) in its reserved place, with a
    // new id or (a session restored after a restart) the given one.
    std::shared_ptr<Session> create(Reservation place, const Scene& scene,
                                    const RenderSettings& engine, pb::RenderSettings settings,
                                    std::optional<Camera> camera, bool paused,
                                    const std::string& id = {});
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
    // Marks the session's record for saving. A failure to write it is logged: the session goes
    // on, but would not survive a restart.
    void save(const Session& session);
    // Writes the records marked for saving (the ticker calls it every second).
    void saveRecords();
    // DATA/sessions: the records of the open sessions.
    const std::filesystem::path& recordsFolder() const { return records_; }

    size_t count() const;
    double photonsPerSecond() const; // all running sessions together
    ThreadPool& pool() { return pool_; }

    // Ends every stream with UNAVAILABLE, closes all sessions and stops the threads.
    void shutdown();

private:
    void schedulerLoop();
    void tickerLoop();
    void closeIdle();              // sessions idle for --session-idle-timeout
    void closed(Session& session); // closes it and removes its record
    std::shared_ptr<Session> nextRunnable();

    const ServerOptions& options_;
    const DeviceSpec devices_; // --devices, parsed once (validated when the options were read)
    Metrics& metrics_;
    const std::filesystem::path records_;
    std::mutex recordsMutex_;       // one record written at a time; none after its session closed
    std::mutex unsavedMutex_;       // guards unsaved_ only: save() never waits for a write
    std::set<std::string> unsaved_; // ids of sessions changed since their record was written
    ThreadPool pool_;
    WorkerPool encoders_; // before sessions_: queued wakes may hold the last reference to one
    mutable std::mutex mutex_;
    std::condition_variable wake_;
    std::map<std::string, std::shared_ptr<Session>> sessions_;
    std::multiset<std::string> reserved_; // scene ids of the sessions being created
    uint64_t nextId_ = 1;
    bool stopping_ = false;
    std::thread scheduler_, ticker_;
};

} // namespace ls::server
