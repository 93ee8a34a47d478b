// The scene library: chunked, resumable, checksummed uploads (begin -> parts -> commit) and the
// content-addressed store of validated scenes in the data directory, which survives restarts:
//   DATA/scenes/<scene id>/files/...   the uploaded files, as uploaded
//   DATA/scenes/<scene id>/scene.json  name, files (path, size, SHA-256), upload time
//   DATA/uploads/<upload id>/...       uploads in progress (discarded on restart and shutdown)
// The scene id is the SHA-256 of the files' paths and checksums, so uploading the same files
// twice gives the same scene. A scene is written in a staging folder, fsynced (files, scene.json,
// folders) and renamed into place, so a crash leaves it either whole or absent. Thread-safe.
#pragma once

#include "scene/scene.h"
#include "server/metrics.h"
#include "server/options.h"

#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

namespace ls::server {

struct StoredFile {
    std::string path; // relative, '/'-separated
    uint64_t size = 0;
    std::string sha256; // lower-case hex
};

struct StoredScene {
    std::string id;
    std::string name; // the scene file's path
    std::vector<StoredFile> files;
    int64_t uploadedUnixSeconds = 0;
    std::shared_ptr<const Scene> scene;
};

struct UploadProgress {
    std::string id;
    std::vector<StoredFile> files;
    std::vector<std::vector<std::pair<uint64_t, uint64_t>>> received; // [start, end) per file
};

class SceneStore {
public:
    static constexpr uint32_t kMaxPartBytes = 1u << 20;

    // Creates the folders, discards unfinished uploads and reads every stored scene back: a folder
    // whose scene.json is missing or cut short (a crash while storing) is removed; a scene that no
    // longer loads is logged and skipped, and uploading its files again replaces it.
    SceneStore(std::filesystem::path dataDir, const Limits& limits, Metrics& metrics);
    ~SceneStore();

    // Throws ApiError: INVALID_ARGUMENT for bad paths/sizes/checksums, RESOURCE_EXHAUSTED over
    // --max-upload-bytes.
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
    void remove(const std::string& sceneId);
    // The folder holding a stored scene's files.
    std::filesystem::path sceneFolder(const std::string& sceneId) const;
    // Discards every upload in progress (shutdown).
    void discardUploads();

private:
    struct Upload;
    std::shared_ptr<Upload> claim(const std::string& uploadId); // marks it committing
    void discard(const std::string& uploadId);
    void verify(const Upload& upload) const; // complete, checksums match
    StoredScene load(const Upload& upload) const;
    StoredScene persist(const std::string& uploadId, const Upload& upload, StoredScene s);
    StoredScene readStored(const std::filesystem::path& folder) const;

    std::filesystem::path root_;
    const Limits& limits_;
    Metrics& metrics_;
    mutable std::mutex mutex_;
    std::map<std::string, std::shared_ptr<Upload>> uploads_;
    std::map<std::string, StoredScene> scenes_;
    uint64_t nextUpload_ = 1;
};

} // namespace ls::server
