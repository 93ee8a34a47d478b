// Latest-wins event streams; see watch_reactor.h.
#include "server/watch_reactor.h"

#include "server/api_error.h"
#include "server/call_guard.h"
#include "server/convert.h"
#include "server/event_builder.h"
#include "server/event_cache_key.h"
#include "server/frame_taper.h"

#include <cmath>

namespace ls::server {

namespace {

constexpr double kProgressInterval = 0.1; // s: progress events at most 10 per second

void checkRate(float hz, const std::string& field) {
    if (!std::isfinite(hz) || hz < 0) {
        throw invalidArgument(field, "must be a finite number >= 0 (0 = the server limit)");
    }
}

bool wanted(const google::protobuf::RepeatedField<uint32_t>& ids, uint32_t id) {
    return ids.empty() || std::find(ids.begin(), ids.end(), id) != ids.end();
}

// Records `version` as the one sent; whether it is to be announced (not the stream's first).
bool recordSent(uint64_t& sent, uint64_t version) {
    const bool first = sent == 0;
    sent = version;
    return !first;
}

} // namespace

void validateWatchRequest(const pb::WatchRequest& r, const Limits&) {
    if (r.has_frames()) {
        validateFrameSubscription(r.frames());
    }
    if (r.has_probes()) {
        checkRate(r.probes().max_rate_hz(), "probes.max_rate_hz");
        if (r.probes().plot_subdivisions() > 6) {
            throw invalidArgument("probes.plot_subdivisions", "must be in [0, 6]");
        }
        if (!std::isfinite(r.probes().plot_scale()) || r.probes().plot_scale() < 0) {
            throw invalidArgument("probes.plot_scale", "must be a finite number >= 0");
        }
    }
    if (r.has_light_paths()) {
        checkRate(r.light_paths().max_rate_hz(), "light_paths.max_rate_hz");
        const auto& lp = r.light_paths();
        if (lp.has_epsilon() && !(lp.epsilon() >= 0 && lp.epsilon() < 1)) {
            throw invalidArgument("light_paths.epsilon", "must be in [0, 1)");
        }
        clusterByFromProto(lp.cluster_by(), "light_paths.cluster_by");
    }
    if (r.has_volumes()) {
        checkRate(r.volumes().max_rate_hz(), "volumes.max_rate_hz");
    }
    if (r.has_particles()) {
        checkRate(r.particles().max_rate_hz(), "particles.max_rate_hz");
    }
}

WatchReactor::WatchReactor(std::shared_ptr<Session> session, pb::WatchRequest request,
                           const Limits& limits, Metrics& metrics)
    : session_(std::move(session)), request_(std::move(request)), limits_(limits),
      metrics_(metrics), frameKey_(frameCacheKey(request_.frames())),
      probeKey_(probeCacheKey(request_.probes())),
      pathsKey_(lightPathCacheKey(request_.light_paths())),
      toolsVersionSent_(request_.tools_version()) {
    // Check and count in one step, so that parallel Watch calls cannot all pass the limit.
    int64_t open = metrics_.streamClients.load();
    do {
        if (open >= int64_t(limits_.maxWatchers)) {
            throw limitExceeded("--max-watchers", limits_.maxWatchers,
                                "the number of open Watch streams");
        }
    } while (!metrics_.streamClients.compare_exchange_weak(open, open + 1));
}

void WatchReactor::start() {
    session_->addWatcher(this);
    if (session_->closed()) {
        sessionClosed(false);
    }
    wake();
}

void WatchReactor::wake() {
    pending_ = true;
    schedule();
}

void WatchReactor::schedule() {
    // Whoever holds the mutex re-checks pending_ before it lets go, so a wake is never lost and
    // never waits for another stream's encoding.
    while (pending_.load()) {
        std::unique_lock lock(mutex_, std::try_to_lock);
        if (!lock) {
            return;
        }
        while (pending_.exchange(false)) {
            sendNext();
        }
    }
}

void WatchReactor::sessionClosed(bool shuttingDown) {
    {
        std::lock_guard lock(mutex_);
        if (!finishStatus_) {
            finishStatus_ =
                shuttingDown
                    ? grpc::Status(grpc::StatusCode::UNAVAILABLE, "the server is shutting down")
                    : grpc::Status::OK; // the session closed: the stream is complete
        }
    }
    wake();
}

void WatchReactor::OnWriteDone(bool ok) {
    writing_ = false;
    if (!ok) {
        std::lock_guard lock(mutex_);
        finishStatus_ = grpc::Status(grpc::StatusCode::CANCELLED, "the client went away");
    }
    // The next event may be a frame to encode: on the encoders, not on gRPC's callback thread,
    // which every other stream's and call's callbacks wait for.
    session_->wakeOnEncoders(this);
}

void WatchReactor::OnCancel() {
    {
        std::lock_guard lock(mutex_);
        finishStatus_ = grpc::Status(grpc::StatusCode::CANCELLED, "cancelled by the client");
    }
    wake();
}

void WatchReactor::OnDone() {
    // gRPC runs OnCancel and OnWriteDone before OnDone, maybe on other threads, ordered by its
    // own synchronisation, which ThreadSanitizer cannot see (Debian's gRPC is not instrumented);
    // taking the lock that their writes were made under shows it the order.
    { std::lock_guard lock(mutex_); }
    session_->removeWatcher(this);
    --metrics_.streamClients;
    release();
}

void WatchReactor::finish(grpc::Status status) {
    finished_ = true;
    Finish(std::move(status));
}

void WatchReactor::sendNext() {
    if (finished_ || writing_) {
        return;
    }
    if (finishStatus_) {
        finish(*finishStatus_);
        return;
    }
    try {
        inFlight_ = nextEvent();
    } catch (...) {
        finish(statusOf(std::current_exception()));
        return;
    }
    if (inFlight_) {
        writing_ = true;
        ++metrics_.eventsSent;
        metrics_.bytesSent += inFlight_->ByteSizeLong();
        StartWrite(inFlight_.get());
    }
}

std::vector<std::pair<std::string, double>> WatchReactor::channels() const {
    const auto interval = [&](float hz) {
        const float rate = hz > 0 ? std::min(hz, limits_.maxStreamRateHz) : limits_.maxStreamRateHz;
        return 1.0 / double(rate);
    };
    std::vector<std::pair<std::string, double>> out;
    if (request_.progress()) {
        out.emplace_back("progress", kProgressInterval);
    }
    if (request_.has_frames()) {
        out.emplace_back("frame", interval(request_.frames().max_rate_hz()));
    }
    for (const auto& [id, kind] : *session_->toolKinds()) {
        const std::string n = std::to_string(id);
        if (kind == ToolKind::Probe && request_.has_probes() &&
            wanted(request_.probes().tool_ids(), id)) {
            out.emplace_back("probe:" + n, interval(request_.probes().max_rate_hz()));
        }
        if (kind == ToolKind::Probe && request_.has_light_paths() &&
            wanted(request_.light_paths().tool_ids(), id)) {
            out.emplace_back("paths:" + n, interval(request_.light_paths().max_rate_hz()));
        }
        if (kind == ToolKind::Volume && request_.has_volumes() &&
            wanted(request_.volumes().tool_ids(), id)) {
            out.emplace_back("volume:" + n, interval(request_.volumes().max_rate_hz()));
        }
        if (kind == ToolKind::Emitter && request_.has_particles() &&
            wanted(request_.particles().tool_ids(), id)) {
            out.emplace_back("particles:" + n, interval(request_.particles().max_rate_hz()));
        }
    }
    return out;
}

pb::Event WatchReactor::build(const std::string& key) const {
    pb::Event event;
    const auto colon = key.find(':');
    const std::string kind = key.substr(0, colon);
    const uint32_t id =
        colon == std::string::npos ? 0 : uint32_t(std::stoul(key.substr(colon + 1)));
    if (kind == "progress") {
        toProto(session_->progress(), session_->sceneVersion(), *event.mutable_progress());
        return event;
    }
    if (kind == "frame") {
        // The scene version changes under the session's lock, so reading it there tags the image
        // with the view it shows.
        uint64_t sceneVersion = 0;
        FrameSource source = session_->read([&](const LiveSession& live) {
            sceneVersion = session_->sceneVersion();
            return frameSource(live, request_.frames());
        });
        *event.mutable_frame() = buildFrame(std::move(source), request_.frames());
        event.mutable_frame()->set_scene_version(sceneVersion);
        return event;
    }
    // Tools' events as frames: their state is copied under the session's lock, encoded off it.
    // A tool removed meanwhile gives an empty event.
    const auto copied = [&](auto source) {
        return session_->read([&](const LiveSession& live) { return source(live, id); });
    };
    if (kind == "probe" || kind == "paths") {
        if (const auto source = copied(probeSource)) {
            if (kind == "probe") {
                *event.mutable_probe() =
                    buildProbeUpdate(*source, request_.probes(), Precision::Stream);
            } else {
                const auto& lp = request_.light_paths();
                *event.mutable_light_paths() = buildLightPaths(
                    *source, lp.has_epsilon() ? std::optional(lp.epsilon()) : std::nullopt,
                    clusterByFromProto(lp.cluster_by(), "light_paths.cluster_by"));
            }
        }
    } else if (kind == "volume") {
        const auto source = copied([](const LiveSession& live, uint32_t tool) {
            return volumeSource(live, tool, Precision::Stream);
        });
        if (source) {
            *event.mutable_volume() = buildVolumeUpdate(*source, Precision::Stream);
        }
    } else if (kind == "particles") {
        if (const auto source = copied(particleSource)) {
            *event.mutable_particles() = buildParticleStates(*source);
        }
    }
    return event;
}

std::shared_ptr<const pb::Event> WatchReactor::announce(uint64_t sceneVersion) {
    if (!recordSent(sceneVersionSent_, sceneVersion)) {
        return nullptr;
    }
    auto event = std::make_shared<pb::Event>();
    event->mutable_scene_changed()->set_scene_version(sceneVersion);
    // The reason of the newest change: that of a frame's own version may have been overtaken.
    event->mutable_scene_changed()->set_reason(session_->sceneChange().reason);
    return event;
}

std::shared_ptr<const pb::Event> WatchReactor::announceTools(uint64_t toolsVersion) {
    if (!recordSent(toolsVersionSent_, toolsVersion)) {
        return nullptr;
    }
    auto event = std::make_shared<pb::Event>();
    event->mutable_tools_changed()->set_tools_version(toolsVersion);
    return event;
}

std::shared_ptr<const pb::Event> WatchReactor::nextEvent() {
    if (const uint64_t sceneVersion = session_->sceneVersion(); sceneVersion != sceneVersionSent_) {
        if (auto changed = announce(sceneVersion)) {
            return changed;
        }
    }
    if (const uint64_t toolsVersion = session_->toolsVersion(); toolsVersion != toolsVersionSent_) {
        if (auto changed = announceTools(toolsVersion)) {
            return changed;
        }
    }
    const uint64_t version = session_->version();
    const auto now = std::chrono::steady_clock::now();
    const auto list = channels();
    for (size_t k = 0; k < list.size(); ++k) {
        const std::string& key = list[(cursor_ + k) % list.size()].first;
        const double interval = list[(cursor_ + k) % list.size()].second;
        Channel& ch = sent_[key];
        if (ch.version >= version ||
            std::chrono::duration<double>(now - ch.sent).count() < interval) {
            continue;
        }
        // Tapered frames go out once per step of the view's age, on a grid that every watcher of
        // the session shares, and so share their encoding too. A session that stopped sends its
        // last state as it is.
        std::optional<uint64_t> step;
        if (key == "frame" && request_.frames().taper_rate() &&
            session_->state() == pb::SESSION_STATE_RUNNING) {
            step = taperStep(session_->sceneVersion(), session_->secondsSinceSceneChange());
            if (*step == ch.step) {
                continue;
            }
        }
        if (ch.version > 0 && version > ch.version + 1) {
            metrics_.eventsSkipped += version - ch.version - 1;
        }
        cursor_ = (cursor_ + k + 1) % list.size();
        ch.version = version;
        ch.sent = now;
        ch.step = step.value_or(0);
        // Events that depend only on the session's state and the subscription's parameters are
        // built once per state for every watcher with the same parameters.
        std::string cacheKey = key;
        if (key == "frame") {
            cacheKey += step ? "tapered" + frameKey_ : frameKey_;
        } else if (key.rfind("probe:", 0) == 0) {
            cacheKey += probeKey_;
        } else if (key.rfind("paths:", 0) == 0) {
            cacheKey += pathsKey_;
        }
        auto event = session_->cachedEvent(
            cacheKey,
            [&] {
                ++metrics_.eventsBuilt;
                return build(key);
            },
            step);
        if (event->event_case() == pb::Event::EVENT_NOT_SET) {
            continue; // the tool is gone
        }
        if (event->has_frame() && event->frame().scene_version() != sceneVersionSent_) {
            // The view changed while the frame was built: its announcement goes first, the frame
            // (again, at the next wake) after it.
            ch.version = 0;
            ch.step = 0;
            if (auto changed = announce(event->frame().scene_version())) {
                return changed;
            }
        }
        return event;
    }
    return nullptr;
}

} // namespace ls::server
