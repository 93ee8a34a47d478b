// The gRPC services of lightscope.v1 (callback API): SceneService and SessionService. Handlers
// validate, call the store or the session, and convert; every call runs through guardUnary or
// guardStream.
#pragma once

#include "lightscope/v1/scenes.grpc.pb.h"
#include "lightscope/v1/sessions.grpc.pb.h"
#include "server/call_guard.h"
#include "server/scene_store.h"
#include "server/session_manager.h"

namespace ls::server {

class SceneServiceImpl final : public pb::SceneService::CallbackService {
public:
    SceneServiceImpl(CallEnvironment env, SceneStore& store, SessionManager& sessions)
        : env_(env), store_(store), sessions_(sessions) {}

    grpc::ServerUnaryReactor* BeginUpload(grpc::CallbackServerContext* c,
                                          const pb::BeginUploadRequest* r,
                                          pb::BeginUploadResponse* out) override;
    grpc::ServerUnaryReactor* UploadPart(grpc::CallbackServerContext* c,
                                         const pb::UploadPartRequest* r,
                                         pb::UploadPartResponse* out) override;
    grpc::ServerUnaryReactor* GetUpload(grpc::CallbackServerContext* c,
                                        const pb::GetUploadRequest* r,
                                        pb::UploadStatus* out) override;
    grpc::ServerUnaryReactor* CommitUpload(grpc::CallbackServerContext* c,
                                           const pb::CommitUploadRequest* r,
                                           pb::SceneInfo* out) override;
    grpc::ServerUnaryReactor* ListScenes(grpc::CallbackServerContext* c,
                                         const pb::ListScenesRequest* r,
                                         pb::ListScenesResponse* out) override;
    grpc::ServerUnaryReactor* GetScene(grpc::CallbackServerContext* c, const pb::GetSceneRequest* r,
                                       pb::SceneInfo* out) override;
    grpc::ServerUnaryReactor* DeleteScene(grpc::CallbackServerContext* c,
                                          const pb::DeleteSceneRequest* r,
                                          pb::DeleteSceneResponse* out) override;
    grpc::ServerWriteReactor<pb::FileChunk>*
    DownloadScene(grpc::CallbackServerContext* c, const pb::DownloadSceneRequest* r) override;

private:
    CallEnvironment env_;
    SceneStore& store_;
    SessionManager& sessions_;
};

class SessionServiceImpl final : public pb::SessionService::CallbackService {
public:
    SessionServiceImpl(CallEnvironment env, const Limits& limits, SceneStore& store,
                       SessionManager& sessions)
        : env_(env), limits_(limits), store_(store), sessions_(sessions) {}

    grpc::ServerUnaryReactor* CreateSession(grpc::CallbackServerContext* c,
                                            const pb::CreateSessionRequest* r,
                                            pb::SessionInfo* out) override;
    grpc::ServerUnaryReactor* GetSession(grpc::CallbackServerContext* c, const pb::SessionRef* r,
                                         pb::SessionInfo* out) override;
    grpc::ServerUnaryReactor* ListSessions(grpc::CallbackServerContext* c,
                                           const pb::ListSessionsRequest* r,
                                           pb::ListSessionsResponse* out) override;
    grpc::ServerUnaryReactor* CloseSession(grpc::CallbackServerContext* c, const pb::SessionRef* r,
                                           pb::SessionInfo* out) override;
    grpc::ServerUnaryReactor* PauseSession(grpc::CallbackServerContext* c, const pb::SessionRef* r,
                                           pb::SessionInfo* out) override;
    grpc::ServerUnaryReactor* ResumeSession(grpc::CallbackServerContext* c, const pb::SessionRef* r,
                                            pb::SessionInfo* out) override;
    grpc::ServerUnaryReactor* SetCamera(grpc::CallbackServerContext* c,
                                        const pb::SetCameraRequest* r,
                                        pb::SessionInfo* out) override;
    grpc::ServerUnaryReactor* SetRenderSettings(grpc::CallbackServerContext* c,
                                                const pb::SetRenderSettingsRequest* r,
                                                pb::SessionInfo* out) override;
    grpc::ServerUnaryReactor* EditScene(grpc::CallbackServerContext* c,
                                        const pb::EditSceneRequest* r,
                                        pb::SessionInfo* out) override;
    grpc::ServerUnaryReactor* AddProbe(grpc::CallbackServerContext* c, const pb::AddProbeRequest* r,
                                       pb::ToolInfo* out) override;
    grpc::ServerUnaryReactor* AddVolume(grpc::CallbackServerContext* c,
                                        const pb::AddVolumeRequest* r, pb::ToolInfo* out) override;
    grpc::ServerUnaryReactor* AddEmitter(grpc::CallbackServerContext* c,
                                         const pb::AddEmitterRequest* r,
                                         pb::ToolInfo* out) override;
    grpc::ServerUnaryReactor* UpdateProbe(grpc::CallbackServerContext* c,
                                          const pb::UpdateProbeRequest* r,
                                          pb::ToolInfo* out) override;
    grpc::ServerUnaryReactor* UpdateVolume(grpc::CallbackServerContext* c,
                                           const pb::UpdateVolumeRequest* r,
                                           pb::ToolInfo* out) override;
    grpc::ServerUnaryReactor* UpdateEmitter(grpc::CallbackServerContext* c,
                                            const pb::UpdateEmitterRequest* r,
                                            pb::ToolInfo* out) override;
    grpc::ServerUnaryReactor* RemoveTool(grpc::CallbackServerContext* c, const pb::ToolRef* r,
                                         pb::RemoveToolResponse* out) override;
    grpc::ServerUnaryReactor* QueryLightPaths(grpc::CallbackServerContext* c,
                                              const pb::QueryLightPathsRequest* r,
                                              pb::LightPaths* out) override;
    grpc::ServerUnaryReactor* ExportProbe(grpc::CallbackServerContext* c, const pb::ToolRef* r,
                                          pb::ProbeUpdate* out) override;
    grpc::ServerUnaryReactor* ValidateSelection(grpc::CallbackServerContext* c,
                                                const pb::ValidateSelectionRequest* r,
                                                pb::ValidateSelectionResponse* out) override;
    grpc::ServerUnaryReactor* ExportVolume(grpc::CallbackServerContext* c, const pb::ToolRef* r,
                                           pb::VolumeUpdate* out) override;
    grpc::ServerWriteReactor<pb::Event>* Watch(grpc::CallbackServerContext* c,
                                               const pb::WatchRequest* r) override;

private:
    CallEnvironment env_;
    const Limits& limits_;
    SceneStore& store_;
    SessionManager& sessions_;
};

} // namespace ls::server
