// SessionService: sessions, edits, tools, exports and the Watch stream; see services.h.
#include "select/path_expression.h"
#include "select/selection.h"
#include "server/convert.h"
#include "server/event_builder.h"
#include "server/services.h"
#include "server/session_tools.h"
#include "server/watch_reactor.h"

namespace ls::server {

namespace {

template <class Request> std::shared_ptr<Session> sessionOf(SessionManager& m, const Request& r) {
    if (r.session_id().empty()) {
        throw invalidArgument("session_id", "is required");
    }
    return m.get(r.session_id());
}

// A tool's state copied under the session's lock (event_builder.h), so that the export is
// built off it; NOT_FOUND for an unknown tool.
template <class Source>
auto copiedTool(Session& session, uint32_t id, const char* kind, Source source) {
    auto copy = session.read([&](const LiveSession& live) { return source(live, id); });
    if (!copy) {
        throw notFound(std::string(kind) + " " + std::to_string(id));
    }
    return std::move(*copy);
}

void toolInfo(uint32_t id, const ToolDefinitionProto& definition, pb::ToolInfo& out) {
    out.set_tool_id(id);
    out.set_kind(toProto(ToolKind(definition.index())));
}

// Add<Kind>: the new tool's id and kind.
template <class Request>
void addedTool(SessionManager& sessions, const Limits& limits, const Request& r,
               const ToolDefinitionProto& definition, pb::ToolInfo& out) {
    auto session = sessionOf(sessions, r);
    const uint32_t id = addTool(*session, limits, definition);
    sessions.save(*session);
    toolInfo(id, definition, out);
}

// Update<Kind>: the same id, a new definition.
template <class Request>
void updatedTool(SessionManager& sessions, const Limits& limits, const Request& r,
                 const ToolDefinitionProto& definition, pb::ToolInfo& out) {
    auto session = sessionOf(sessions, r);
    updateTool(*session, limits, r.tool_id(), definition);
    sessions.save(*session);
    toolInfo(r.tool_id(), definition, out);
}

} // namespace

grpc::ServerUnaryReactor* SessionServiceImpl::CreateSession(grpc::CallbackServerContext* c,
                                                            const pb::CreateSessionRequest* r,
                                                            pb::SessionInfo* out) {
    return guardHeavy(env_, "CreateSession", c, [=, this] {
        if (r->scene_id().empty()) {
            throw invalidArgument("scene_id", "is required");
        }
        store_.get(r->scene_id()); // an unknown scene is NOT_FOUND whatever the limits
        // Then the place: parallel calls cannot all pass --max-sessions, and DeleteScene cannot
        // remove the scene between the look-up below and the session's start.
        auto place = sessions_.reserve(r->scene_id());
        const std::shared_ptr<const Scene> scene = store_.scene(r->scene_id());
        auto [engine, filled] =
            settingsFromProto(r->settings(), *scene, limits_, mapLookup(store_, r->scene_id()));
        std::optional<Camera> camera;
        if (r->has_camera()) {
            camera = cameraFromProto(r->camera(), "camera");
        }
        auto session = sessions_.create(std::move(place), *scene, engine, std::move(filled), camera,
                                        r->start_paused());
        if (const grpc::Status gone = stillWanted(*c); !gone.ok()) {
            sessions_.close(session->id()); // nobody will use it: its --max-sessions place is free
            throw ApiError(ApiCode::Cancelled, gone.error_message());
        }
        sessions_.save(*session);
        *out = session->info();
    });
}

grpc::ServerUnaryReactor* SessionServiceImpl::GetSession(grpc::CallbackServerContext* c,
                                                         const pb::SessionRef* r,
                                                         pb::SessionInfo* out) {
    return guardUnary(env_, "GetSession", c, [&] { *out = sessionOf(sessions_, *r)->info(); });
}

grpc::ServerUnaryReactor* SessionServiceImpl::ListSessions(grpc::CallbackServerContext* c,
                                                           const pb::ListSessionsRequest*,
                                                           pb::ListSessionsResponse* out) {
    return guardUnary(env_, "ListSessions", c, [&] {
        for (const auto& s : sessions_.list()) {
            *out->add_sessions() = s->info();
        }
    });
}

grpc::ServerUnaryReactor* SessionServiceImpl::CloseSession(grpc::CallbackServerContext* c,
                                                           const pb::SessionRef* r,
                                                           pb::SessionInfo* out) {
    return guardUnary(env_, "CloseSession", c, [&] {
        auto session = sessionOf(sessions_, *r);
        sessions_.close(session->id());
        *out = session->info();
    });
}

grpc::ServerUnaryReactor* SessionServiceImpl::PauseSession(grpc::CallbackServerContext* c,
                                                           const pb::SessionRef* r,
                                                           pb::SessionInfo* out) {
    return guardUnary(env_, "PauseSession", c, [&] {
        auto session = sessionOf(sessions_, *r);
        session->pause();
        sessions_.save(*session);
        *out = session->info();
    });
}

grpc::ServerUnaryReactor* SessionServiceImpl::ResumeSession(grpc::CallbackServerContext* c,
                                                            const pb::SessionRef* r,
                                                            pb::SessionInfo* out) {
    return guardUnary(env_, "ResumeSession", c, [&] {
        auto session = sessionOf(sessions_, *r);
        session->resume();
        sessions_.notify();
        sessions_.save(*session);
        *out = session->info();
    });
}

grpc::ServerUnaryReactor* SessionServiceImpl::SetCamera(grpc::CallbackServerContext* c,
                                                        const pb::SetCameraRequest* r,
                                                        pb::SessionInfo* out) {
    return guardUnary(env_, "SetCamera", c, [&] {
        auto session = sessionOf(sessions_, *r);
        if (!r->has_camera()) {
            throw invalidArgument("camera", "is required");
        }
        session->setCamera(cameraFromProto(r->camera(), "camera"));
        sessions_.notify();
        sessions_.save(*session);
        *out = session->info();
    });
}

grpc::ServerUnaryReactor*
SessionServiceImpl::SetRenderSettings(grpc::CallbackServerContext* c,
                                      const pb::SetRenderSettingsRequest* r, pb::SessionInfo* out) {
    return guardUnary(env_, "SetRenderSettings", c, [&] {
        auto session = sessionOf(sessions_, *r);
        auto [engine, filled] = session->read([&](const LiveSession& live) {
            return settingsFromProto(r->settings(), live.scene(), limits_,
                                     mapLookup(store_, session->sceneId()));
        });
        session->setSettings(engine, std::move(filled));
        sessions_.notify();
        sessions_.save(*session);
        *out = session->info();
    });
}

grpc::ServerUnaryReactor* SessionServiceImpl::EditScene(grpc::CallbackServerContext* c,
                                                        const pb::EditSceneRequest* r,
                                                        pb::SessionInfo* out) {
    return guardHeavy(env_, "EditScene", c, [=, this] {
        auto session = sessionOf(sessions_, *r);
        session->edit(editsFromProto(*r), *r);
        sessions_.notify();
        sessions_.save(*session);
        *out = session->info();
    });
}

grpc::ServerUnaryReactor* SessionServiceImpl::AddProbe(grpc::CallbackServerContext* c,
                                                       const pb::AddProbeRequest* r,
                                                       pb::ToolInfo* out) {
    return guardUnary(env_, "AddProbe", c, [&] {
        addedTool(sessions_, limits_, *r, ToolDefinitionProto(r->probe()), *out);
    });
}

grpc::ServerUnaryReactor* SessionServiceImpl::AddVolume(grpc::CallbackServerContext* c,
                                                        const pb::AddVolumeRequest* r,
                                                        pb::ToolInfo* out) {
    return guardUnary(env_, "AddVolume", c, [&] {
        addedTool(sessions_, limits_, *r, ToolDefinitionProto(r->volume()), *out);
    });
}

grpc::ServerUnaryReactor* SessionServiceImpl::AddEmitter(grpc::CallbackServerContext* c,
                                                         const pb::AddEmitterRequest* r,
                                                         pb::ToolInfo* out) {
    return guardUnary(env_, "AddEmitter", c, [&] {
        addedTool(sessions_, limits_, *r, ToolDefinitionProto(r->emitter()), *out);
    });
}

grpc::ServerUnaryReactor* SessionServiceImpl::UpdateProbe(grpc::CallbackServerContext* c,
                                                          const pb::UpdateProbeRequest* r,
                                                          pb::ToolInfo* out) {
    return guardUnary(env_, "UpdateProbe", c, [&] {
        updatedTool(sessions_, limits_, *r, ToolDefinitionProto(r->probe()), *out);
    });
}

grpc::ServerUnaryReactor* SessionServiceImpl::UpdateVolume(grpc::CallbackServerContext* c,
                                                           const pb::UpdateVolumeRequest* r,
                                                           pb::ToolInfo* out) {
    return guardUnary(env_, "UpdateVolume", c, [&] {
        updatedTool(sessions_, limits_, *r, ToolDefinitionProto(r->volume()), *out);
    });
}

grpc::ServerUnaryReactor* SessionServiceImpl::UpdateEmitter(grpc::CallbackServerContext* c,
                                                            const pb::UpdateEmitterRequest* r,
                                                            pb::ToolInfo* out) {
    return guardUnary(env_, "UpdateEmitter", c, [&] {
        updatedTool(sessions_, limits_, *r, ToolDefinitionProto(r->emitter()), *out);
    });
}

grpc::ServerUnaryReactor* SessionServiceImpl::RemoveTool(grpc::CallbackServerContext* c,
                                                         const pb::ToolRef* r,
                                                         pb::RemoveToolResponse*) {
    return guardUnary(env_, "RemoveTool", c, [&] {
        auto session = sessionOf(sessions_, *r);
        session->removeTool(r->tool_id());
        sessions_.save(*session);
    });
}

grpc::ServerUnaryReactor* SessionServiceImpl::QueryLightPaths(grpc::CallbackServerContext* c,
                                                              const pb::QueryLightPathsRequest* r,
                                                              pb::LightPaths* out) {
    return guardHeavy(env_, "QueryLightPaths", c, [=, this] {
        const ClusterBy by = clusterByFromProto(r->cluster_by(), "cluster_by");
        *out = buildLightPaths(
            copiedTool(*sessionOf(sessions_, *r), r->tool_id(), "probe", probeSource),
            r->has_epsilon() ? std::optional(r->epsilon()) : std::nullopt, by);
    });
}

grpc::ServerUnaryReactor*
SessionServiceImpl::ValidateSelection(grpc::CallbackServerContext* c,
                                      const pb::ValidateSelectionRequest* r,
                                      pb::ValidateSelectionResponse* out) {
    return guardUnary(env_, "ValidateSelection", c, [&] {
        const pb::Selection& selection = r->selection();
        sessionOf(sessions_, *r)->read([&](const LiveSession& live) {
            try {
                if (!selection.expression().empty() &&
                    selection.preset() == pb::SELECTION_PRESET_UNSPECIFIED) {
                    const PathExpression expression(selection.expression(), live.scene());
                    out->set_event_atoms(uint32_t(expression.atoms()));
                } else { // a preset, or both given: the tools' own check and message
                    selectionFromProto(selection, live.scene(), "selection");
                }
                out->set_valid(true);
            } catch (const SelectionError& e) {
                out->set_message(e.what());
                out->set_position(uint32_t(e.position()));
            } catch (const ApiError& e) {
                out->set_message(e.what());
            }
        });
    });
}

grpc::ServerUnaryReactor* SessionServiceImpl::ExportProbe(grpc::CallbackServerContext* c,
                                                          const pb::ToolRef* r,
                                                          pb::ProbeUpdate* out) {
    return guardHeavy(env_, "ExportProbe", c, [=, this] {
        *out = buildProbeUpdate(
            copiedTool(*sessionOf(sessions_, *r), r->tool_id(), "probe", probeSource), {},
            Precision::Export);
    });
}

grpc::ServerUnaryReactor* SessionServiceImpl::ExportVolume(grpc::CallbackServerContext* c,
                                                           const pb::ToolRef* r,
                                                           pb::VolumeUpdate* out) {
    return guardHeavy(env_, "ExportVolume", c, [=, this] {
        const auto exported = [](const LiveSession& live, uint32_t id) {
            return volumeSource(live, id, Precision::Export);
        };
        *out = buildVolumeUpdate(
            copiedTool(*sessionOf(sessions_, *r), r->tool_id(), "volume", exported),
            Precision::Export);
    });
}

grpc::ServerWriteReactor<pb::Event>* SessionServiceImpl::Watch(grpc::CallbackServerContext* c,
                                                               const pb::WatchRequest* r) {
    return guardStream<pb::Event>(env_, "Watch", c, [&] {
        auto session = sessionOf(sessions_, *r);
        validateWatchRequest(*r, limits_);
        auto* reactor = new WatchReactor(std::move(session), *r, limits_, env_.metrics);
        reactor->start();
        return reactor;
    });
}

} // namespace ls::server
