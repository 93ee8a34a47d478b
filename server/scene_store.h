// The scene library: chunked, resumable, checksummed uploads (begin -> parts -> commit) and the
// content-addressed store of validated scenes in the data directory, which survives restarts:
//   DATA/scenes/<scene id>/files/...      the uploaded files, as uploaded
//   DATA/scenes/<scene id>/scene.json     name, files (path, size, SHA-256), upload time
//   DATA/scenes/<scene id>/summary.binpb  what the scene holds (SceneInfo), for listing unparsed
//   DATA/uploads/<upload id>/...          uploads in progress (discarded on restart and shutdown)
//   DATA/trash/...                        deleted scenes, removed by the janitor thread
// The scene id is the SHA-256 of the files' paths and checksums, so uploading the same files
// twice gives the same scene. A scene is written in a staging folder, fsynced (files, scene.json,
// folders) and renamed into place, so a crash leaves it either whole or absent.
//
// Quotas: --max-open-uploads, --max-upload-files, --max-upload-bytes and --max-store-bytes (stored
// scenes and open uploads together) refuse new uploads with RESOURCE_EXHAUSTED and lose nothing
// stored; an upload that receives no part for --upload-expiry seconds is discarded. Parsed scenes
// live in an LRU (scene_cache.h), not all in memory. Thread-safe; no file is read or written
// while the store's lock is held, except renames.
#pragma once

#include "lightscope/v1/scenes.pb.h"
#include "scene/scene.h"
#include "server/metrics.h"
#include "server/options.h"
#include "server/scene_cache.h"
#include "server/upload_files.h"

#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

namespace ls::server {

struct StoredScene {
    std::string id;
    std::string name; // the scene file's path
    std::vector<StoredFile> files;
    int64_t uploadedUnixSeconds = 0;
    // What the scene holds (convert.h sceneSummary); set in every StoredScene the store returns.
    std::shared_ptr<const ::lightscope::v1::SceneInfo> summary;
};

struct UploadProgress {
    std::string id;
    std::vector<StoredFile> files;
    std::vector<std::vector<std::pair<uint64_t, uint64_t>>> received; // [start, end) per file
};

class SceneStore {
public:
    static constexpr uint32_t kMaxPartBytes = 1u << 20;

    // Creates the folders, discards unfinished uploads and deleted scenes, and reads every stored
    // scene's metadata (not its files): a folder whose scene.json is missing or cut short (a crash
    // while storing) is removed; one whose files do not have their recorded sizes is logged and
    // skipped, and uploading its files again replaces it. Starts the janitor thread.
    SceneStore(std::filesystem::path dataDir, const Limits& limits, Metrics& metrics);
    ~SceneStore(); // stops the janitor, discards the uploads

    // Throws ApiError: INVALID_ARGUMENT for bad paths/sizes/checksums, RESOURCE_EXHAUSTED over
    // --max-upload-files, --max-upload-bytes, --max-open-uploads or --max-store-bytes.
    std::string begin(std::vector<StoredFile> files);
    // Writes bytes at an offset; returns the bytes of the whole upload received so far.
    uint64_t part(const std::string& uploadId, uint32_t file, uint64_t offset,
                  std::string_view data);
    UploadProgress progress(const std::string& uploadId) const;
    // Checks completeness and checksums, loads the scene with the engine's loader, stores it.
    // The upload is gone afterwards if it was stored or is no scene (INVALID_ARGUMENT); it stays
    // after FAILED_PRECONDITION (incomplete), DATA_LOSS (checksum) and RESOURCE_EXHAUSTED, so the
    // client can resume it.
    StoredScene commit(const std::string& uploadId);
    // Stores a scene from one in-memory file (the built-in demo scene).
    StoredScene importFile(const std::string& path, std::string_view bytes);

    std::vector<StoredScene> list() const; // newest first
    StoredScene get(const std::string& sceneId) const;
    // The parsed scene, from the LRU or read from the data directory (NOT_FOUND; DATA_LOSS when
    // its files no longer load: the scene is dropped, and uploading it again replaces it).
    std::shared_ptr<const Scene> scene(const std::string& sceneId) const;
    // Forgets the scene and moves its folder to the trash, which the janitor empties.
    void remove(const std::string& sceneId);
    // The folder holding a stored scene's files.
    std::filesystem::path sceneFolder(const std::string& sceneId) const;
    // Where the scene's file uploaded as `path` is kept (NOT_FOUND for an unknown scene;
    // INVALID_ARGUMENT naming `field` when the scene has no such file).
    std::filesystem::path sceneFile(const std::string& sceneId, const std::string& path,
                                    const std::string& field) const;
    // Discards every upload in progress (shutdown).
    void discardUploads();

private:
    struct Upload;
    std::shared_ptr<Upload> claim(const std::string& uploadId); // marks it committing
    void discard(const std::string& uploadId);
    void verify(const Upload& upload) const; // complete, checksums match
    std::pair<StoredScene, std::shared_ptr<const Scene>> load(const Upload& upload) const;
    StoredScene persist(const std::string& uploadId, const Upload& upload, StoredScene s);
    StoredScene readStored(const std::filesystem::path& folder) const;
    std::optional<StoredScene> find(const std::string& sceneId) const;
    std::shared_ptr<const Scene> parse(const StoredScene& s) const; // throws DATA_LOSS
    void forget(const std::string& sceneId) const; // a scene whose files no longer load
    void janitorLoop();
    void expireUploads();
    void emptyTrash();

    std::filesystem::path root_;
    const Limits& limits_;
    Metrics& metrics_;
    mutable std::mutex mutex_;
    std::map<std::string, std::shared_ptr<Upload>> uploads_;
    mutable std::map<std::string, StoredScene> scenes_; // summaries filled in lazily
    mutable SceneCache parsed_;
    mutable uint64_t storedBytes_ = 0; // files of the stored scenes
    uint64_t uploadBytes_ = 0;         // files of the open uploads, and those being begun
    size_t beginning_ = 0;             // uploads being begun (their files created, unlocked)
    uint64_t nextUpload_ = 1, nextTrash_ = 1;
    std::condition_variable janitorWake_;
    bool stopping_ = false;
    std::thread janitor_;
};

} // namespace ls::server
