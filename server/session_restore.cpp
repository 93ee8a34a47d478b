// Reopening saved sessions; see session_restore.h.
#include "server/session_restore.h"

#include "server/convert.h"
#include "server/session_tools.h"

#include <spdlog/spdlog.h>

namespace ls::server {

namespace fs = std::filesystem;

namespace {

void restore(const SessionRecord& r, SceneStore& store, SessionManager& sessions,
             const Limits& limits) {
    const std::shared_ptr<const Scene> scene = store.scene(r.sceneId);
    auto [engine, filled] =
        settingsFromProto(r.settings, *scene, limits, mapLookup(store, r.sceneId));
    auto session = sessions.create(sessions.reserve(r.sceneId), *scene, engine, std::move(filled),
                                   cameraFromProto(r.camera, "camera"), true, r.id);
    try {
        for (const pb::EditSceneRequest& e : r.edits) {
            session->edit(editsFromProto(e), e);
        }
        for (const auto& [id, definition] : r.tools) {
            session->continueToolIdsFrom(id); // ids rise: the tool gets the id it had
            addTool(*session, limits, definition);
        }
        session->continueToolIdsFrom(r.nextToolId);
    } catch (...) {
        sessions.close(r.id);
        throw;
    }
    if (!r.paused) {
        session->resume();
        sessions.notify();
    }
    sessions.save(*session);
}

} // namespace

size_t restoreSessions(SceneStore& store, SessionManager& sessions, const Limits& limits) {
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(sessions.recordsFolder())) {
        if (entry.path().extension() == ".json") {
            files.push_back(entry.path());
        } else { // a record cut short by a crash before its rename
            fs::remove(entry.path());
        }
    }
    size_t restored = 0;
    for (const fs::path& file : files) {
        try {
            const SessionRecord r = readSessionRecord(file);
            if (file.filename() != sessionRecordPath({}, r.id).filename()) {
                throw std::runtime_error("the file names another session, " + r.id);
            }
            restore(r, store, sessions, limits);
            spdlog::info("session {} restored on scene {}", r.id, r.sceneId);
            ++restored;
        } catch (const std::exception& e) {
            spdlog::warn("cannot restore the session of {}, removing it: {}", file.string(),
                         e.what());
            fs::remove(file);
        }
    }
    return restored;
}

} // namespace ls::server
