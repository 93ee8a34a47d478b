// Reopening, at start, the sessions whose records (session_record.h) the last server left: the
// same ids, scenes, settings, camera, edits and tools (with their ids), paused or rendering as
// they were; the accumulators start afresh. A record that no longer opens (its scene gone, a
// setting past today's limits) is logged and removed.
#pragma once

#include "server/options.h"
#include "server/scene_store.h"
#include "server/session_manager.h"

namespace ls::server {

// Returns the number of sessions reopened.
size_t restoreSessions(SceneStore& store, SessionManager& sessions, const Limits& limits);

} // namespace ls::server
