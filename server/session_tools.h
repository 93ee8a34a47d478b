// Adding or updating a tool of a session from its API definition: converted and validated against
// the session's scene (convert.h), checked against --max-tools and --max-session-memory, and kept
// in the session's record. Shared by AddProbe/AddVolume/AddEmitter, the Update calls and the
// restore after a restart.
#pragma once

#include "server/options.h"
#include "server/session.h"

namespace ls::server {

// Returns the new tool's id. Throws ApiError (INVALID_ARGUMENT, RESOURCE_EXHAUSTED).
uint32_t addTool(Session& session, const Limits& limits, const ToolDefinitionProto& definition);
// Replaces tool `id`'s definition, keeping its id. Throws ApiError (NOT_FOUND when the session
// has no tool `id` of the definition's kind, INVALID_ARGUMENT, RESOURCE_EXHAUSTED).
void updateTool(Session& session, const Limits& limits, uint32_t id,
                const ToolDefinitionProto& definition);

} // namespace ls::server
