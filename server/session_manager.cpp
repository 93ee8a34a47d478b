// Sessions, the fair-share scheduler and the ticker; see session_manager.h.
#include "server/session_manager.h"

#include "core/thread_name.h"
#include "server/api_error.h"

#include <algorithm>
#include <cstdlib>
#include <random>
#include <spdlog/spdlog.h>

namespace ls::server {

namespace {

constexpr auto kTick = std::chrono::milliseconds(25);
constexpr unsigned kEncoderThreads = 2;
constexpr size_t kMaxQueuedWakes = 4096; // one per session at most, so never reached in practice

std::string newSessionId(uint64_t n) {
    std::random_device random;
    char id[40];
    std::snprintf(id, sizeof id, "s%llu-%08x", static_cast<unsigned long long>(n), random());
    return id;
}

} // namespace

SessionManager::SessionManager(const ServerOptions& options, Metrics& metrics)
    : options_(options), devices_(parseDeviceSpec(options.devices)), metrics_(metrics),
      records_(std::filesystem::path(options.dataDir) / "sessions"), pool_(options.threads),
      encoders_("ls-encode", kEncoderThreads, kMaxQueuedWakes) {
    std::filesystem::create_directories(records_);
    scheduler_ = std::thread([this] {
        nameThisThread("ls-scheduler"); // runs the passes, with the pool's workers
        schedulerLoop();
    });
    ticker_ = std::thread([this] {
        nameThisThread("ls-ticker");
        tickerLoop();
    });
}

SessionManager::~SessionManager() {
    shutdown();
}

SessionManager::Reservation::Reservation(SessionManager* manager, std::string sceneId)
    : manager_(manager), sceneId_(std::move(sceneId)) {}

SessionManager::Reservation::Reservation(Reservation&& other) noexcept
    : manager_(std::exchange(other.manager_, nullptr)), sceneId_(std::move(other.sceneId_)) {}

SessionManager::Reservation::~Reservation() {
    if (manager_) {
        std::lock_guard lock(manager_->mutex_);
        manager_->reserved_.erase(manager_->reserved_.find(sceneId_));
    }
}

SessionManager::Reservation SessionManager::reserve(const std::string& sceneId) {
    std::lock_guard lock(mutex_);
    if (sessions_.size() + reserved_.size() >= options_.limits.maxSessions) {
        throw limitExceeded("--max-sessions", options_.limits.maxSessions,
                            "the number of open sessions");
    }
    reserved_.insert(sceneId);
    return {this, sceneId};
}

std::shared_ptr<Session> SessionManager::create(Reservation place, const Scene& scene,
                                                const RenderSettings& engine,
                                                pb::RenderSettings settings,
                                                std::optional<Camera> camera, bool paused,
                                                const std::string& restoredId) {
    std::string id = restoredId;
    {
        std::lock_guard lock(mutex_);
        if (id.empty()) {
            id = newSessionId(nextId_++);
        } else { // "s<n>-...": later ids start past n
            nextId_ = std::max<uint64_t>(nextId_, std::strtoull(id.c_str() + 1, nullptr, 10) + 1);
        }
    }
    // The accelerator builds here, outside the lock, on the caller's thread.
    RenderSettings onDevices = engine;
    onDevices.devices = devices_;
    auto session =
        std::make_shared<Session>(id, place.sceneId(), scene, onDevices, std::move(settings),
                                  camera, paused, pool_, encoders_, options_.limits);
    {
        std::lock_guard lock(mutex_);
        if (stopping_) {
            throw ApiError(ApiCode::Unavailable, "the server is shutting down");
        }
        // The newcomer starts level with the others, so it neither starves them nor waits.
        double least = -1;
        for (const auto& [other, s] : sessions_) {
            least = least < 0 ? s->computeSeconds() : std::min(least, s->computeSeconds());
        }
        session->creditComputeSeconds(std::max(0.0, least));
        sessions_.emplace(id, session);
        reserved_.erase(reserved_.find(place.sceneId())); // the session holds the place now
        place.manager_ = nullptr;
    }
    spdlog::info("session {} opened on scene {}", id, session->sceneId());
    notify();
    return session;
}

std::shared_ptr<Session> SessionManager::get(const std::string& id) const {
    std::lock_guard lock(mutex_);
    const auto it = sessions_.find(id);
    if (it == sessions_.end()) {
        throw notFound("session '" + id + "'");
    }
    it->second->touch();
    return it->second;
}

std::vector<std::shared_ptr<Session>> SessionManager::list() const {
    std::lock_guard lock(mutex_);
    std::vector<std::shared_ptr<Session>> out;
    for (const auto& [id, s] : sessions_) {
        out.push_back(s);
    }
    return out;
}

void SessionManager::close(const std::string& id) {
    std::shared_ptr<Session> session;
    {
        std::lock_guard lock(mutex_);
        const auto it = sessions_.find(id);
        if (it == sessions_.end()) {
            throw notFound("session '" + id + "'");
        }
        session = it->second;
        sessions_.erase(it);
    }
    closed(*session);
    spdlog::info("session {} closed", id);
}

void SessionManager::removeScene(const std::string& sceneId, const std::function<void()>& remove) {
    std::lock_guard lock(mutex_);
    const bool inUse = reserved_.count(sceneId) > 0 ||
                       std::any_of(sessions_.begin(), sessions_.end(),
                                   [&](const auto& s) { return s.second->sceneId() == sceneId; });
    if (inUse) {
        throw ApiError(ApiCode::FailedPrecondition,
                       "scene '" + sceneId + "' is rendered by an open session; close it first");
    }
    remove();
}

void SessionManager::closed(Session& session) {
    session.close();
    std::lock_guard lock(recordsMutex_);
    std::error_code ignored;
    std::filesystem::remove(sessionRecordPath(records_, session.id()), ignored);
}

void SessionManager::save(const Session& session) {
    // Called on request threads (a camera drag is many calls): mark only, the ticker writes.
    std::lock_guard lock(unsavedMutex_);
    unsaved_.insert(session.id());
}

void SessionManager::saveRecords() {
    std::set<std::string> ids;
    {
        std::lock_guard lock(unsavedMutex_);
        ids.swap(unsaved_);
    }
    for (const std::string& id : ids) {
        std::shared_ptr<Session> session;
        {
            std::lock_guard lock(mutex_);
            const auto it = sessions_.find(id);
            if (it == sessions_.end()) {
                continue;
            }
            session = it->second;
        }
        const SessionRecord record = session->record(); // its lock, not held during the write
        std::lock_guard lock(recordsMutex_);
        if (session->closed()) {
            continue; // closed meanwhile: its record is gone and stays gone
        }
        try {
            writeSessionRecord(records_, record);
        } catch (const std::exception& e) {
            spdlog::warn("session {}: cannot save its record, it will not survive a restart: {}",
                         id, e.what());
        }
    }
}

void SessionManager::notify() {
    wake_.notify_all();
}

size_t SessionManager::count() const {
    std::lock_guard lock(mutex_);
    return sessions_.size();
}

double SessionManager::photonsPerSecond() const {
    double total = 0;
    for (const auto& s : list()) {
        if (s->state() == pb::SESSION_STATE_RUNNING) {
            total += s->progress().photonsPerSecond;
        }
    }
    return total;
}

std::shared_ptr<Session> SessionManager::nextRunnable() {
    std::shared_ptr<Session> best;
    for (const auto& [id, s] : sessions_) {
        if (s->runnable() && (!best || s->computeSeconds() < best->computeSeconds())) {
            best = s;
        }
    }
    return best;
}

void SessionManager::schedulerLoop() {
    for (;;) {
        std::shared_ptr<Session> session;
        {
            std::unique_lock lock(mutex_);
            wake_.wait_for(lock, kTick * 4,
                           [&] { return stopping_ || (session = nextRunnable()); });
            if (stopping_) {
                return;
            }
        }
        if (!session) {
            continue;
        }
        try {
            const uint64_t before = session->progress().photons;
            session->step();
            const uint64_t after = session->progress().photons;
            metrics_.photons += after > before ? after - before : 0;
        } catch (const std::exception& e) {
            // A pass that fails (out of memory, an engine error) pauses its session and is
            // reported; the server and the other sessions go on.
            spdlog::error("session {}: pass failed, pausing it: {}", session->id(), e.what());
            session->pause();
        }
    }
}

void SessionManager::tickerLoop() {
    auto lastIdleCheck = std::chrono::steady_clock::now();
    for (;;) {
        {
            std::unique_lock lock(mutex_);
            if (wake_.wait_for(lock, kTick, [&] { return stopping_; })) {
                return;
            }
        }
        for (const auto& s : list()) {
            s->wakeWatchers();
        }
        const auto now = std::chrono::steady_clock::now();
        if (now - lastIdleCheck > std::chrono::seconds(1)) {
            lastIdleCheck = now;
            closeIdle();
            saveRecords();
        }
    }
}

void SessionManager::closeIdle() {
    std::vector<std::shared_ptr<Session>> idle;
    {
        // Under the lock that get() holds while it touches a session, so a call that arrives
        // now either finds the session closed or keeps it open.
        std::lock_guard lock(mutex_);
        for (auto it = sessions_.begin(); it != sessions_.end();) {
            if (it->second->idleSeconds() > options_.sessionIdleSeconds) {
                idle.push_back(it->second);
                it = sessions_.erase(it);
            } else {
                ++it;
            }
        }
    }
    for (const auto& s : idle) {
        spdlog::info("session {} idle for {:.0f} s: closing it", s->id(), s->idleSeconds());
        closed(*s);
    }
}

void SessionManager::shutdown() {
    {
        std::lock_guard lock(mutex_);
        if (stopping_ && !scheduler_.joinable()) {
            return;
        }
        stopping_ = true;
    }
    wake_.notify_all();
    if (scheduler_.joinable()) {
        scheduler_.join();
    }
    if (ticker_.joinable()) {
        ticker_.join();
    }
    saveRecords(); // the last changes, before the sessions close
    std::map<std::string, std::shared_ptr<Session>> sessions;
    {
        std::lock_guard lock(mutex_);
        sessions.swap(sessions_);
    }
    for (auto& [id, s] : sessions) {
        s->close(true);
    }
}

} // namespace ls::server
