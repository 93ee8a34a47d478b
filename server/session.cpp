// Server sessions: changes between passes, progress, watchers and the event cache; see session.h.
#include "server/session.h"

#include "server/api_error.h"
#include "server/convert.h"
#include "session/memory_estimate.h"

#include <spdlog/spdlog.h>

namespace ls::server {

namespace {

int64_t nowTicks() {
    return std::chrono::steady_clock::now().time_since_epoch().count();
}

double secondsSince(int64_t ticks) {
    return double(nowTicks() - ticks) * std::chrono::steady_clock::period::num /
           std::chrono::steady_clock::period::den;
}

constexpr size_t kRatePasses = 8; // photons/s is measured over this many recent passes

void setDefinition(pb::ToolInfo& t, const pb::ProbeDefinition& d) {
    *t.mutable_probe() = d;
}
void setDefinition(pb::ToolInfo& t, const pb::VolumeDefinition& d) {
    *t.mutable_volume() = d;
}
void setDefinition(pb::ToolInfo& t, const pb::EmitterDefinition& d) {
    *t.mutable_emitter() = d;
}

} // namespace

Session::Session(std::string id, std::string sceneId, const Scene& scene,
                 const RenderSettings& engine, pb::RenderSettings settings,
                 std::optional<Camera> camera, bool paused, ThreadPool& pool, WorkerPool& encoders,
                 const Limits& limits)
    : id_(std::move(id)), sceneId_(std::move(sceneId)), pool_(pool), encoders_(encoders),
      limits_(limits), live_(std::make_unique<LiveSession>(scene, engine, camera, pool)),
      settings_(std::move(settings)),
      state_(paused ? pb::SESSION_STATE_PAUSED : pb::SESSION_STATE_RUNNING),
      resetTime_(std::chrono::steady_clock::now()), sceneChangedTicks_(nowTicks()),
      lastActivity_(nowTicks()) {}

Session::~Session() {
    close();
}

void Session::touch() {
    lastActivity_ = nowTicks();
}

double Session::idleSeconds() const {
    return watcherCount() > 0 ? 0 : secondsSince(lastActivity_.load());
}

double Session::secondsSinceSceneChange() const {
    return secondsSince(sceneChangedTicks_.load());
}

void Session::setCamera(const Camera& camera) {
    std::lock_guard lock(mutex_);
    pendingCamera_ = camera;
    changesPending_ = true;
    cameraPending_ = true; // a gather of the old view in progress stops
}

void Session::setSettings(const RenderSettings& engine, pb::RenderSettings settings) {
    std::lock_guard lock(mutex_);
    checkSessionMemory(live_->estimatedBytes(engine), limits_.maxSessionMemoryBytes, "settings");
    RenderSettings onDevices = engine;
    onDevices.devices = live_->settings().devices; // the server's choice, not the client's
    pendingSettings_.emplace(onDevices, std::move(settings));
    changesPending_ = true;
    if (state_ == pb::SESSION_STATE_FINISHED) {
        state_ = pb::SESSION_STATE_RUNNING; // a new max_iterations may allow more passes
    }
}

void Session::edit(SceneEdits edits, const pb::EditSceneRequest& request) {
    std::lock_guard lock(mutex_);
    SceneEdits all = pendingEdits_.value_or(SceneEdits{});
    all.transforms.insert(all.transforms.end(), edits.transforms.begin(), edits.transforms.end());
    all.materials.insert(all.materials.end(), edits.materials.begin(), edits.materials.end());
    all.lights.insert(all.lights.end(), edits.lights.begin(), edits.lights.end());
    editedScene(live_->scene(), all); // validates every field before anything is queued
    pendingEdits_ = std::move(all);
    changesPending_ = true;
    editLog_.push_back(request);
    editLog_.back().clear_session_id();
    if (state_ == pb::SESSION_STATE_FINISHED) {
        state_ = pb::SESSION_STATE_RUNNING;
    }
}

void Session::pause() {
    pb::SessionState running = pb::SESSION_STATE_RUNNING;
    state_.compare_exchange_strong(running, pb::SESSION_STATE_PAUSED);
}

void Session::resume() {
    pb::SessionState paused = pb::SESSION_STATE_PAUSED;
    state_.compare_exchange_strong(paused, pb::SESSION_STATE_RUNNING);
}

void Session::close(bool shuttingDown) {
    if (state_.exchange(pb::SESSION_STATE_CLOSED) == pb::SESSION_STATE_CLOSED) {
        return;
    }
    forEachWatcher([&](SessionWatcher* w) { w->sessionClosed(shuttingDown); });
}

uint32_t Session::addTool(const std::function<ToolDefinition(const LiveSession&)>& convert,
                          const ToolDefinitionProto& definition) {
    uint32_t id = 0;
    {
        std::lock_guard lock(mutex_);
        if (toolKinds_.load()->size() >= limits_.maxToolsPerSession) {
            throw limitExceeded("--max-tools", limits_.maxToolsPerSession,
                                "the session's number of probes, volumes and emitters");
        }
        id = live_->addTool(convert(*live_));
        toolLog_[id] = definition;
        toolsChanged();
    }
    wakeWatchers();
    return id;
}

void Session::updateTool(uint32_t id,
                         const std::function<ToolDefinition(const LiveSession&)>& convert,
                         const ToolDefinitionProto& definition) {
    {
        std::lock_guard lock(mutex_);
        const auto tools = toolKinds_.load();
        if (const auto it = tools->find(id);
            it == tools->end() || size_t(it->second) != definition.index()) {
            throw notFound(std::string(toolKindName(ToolKind(definition.index()))) + " " +
                           std::to_string(id) + " in session " + id_);
        }
        live_->updateTool(id, convert(*live_));
        toolLog_[id] = definition;
        toolsChanged();
    }
    wakeWatchers();
}

void Session::removeTool(uint32_t id) {
    {
        std::lock_guard lock(mutex_);
        if (!live_->removeTool(id)) {
            throw notFound("tool " + std::to_string(id) + " in session " + id_);
        }
        toolLog_.erase(id);
        toolsChanged();
    }
    wakeWatchers();
}

void Session::toolsChanged() {
    toolKinds_ = std::make_shared<const ToolKinds>(live_->tools());
    ++toolsVersion_;
    ++version_;
}

void Session::continueToolIdsFrom(uint32_t next) {
    std::lock_guard lock(mutex_);
    live_->continueToolIdsFrom(next);
}

SessionRecord Session::record() const {
    SessionRecord r;
    r.id = id_;
    r.sceneId = sceneId_;
    r.paused = state_ == pb::SESSION_STATE_PAUSED;
    std::lock_guard lock(mutex_);
    r.settings = pendingSettings_ ? pendingSettings_->second : settings_;
    toProto(pendingCamera_.value_or(live_->camera()), r.camera);
    r.edits = editLog_;
    r.tools = toolLog_;
    r.nextToolId = live_->nextToolId();
    return r;
}

pb::SessionInfo Session::info() const {
    pb::SessionInfo out;
    out.set_session_id(id_);
    out.set_scene_id(sceneId_);
    out.set_state(state_);
    out.set_watchers(uint32_t(watcherCount()));
    out.set_scene_version(sceneVersion_);
    const SessionProgress p = progress();
    toProto(p, sceneVersion_, *out.mutable_progress());
    std::lock_guard lock(mutex_);
    out.set_tools_version(toolsVersion_); // the list below is of this version
    *out.mutable_settings() = settings_;
    toProto(live_->camera(), *out.mutable_camera());
    for (const auto& [toolId, kind] : live_->tools()) {
        pb::ToolInfo* t = out.add_tools();
        t->set_tool_id(toolId);
        t->set_kind(toProto(kind));
        if (const auto it = toolLog_.find(toolId); it != toolLog_.end()) {
            std::visit([&](const auto& definition) { setDefinition(*t, definition); }, it->second);
        }
    }
    return out;
}

SessionProgress Session::progress() const {
    std::lock_guard lock(mutex_);
    SessionProgress p;
    p.iteration = live_->pass();
    p.photons = live_->photons();
    p.radius = live_->renderer().currentRadius();
    p.elapsedSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - resetTime_).count();
    uint64_t photons = 0;
    double seconds = 0;
    for (const auto& [n, s] : recentPasses_) {
        photons += n, seconds += s;
    }
    p.photonsPerSecond = seconds > 0 ? double(photons) / seconds : 0;
    return p;
}

bool Session::runnable() const {
    const pb::SessionState state = state_;
    return state != pb::SESSION_STATE_CLOSED &&
           (state == pb::SESSION_STATE_RUNNING || changesPending_.load());
}

void Session::settled() {
    changesPending_ = pendingCamera_ || pendingSettings_ || pendingEdits_;
}

void Session::applyPending(std::unique_lock<std::mutex>& lock) {
    if (pendingSettings_ || pendingEdits_) {
        const auto settings = pendingSettings_;
        const auto edits = pendingEdits_;
        pendingSettings_.reset();
        pendingEdits_.reset();
        const RenderSettings engine = settings ? settings->first : live_->settings();
        Scene scene = edits ? editedScene(live_->scene(), *edits) : live_->scene();
        const Camera camera = pendingCamera_.value_or(live_->camera());
        lock.unlock(); // the accelerator builds while readers go on with the old state
        auto pipeline = LiveSession::buildPipeline(std::move(scene), engine, camera, pool_);
        lock.lock();
        live_->setCamera(camera, LiveSession::FirstLook::None);
        live_->replace(std::move(pipeline), engine);
        if (settings) {
            settings_ = settings->second;
        }
        pendingCamera_.reset();
        cameraPending_ = false;
        recentPasses_.clear();
        resetTime_ = std::chrono::steady_clock::now();
        sceneChanged(edits ? pb::SCENE_CHANGE_REASON_EDIT : pb::SCENE_CHANGE_REASON_SETTINGS);
        ++version_;
    }
    if (pendingCamera_) {
        cameraPending_ = false;
        live_->setCamera(*pendingCamera_, firstLook());
        pendingCamera_.reset();
        sceneChanged(pb::SCENE_CHANGE_REASON_CAMERA);
        ++version_;
    }
    settled();
}

LiveSession::FirstLook Session::firstLook() const {
    // A view that renders on gets a cheap first frame, its passes follow at once; one that has
    // stopped (paused meanwhile, or finished) gets its exact first iteration.
    return state_ == pb::SESSION_STATE_RUNNING ? LiveSession::FirstLook::Preview
                                               : LiveSession::FirstLook::Full;
}

void Session::sceneChanged(pb::SceneChangeReason reason) {
    sceneChangeReason_ = reason;
    sceneChangedTicks_ = nowTicks();
    ++sceneVersion_;
}

SceneChange Session::sceneChange() const {
    std::lock_guard lock(mutex_);
    return {sceneVersion_.load(), sceneChangeReason_};
}

void Session::step() {
    const auto start = std::chrono::steady_clock::now();
    std::unique_lock lock(mutex_);
    uint64_t before = version_;
    applyPending(lock);
    if (version_ != before) { // a new view or scene: watchers hear of it before the next pass ends
        before = version_;
        lock.unlock();
        wakeWatchers();
        lock.lock();
    }
    if (state_ == pb::SESSION_STATE_RUNNING) {
        lock.unlock();
        live_->trace(&cameraPending_); // touches nothing readers see
        lock.lock();
        // A camera that arrived during the trace: the pass gives the new view its first look and
        // feeds the tools. Rendering on, the view's first iteration is the next pass (gathering
        // this one in full first would hold the preview back by a whole gather).
        const bool viewChanged = pendingCamera_.has_value();
        if (viewChanged) {
            cameraPending_ = false;
            live_->setCamera(*pendingCamera_, firstLook());
            pendingCamera_.reset();
            sceneChanged(pb::SCENE_CHANGE_REASON_CAMERA);
            settled();
        }
        const IterationStats stats = live_->consume(!viewChanged);
        recentPasses_.emplace_back(stats.photons, stats.traceSeconds + stats.gatherSeconds);
        if (recentPasses_.size() > kRatePasses) {
            recentPasses_.pop_front();
        }
        ++version_;
        const uint32_t max = settings_.max_iterations();
        if (max > 0 && live_->pass() >= max) {
            pb::SessionState running = pb::SESSION_STATE_RUNNING;
            state_.compare_exchange_strong(running, pb::SESSION_STATE_FINISHED);
        }
    }
    if (state_ != pb::SESSION_STATE_RUNNING && live_->renderer().showsPreview()) {
        // Paused or finished just after a camera change gave a preview: no pass follows to
        // replace it, so the view gets its exact first iteration now.
        live_->setCamera(live_->camera(), LiveSession::FirstLook::Full);
        ++version_;
    }
    const bool changed = version_ != before;
    lock.unlock();
    computeSeconds_.fetch_add(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    if (changed) {
        wakeWatchers();
    }
}

void Session::addWatcher(SessionWatcher* watcher) {
    std::lock_guard lock(watchersMutex_);
    watchers_.insert(watcher);
}

void Session::removeWatcher(SessionWatcher* watcher) {
    std::lock_guard lock(watchersMutex_);
    watchers_.erase(watcher);
    touch();
}

size_t Session::watcherCount() const {
    std::lock_guard lock(watchersMutex_);
    return watchers_.size();
}

void Session::forEachWatcher(const std::function<void(SessionWatcher*)>& f) {
    std::vector<SessionWatcher*> held;
    {
        std::lock_guard lock(watchersMutex_);
        for (SessionWatcher* w : watchers_) {
            w->addRef();
            held.push_back(w);
        }
    }
    for (SessionWatcher* w : held) {
        f(w);
        w->release();
    }
}

void Session::wakeWatchers() {
    if (wakeQueued_.exchange(true)) {
        return; // the queued wake has not run yet: it will see this state
    }
    const auto wakeAll = [](Session& s) {
        s.wakeQueued_ = false;
        s.forEachWatcher([](SessionWatcher* w) { w->wake(); });
    };
    if (!encoders_.post([self = shared_from_this(), wakeAll] { wakeAll(*self); })) {
        wakeAll(*this); // the encoders are stopping or flooded: wake them here
    }
}

void Session::wakeOnEncoders(SessionWatcher* watcher) {
    watcher->addRef();
    const auto wake = [watcher] {
        watcher->wake();
        watcher->release();
    };
    if (!encoders_.post(wake)) {
        wake(); // the encoders are stopping or flooded: wake it here
    }
}

std::shared_ptr<const pb::Event> Session::cachedEvent(const std::string& key,
                                                      const std::function<pb::Event()>& build,
                                                      std::optional<uint64_t> step) const {
    const uint64_t v = version_;
    const uint64_t tag = step.value_or(v);
    std::promise<std::shared_ptr<const pb::Event>> built;
    {
        std::unique_lock lock(cacheMutex_);
        if (const auto it = cache_.find(key); it != cache_.end() && it->second.tag == tag) {
            const auto event = it->second.event; // built, or being built by another watcher
            lock.unlock();
            return event.get();
        }
        // Only the current state's events are worth keeping: an older one is never asked for
        // again. Stepped events stay until a later step of their key, or until room is needed.
        const bool full = cache_.size() >= kMaxCachedEvents || cacheBytes_ >= kMaxCachedBytes;
        std::erase_if(cache_, [&](const auto& entry) {
            const CachedEvent& e = entry.second;
            const bool stale = e.stepped ? (entry.first == key && e.tag < tag) ||
                                               (full && e.bytes > 0 && e.version < v)
                                         : e.version < v;
            if (stale) {
                cacheBytes_ -= e.bytes;
            }
            return stale;
        });
        if (cache_.contains(key) || cache_.size() >= kMaxCachedEvents ||
            cacheBytes_ >= kMaxCachedBytes) {
            lock.unlock(); // kept for a newer state meanwhile, or the cache is full
            return std::make_shared<const pb::Event>(build());
        }
        cache_.emplace(key, CachedEvent{tag, step.has_value(), v, built.get_future().share(), 0});
    }
    // This key's entry of this tag is this call's until it is filled in (bytes > 0) or evicted;
    // with cacheMutex_ held.
    const auto ours = [&] {
        const auto it = cache_.find(key);
        return it != cache_.end() && it->second.tag == tag && it->second.bytes == 0 ? it
                                                                                    : cache_.end();
    };
    try {
        auto event = std::make_shared<const pb::Event>(build());
        built.set_value(event);
        const size_t bytes = std::max<size_t>(event->ByteSizeLong(), 1);
        std::lock_guard lock(cacheMutex_);
        if (const auto it = ours(); it != cache_.end()) {
            if (cacheBytes_ + bytes > kMaxCachedBytes) {
                cache_.erase(it); // too large to keep: the watchers waiting for it have it
            } else {
                it->second.bytes = bytes;
                cacheBytes_ += bytes;
            }
        }
        return event;
    } catch (...) {
        built.set_exception(std::current_exception()); // the waiting watchers fail as this one
        std::lock_guard lock(cacheMutex_);
        if (const auto it = ours(); it != cache_.end()) {
            cache_.erase(it); // the next watcher tries again
        }
        throw;
    }
}

} // namespace ls::server
