// Adding tools from their API definitions; see session_tools.h.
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

uint32_t addDefinition(LiveSession& live, ProbeDefinition d) {
    return live.addProbe(std::move(d));
}
uint32_t addDefinition(LiveSession& live, VolumeDefinition d) {
    return live.addVolume(std::move(d));
}
uint32_t addDefinition(LiveSession& live, EmitterDefinition d) {
    return live.addEmitter(std::move(d));
}

constexpr const char* kWhat[] = {"the new probe", "the new volume", "the new emitter"};

} // namespace

uint32_t addTool(Session& session, const Limits& limits, const ToolDefinitionProto& definition) {
    return session.addTool(
        [&](LiveSession& live) {
            return std::visit(
                [&](const auto& proto) {
                    auto d = engineDefinition(proto, live.scene(), limits);
                    const RenderSettings& settings = live.settings();
                    checkSessionMemory(live.estimatedBytes(settings) +
                                           estimatedToolBytes(d, settings),
                                       limits.maxSessionMemoryBytes, kWhat[definition.index()]);
                    return addDefinition(live, std::move(d));
                },
                definition);
        },
        definition);
}

} // namespace ls::server
