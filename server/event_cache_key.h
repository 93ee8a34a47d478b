// The part of a Watch subscription that decides an event's bytes, as the key of the session's event
// cache (session.h). Rates, tool lists, unknown fields and parameters that the event's kind does
// not use are left out, so watchers that differ only in those share one encoded event, and a
// client cannot add cache entries by varying them.
#pragma once

#include "lightscope/v1/events.pb.h"

#include <string>

namespace ls::server {

namespace pb = ::lightscope::v1;

std::string frameCacheKey(const pb::FrameSubscription& frames);
std::string probeCacheKey(const pb::ProbeSubscription& probes);
std::string lightPathCacheKey(const pb::LightPathSubscription& paths);

} // namespace ls::server
