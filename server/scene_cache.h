// The parsed scenes the store keeps in memory: the `capacity` most recently used (--scene-cache).
// Others are parsed from the data directory again when asked for, so a large store costs disk,
// not memory. Sessions copy the scene they render, so evicting one never affects a session.
// Thread-safe.
#pragma once

#include "scene/scene.h"

#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <utility>

namespace ls::server {

class SceneCache {
public:
    explicit SceneCache(size_t capacity) : capacity_(capacity) {}

    // The cached scene (now the most recently used), or null.
    std::shared_ptr<const Scene> find(const std::string& sceneId);
    // Caches a scene as the most recently used, evicting the least recently used past capacity.
    void put(const std::string& sceneId, std::shared_ptr<const Scene> scene);
    void erase(const std::string& sceneId);

private:
    const size_t capacity_;
    std::mutex mutex_;
    std::list<std::pair<std::string, std::shared_ptr<const Scene>>> scenes_; // most recent first
};

} // namespace ls::server
