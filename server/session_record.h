// What of a session survives a restart of the server: its id, scene, settings, camera, scene
// edits, tools (their definitions, not their accumulators) and whether it was paused. One JSON file
// per session in DATA/sessions/, written (synced, renamed into place) after every change a client
// makes and removed when the session closes; a server that stops keeps them, and the next one
// reopens the sessions with the same ids (session_restore.h).
#pragma once

#include "lightscope/v1/sessions.pb.h"
#include "session/live_session.h"

#include <filesystem>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace ls::server {

namespace pb = ::lightscope::v1;

using ToolDefinitionProto =
    std::variant<pb::ProbeDefinition, pb::VolumeDefinition, pb::EmitterDefinition>;

struct SessionRecord {
    std::string id, sceneId;
    bool paused = false;
    pb::RenderSettings settings;
    pb::Camera camera;
    std::vector<pb::EditSceneRequest> edits; // in the order they were made
    std::map<uint32_t, ToolDefinitionProto> tools;
    uint32_t nextToolId = 1;
};

// DATA/sessions/<id>.json
std::filesystem::path sessionRecordPath(const std::filesystem::path& folder, const std::string& id);
// Writes the record durably (a crash leaves the old file or the new one). Throws ApiError.
void writeSessionRecord(const std::filesystem::path& folder, const SessionRecord& record);
// Throws std::runtime_error (or a JSON error) for a file that is no record.
SessionRecord readSessionRecord(const std::filesystem::path& file);

} // namespace ls::server
