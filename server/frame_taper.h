// Tapered frames (FrameSubscription.taper_rate): a still view's frames come on a grid of its age
// that is shared by every watcher of the session, so watchers that ask within one step of the
// grid share one encoded frame (Session::cachedEvent) instead of each encoding its own.
#pragma once

#include <cstdint>

namespace ls::server {

// The grid step that `ageSeconds` (seconds since the view last changed) falls in, tagged with the
// scene version: it changes 30 times a second for a third of a second, then every tenth of the
// view's age (steps grow by 10 %), then every second from an age of 10 s. Increases with the age
// for one scene version.
uint64_t taperStep(uint64_t sceneVersion, double ageSeconds);

} // namespace ls::server
