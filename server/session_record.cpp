// Session records as JSON files; see session_record.h.
#include "server/session_record.h"

#include "server/durable_files.h"

#include <fstream>
#include <google/protobuf/util/json_util.h>
#include <nlohmann/json.hpp>

namespace ls::server {

namespace fs = std::filesystem;

namespace {

nlohmann::json toJson(const google::protobuf::Message& message) {
    std::string text;
    if (!google::protobuf::util::MessageToJsonString(message, &text).ok()) {
        throw std::runtime_error("cannot write " + message.GetTypeName() + " as JSON");
    }
    return nlohmann::json::parse(text);
}

template <class Message> Message fromJson(const nlohmann::json& json) {
    Message message;
    if (!google::protobuf::util::JsonStringToMessage(json.dump(), &message).ok()) {
        throw std::runtime_error("not a " + message.GetTypeName() + ": " + json.dump());
    }
    return message;
}

} // namespace

fs::path sessionRecordPath(const fs::path& folder, const std::string& id) {
    return folder / (id + ".json");
}

void writeSessionRecord(const fs::path& folder, const SessionRecord& r) {
    nlohmann::json tools = nlohmann::json::array();
    for (const auto& tool : r.tools) { // not a structured binding: clang 14 cannot capture one
        std::visit(
            [&](const auto& d) {
                tools.push_back({{"id", tool.first},
                                 {"kind", toolKindName(ToolKind(tool.second.index()))},
                                 {"definition", toJson(d)}});
            },
            tool.second);
    }
    nlohmann::json edits = nlohmann::json::array();
    for (const pb::EditSceneRequest& e : r.edits) {
        edits.push_back(toJson(e));
    }
    const nlohmann::json json = {{"id", r.id},
                                 {"scene_id", r.sceneId},
                                 {"paused", r.paused},
                                 {"settings", toJson(r.settings)},
                                 {"camera", toJson(r.camera)},
                                 {"edits", edits},
                                 {"tools", tools},
                                 {"next_tool_id", r.nextToolId}};
    const fs::path file = sessionRecordPath(folder, r.id);
    const fs::path staging = file.string() + ".new";
    writeFile(staging, json.dump(1) + "\n", "save the session");
    syncPath(staging, "save the session");
    fs::rename(staging, file);
    syncPath(folder, "save the session");
}

SessionRecord readSessionRecord(const fs::path& file) {
    std::ifstream in(file);
    const nlohmann::json json = nlohmann::json::parse(in);
    SessionRecord r;
    r.id = json.at("id").get<std::string>();
    r.sceneId = json.at("scene_id").get<std::string>();
    r.paused = json.at("paused").get<bool>();
    r.settings = fromJson<pb::RenderSettings>(json.at("settings"));
    r.camera = fromJson<pb::Camera>(json.at("camera"));
    for (const auto& e : json.at("edits")) {
        r.edits.push_back(fromJson<pb::EditSceneRequest>(e));
    }
    for (const auto& t : json.at("tools")) {
        const std::string kind = t.at("kind").get<std::string>();
        const auto& d = t.at("definition");
        ToolDefinitionProto definition;
        if (kind == "probe") {
            definition = fromJson<pb::ProbeDefinition>(d);
        } else if (kind == "volume") {
            definition = fromJson<pb::VolumeDefinition>(d);
        } else if (kind == "emitter") {
            definition = fromJson<pb::EmitterDefinition>(d);
        } else {
            throw std::runtime_error("unknown tool kind '" + kind + "'");
        }
        r.tools.emplace(t.at("id").get<uint32_t>(), std::move(definition));
    }
    r.nextToolId = json.at("next_tool_id").get<uint32_t>();
    return r;
}

} // namespace ls::server
