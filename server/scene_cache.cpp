// The LRU of parsed scenes; see scene_cache.h.
#include "server/scene_cache.h"

#include <algorithm>

namespace ls::server {

std::shared_ptr<const Scene> SceneCache::find(const std::string& sceneId) {
    std::lock_guard lock(mutex_);
    const auto it = std::find_if(scenes_.begin(), scenes_.end(),
                                 [&](const auto& entry) { return entry.first == sceneId; });
    if (it == scenes_.end()) {
        return nullptr;
    }
    scenes_.splice(scenes_.begin(), scenes_, it);
    return it->second;
}

void SceneCache::put(const std::string& sceneId, std::shared_ptr<const Scene> scene) {
    std::list<std::pair<std::string, std::shared_ptr<const Scene>>> evicted; // freed unlocked
    std::lock_guard lock(mutex_);
    std::erase_if(scenes_, [&](const auto& entry) { return entry.first == sceneId; });
    scenes_.emplace_front(sceneId, std::move(scene));
    while (scenes_.size() > capacity_) {
        evicted.splice(evicted.begin(), scenes_, std::prev(scenes_.end()));
    }
}

void SceneCache::erase(const std::string& sceneId) {
    std::lock_guard lock(mutex_);
    std::erase_if(scenes_, [&](const auto& entry) { return entry.first == sceneId; });
}

} // namespace ls::server
