// Adding and updating tools from their API definitions; see session_tools.h.
#include "server/session_tools.h"

#include "server/api_error.h"
#include "server/convert.h"
#include "session/memory_estimate.h"

namespace ls::server {

namespace {

ProbeDefinition engineDefinition(const pb::ProbeDefinition& d, const Scene& scene, const Limits&) {
    return probeFromProto(d, scene);
}
VolumeDefinition engineDefinition(const pb::VolumeDefinition& d, const Scene& scene,
                                  const Limits& limits) {
    return volumeFromProto(d, scene, limits);
}
EmitterDefinition engineDefinition(const pb::EmitterDefinition& d, const Scene& scene,
                                   const Limits& limits) {
    return emitterFromProto(d, scene, limits);
}

// The engine's definition, checked against --max-session-memory in place of tool `replacing`
// (0: a new tool).
ToolDefinition checkedDefinition(const LiveSession& live, const Limits& limits,
                                 const ToolDefinitionProto& definition, uint32_t replacing) {
    const std::string kind = toolKindName(ToolKind(definition.index()));
    const std::string what = replacing ? kind + " " + std::to_string(replacing) : "the new " + kind;
    return std::visit(
        [&](const auto& proto) -> ToolDefinition {
            auto d = engineDefinition(proto, live.scene(), limits);
            const RenderSettings& settings = live.settings();
            checkSessionMemory(live.estimatedBytes(settings, replacing) +
                                   estimatedToolBytes(d, settings),
                               limits.maxSessionMemoryBytes, what);
            return d;
        },
        definition);
}

} // namespace

uint32_t addTool(Session& session, const Limits& limits, const ToolDefinitionProto& definition) {
    return session.addTool(
        [&](const LiveSession& live) { return checkedDefinition(live, limits, definition, 0); },
        definition);
}

void updateTool(Session& session, const Limits& limits, uint32_t id,
                const ToolDefinitionProto& definition) {
    session.updateTool(
        id,
        [&](const LiveSession& live) { return checkedDefinition(live, limits, definition, id); },
        definition);
}

} // namespace ls::server
