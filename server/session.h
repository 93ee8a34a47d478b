// A server session: a LiveSession with its state (running, paused, finished, closed), the
// changes clients ask for (applied by the scheduler between passes, so the render threads are
// only ever driven from the scheduler), progress figures, the watchers to wake after each pass and
// a cache of encoded events shared by all watchers (a hundred reviewers cost one PNG encode).
//
// Locking: `mutex_` guards the LiveSession and the pending changes. The scheduler holds it while a
// pass is added to the image and the tools, not while it is traced and the image's estimates of
// it are gathered (LiveSession::trace), so readers wait at most for the tools' share of a pass.
// A camera change stops a gather in progress and shows a preview at once (LiveSession::FirstLook).
// Whether a pass is due is read without it (atomics), so the scheduler never waits for a reader to
// pick a session. Watchers are woken on the event encoders (worker_pool.h), never on the
// scheduler's thread.
#pragma once

#include "lightscope/v1/sessions.pb.h"
#include "server/options.h"
#include "server/session_record.h"
#include "server/worker_pool.h"
#include "session/live_session.h"

#include <atomic>
#include <chrono>
#include <deque>
#include <functional>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>

namespace ls::server {

namespace pb = ::lightscope::v1;

// Something that waits for a session's next state: a Watch stream. Reference-counted so that the
// session can wake it while the stream may be ending on another thread.
class SessionWatcher {
public:
    virtual ~SessionWatcher() = default;
    virtual void wake() = 0;
    // The session closed (shuttingDown: because the server is stopping).
    virtual void sessionClosed(bool shuttingDown) = 0;
    void addRef() { ++refs_; }
    void release() {
        if (--refs_ == 0) {
            delete this;
        }
    }

private:
    std::atomic<int> refs_{1};
};

// The scene version and why it last changed, read together.
struct SceneChange {
    uint64_t version = 0;
    pb::SceneChangeReason reason = pb::SCENE_CHANGE_REASON_UNSPECIFIED;
};

struct SessionProgress {
    uint64_t iteration = 0;
    uint64_t photons = 0;
    double photonsPerSecond = 0;
    float radius = 0;
    double elapsedSeconds = 0;
};

class Session : public std::enable_shared_from_this<Session> {
public:
    // `settings` must be validated (convert.h). Builds the pipeline (the accelerator) at once.
    // Always owned by a shared_ptr (wakes hold one until they have run).
    Session(std::string id, std::string sceneId, const Scene& scene, const RenderSettings& engine,
            pb::RenderSettings settings, std::optional<Camera> camera, bool paused,
            ThreadPool& pool, WorkerPool& encoders, const Limits& limits);
    ~Session();

    const std::string& id() const { return id_; }
    const std::string& sceneId() const { return sceneId_; }

    // Client requests (any thread). Camera, settings and edits take effect before the next pass.
    void setCamera(const Camera& camera);
    void setSettings(const RenderSettings& engine, pb::RenderSettings settings);
    // Validated now (throws std::invalid_argument), applied later; `request` is what the record
    // keeps of it.
    void edit(SceneEdits edits, const pb::EditSceneRequest& request);
    void pause();
    void resume();
    void close(bool shuttingDown = false);
    // Adds what `convert` makes of `definition` as a new tool; returns its id.
    uint32_t addTool(const std::function<ToolDefinition(const LiveSession&)>& convert,
                     const ToolDefinitionProto& definition);
    // Replaces tool `id`'s definition with what `convert` makes of `definition`, keeping the id;
    // NOT_FOUND when the session has no tool `id` of that kind.
    void updateTool(uint32_t id, const std::function<ToolDefinition(const LiveSession&)>& convert,
                    const ToolDefinitionProto& definition);
    void removeTool(uint32_t id);            // NOT_FOUND for an unknown tool
    void continueToolIdsFrom(uint32_t next); // a restored session: ids as before the restart
    // What survives a restart: the settings and camera asked for last, edits, tools, paused.
    SessionRecord record() const;

    // The session's tools and their kinds, without taking the session's lock (watchers ask on
    // every wake, and the lock is held through each gather).
    using ToolKinds = std::map<uint32_t, ToolKind>;
    std::shared_ptr<const ToolKinds> toolKinds() const { return toolKinds_.load(); }
    // Increases with every tool added, updated or removed (ToolsChanged events).
    uint64_t toolsVersion() const { return toolsVersion_.load(); }

    // Reads the live state under the session's lock.
    template <class F> auto read(F&& f) const {
        std::lock_guard lock(mutex_);
        return f(*live_);
    }
    pb::SessionInfo info() const;
    SessionProgress progress() const;
    pb::SessionState state() const { return state_.load(); }
    uint64_t version() const { return version_.load(); } // increases with every new state
    uint64_t sceneVersion() const { return sceneVersion_.load(); }
    double secondsSinceSceneChange() const; // the view's age: camera, scene or settings
    SceneChange sceneChange() const;
    bool closed() const { return state() == pb::SESSION_STATE_CLOSED; }

    // The scheduler: whether a pass is due, and running one (changes, trace, consume, wake).
    bool runnable() const;
    void step();
    double computeSeconds() const { return computeSeconds_.load(); }
    void creditComputeSeconds(double s) { computeSeconds_ = s; }

    // Watchers.
    void addWatcher(SessionWatcher* watcher);
    void removeWatcher(SessionWatcher* watcher);
    size_t watcherCount() const;
    // Queues one wake of every watcher on the encoders (one queued wake covers later calls).
    void wakeWatchers();
    // Queues a wake of this watcher on the encoders (holding a reference to it until it ran).
    void wakeOnEncoders(SessionWatcher* watcher);
    // Seconds since the last call or watcher activity.
    double idleSeconds() const;
    void touch();

    // An event for `key` (event_cache_key.h) at the current version, built once per version for
    // all watchers while the cache has room: a watcher that asks while another builds it waits
    // for that one's event instead of building its own. With a `step` (frame_taper.h), the event
    // serves every watcher that asks with that step, over versions, until a later step's event
    // replaces it; keys with steps must not be asked for without.
    std::shared_ptr<const pb::Event> cachedEvent(const std::string& key,
                                                 const std::function<pb::Event()>& build,
                                                 std::optional<uint64_t> step = std::nullopt) const;

private:
    void applyPending(std::unique_lock<std::mutex>& lock);
    void sceneChanged(pb::SceneChangeReason reason); // with mutex_ held
    void settled();                                  // with mutex_ held: changesPending_ again
    void toolsChanged();                      // with mutex_ held: a new tool snapshot and versions
    LiveSession::FirstLook firstLook() const; // what a camera change shows at once
    void forEachWatcher(const std::function<void(SessionWatcher*)>& f);

    const std::string id_, sceneId_;
    ThreadPool& pool_;
    WorkerPool& encoders_;
    const Limits& limits_;
    mutable std::mutex mutex_;
    std::unique_ptr<LiveSession> live_;
    pb::RenderSettings settings_;
    std::atomic<pb::SessionState> state_;
    std::optional<Camera> pendingCamera_;
    std::optional<std::pair<RenderSettings, pb::RenderSettings>> pendingSettings_;
    std::optional<SceneEdits> pendingEdits_;
    std::atomic<bool> changesPending_{false};   // any of the three above
    std::atomic<bool> cameraPending_{false};    // pendingCamera_ is set: the trace's gather stops
    std::vector<pb::EditSceneRequest> editLog_; // every edit, for the record
    std::map<uint32_t, ToolDefinitionProto> toolLog_; // every tool's definition, for the record
    std::atomic<std::shared_ptr<const ToolKinds>> toolKinds_{std::make_shared<const ToolKinds>()};
    std::atomic<bool> wakeQueued_{false};
    std::atomic<uint64_t> version_{1}, sceneVersion_{1}, toolsVersion_{1};
    pb::SceneChangeReason sceneChangeReason_ = pb::SCENE_CHANGE_REASON_UNSPECIFIED;
    std::deque<std::pair<uint64_t, double>> recentPasses_; // photons and seconds of recent passes
    std::chrono::steady_clock::time_point resetTime_;
    std::atomic<double> computeSeconds_{0};  // written by the scheduler, read by create() too
    std::atomic<int64_t> sceneChangedTicks_; // steady_clock ticks of the last sceneChanged()
    std::atomic<int64_t> lastActivity_;

    mutable std::mutex watchersMutex_;
    std::set<SessionWatcher*> watchers_;

    // The event cache holds events of the current version only, at most kMaxCachedEvents of them
    // and kMaxCachedBytes together; past that, events are built for each watcher.
    static constexpr size_t kMaxCachedEvents = 64;
    static constexpr size_t kMaxCachedBytes = 256u << 20;
    struct CachedEvent {
        uint64_t tag = 0;     // the step, or the version of an event without one
        bool stepped = false; // kept over versions
        uint64_t version = 0; // the session's version when it was built
        std::shared_future<std::shared_ptr<const pb::Event>> event;
        size_t bytes = 0; // 0 while it is being built
    };
    mutable std::mutex cacheMutex_;
    mutable std::map<std::string, CachedEvent> cache_;
    mutable size_t cacheBytes_ = 0;
};

} // namespace ls::server
