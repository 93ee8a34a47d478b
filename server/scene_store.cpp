// Uploads and the content-addressed scene store; see scene_store.h.
#include "server/scene_store.h"

#include "core/sha256.h"
#include "core/thread_name.h"
#include "scene/gltf_loader.h"
#include "server/api_error.h"
#include "server/convert.h"
#include "server/durable_files.h"
#include "server/storage_error.h"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <spdlog/spdlog.h>

namespace ls::server {

namespace fs = std::filesystem;

struct SceneStore::Upload {
    fs::path folder;
    std::vector<StoredFile> files;
    std::vector<std::vector<std::pair<uint64_t, uint64_t>>> received;
    uint64_t receivedBytes = 0;
    uint64_t bytes = 0; // all files, as listed at begin (counted against --max-store-bytes)
    std::chrono::steady_clock::time_point lastPart;
    int writing = 0;         // parts being written now (unlocked)
    bool committing = false; // a CommitUpload is checking it: no parts, no second commit
};

namespace {

// Merges [start, end) into sorted, disjoint ranges; returns the bytes newly covered.
uint64_t addRange(std::vector<std::pair<uint64_t, uint64_t>>& ranges, uint64_t start,
                  uint64_t end) {
    uint64_t before = 0;
    for (const auto& [a, b] : ranges) {
        before += b - a;
    }
    ranges.emplace_back(start, end);
    std::sort(ranges.begin(), ranges.end());
    std::vector<std::pair<uint64_t, uint64_t>> merged;
    for (const auto& r : ranges) {
        if (!merged.empty() && r.first <= merged.back().second) {
            merged.back().second = std::max(merged.back().second, r.second);
        } else {
            merged.push_back(r);
        }
    }
    ranges = std::move(merged);
    uint64_t after = 0;
    for (const auto& [a, b] : ranges) {
        after += b - a;
    }
    return after - before;
}

std::string readAll(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Loads an uploaded scene; the loader's errors name the file as uploaded, not the server's folder.
Scene loadUploaded(const fs::path& folder, const std::string& name) {
    try {
        return loadGltfFile((folder / name).string());
    } catch (const SceneError& e) {
        std::string message = e.what();
        const std::string prefix = (folder / "").string();
        for (auto at = message.find(prefix); at != std::string::npos; at = message.find(prefix)) {
            message.erase(at, prefix.size());
        }
        throw SceneError(message);
    }
}

std::string contentAddress(const std::vector<StoredFile>& files) {
    Sha256 h;
    for (const StoredFile& f : files) {
        h.update(f.path);
        h.update(std::string_view("\0", 1));
        h.update(f.sha256);
        h.update(std::string_view("\0", 1));
    }
    return h.hex();
}

nlohmann::json toJson(const StoredScene& s) {
    nlohmann::json files = nlohmann::json::array();
    for (const StoredFile& f : s.files) {
        files.push_back({{"path", f.path}, {"size", f.size}, {"sha256", f.sha256}});
    }
    return {{"id", s.id},
            {"name", s.name},
            {"files", files},
            {"uploaded_unix_seconds", s.uploadedUnixSeconds}};
}

uint64_t bytesOf(const std::vector<StoredFile>& files) {
    uint64_t bytes = 0;
    for (const StoredFile& f : files) {
        bytes += f.size;
    }
    return bytes;
}

void removeFolders(const std::vector<fs::path>& folders) {
    for (const fs::path& folder : folders) {
        std::error_code ignored;
        fs::remove_all(folder, ignored);
    }
}

} // namespace

SceneStore::SceneStore(fs::path dataDir, const Limits& limits, Metrics& metrics)
    : root_(std::move(dataDir)), limits_(limits), metrics_(metrics), parsed_(limits.sceneCache) {
    fs::remove_all(root_ / "uploads");
    fs::remove_all(root_ / "trash");
    fs::create_directories(root_ / "uploads");
    fs::create_directories(root_ / "trash");
    fs::create_directories(root_ / "scenes");
    std::vector<fs::path> folders;
    for (const auto& entry : fs::directory_iterator(root_ / "scenes")) {
        folders.push_back(entry.path());
    }
    for (const fs::path& folder : folders) {
        try {
            StoredScene s = readStored(folder);
            storedBytes_ += bytesOf(s.files);
            scenes_.emplace(s.id, std::move(s));
        } catch (const nlohmann::json::exception& e) { // scene.json missing or cut short
            spdlog::warn("removing half-written scene folder {}: {}", folder.string(), e.what());
            fs::remove_all(folder);
        } catch (const std::exception& e) { // kept; uploading the same files again replaces it
            spdlog::warn("skipping stored scene {}: {}", folder.string(), e.what());
        }
    }
    spdlog::info("scene store {}: {} scene(s), {} bytes", root_.string(), scenes_.size(),
                 storedBytes_);
    janitor_ = std::thread([this] {
        nameThisThread("ls-janitor");
        janitorLoop();
    });
}

SceneStore::~SceneStore() {
    {
        std::lock_guard lock(mutex_);
        stopping_ = true;
    }
    janitorWake_.notify_all();
    janitor_.join();
    discardUploads();
}

StoredScene SceneStore::readStored(const fs::path& folder) const {
    const auto meta = nlohmann::json::parse(readAll(folder / "scene.json"));
    StoredScene s;
    s.id = meta.at("id").get<std::string>();
    s.name = meta.at("name").get<std::string>();
    s.uploadedUnixSeconds = meta.at("uploaded_unix_seconds").get<int64_t>();
    for (const auto& f : meta.at("files")) {
        s.files.push_back({f.at("path").get<std::string>(), f.at("size").get<uint64_t>(),
                           f.at("sha256").get<std::string>()});
    }
    // A size check, not a parse: starting stays fast however many scenes are stored.
    for (const StoredFile& f : s.files) {
        const uint64_t size = fs::file_size(folder / "files" / f.path);
        if (size != f.size) {
            throw std::runtime_error(f.path + " has " + std::to_string(size) + " bytes, not the " +
                                     std::to_string(f.size) + " stored");
        }
    }
    // A store from before summaries has none: made when the scene is first asked for.
    if (auto summary = std::make_shared<pb::SceneInfo>();
        fs::exists(folder / "summary.binpb") &&
        summary->ParseFromString(readAll(folder / "summary.binpb"))) {
        s.summary = std::move(summary);
    }
    return s;
}

std::string SceneStore::begin(std::vector<StoredFile> files) {
    const uint64_t total = checkUploadFiles(files, limits_);
    std::string id;
    {
        std::lock_guard lock(mutex_);
        if (uploads_.size() + beginning_ >= limits_.maxOpenUploads) {
            throw limitExceeded("--max-open-uploads", limits_.maxOpenUploads,
                                "the number of uploads in progress");
        }
        if (storedBytes_ + uploadBytes_ + total > limits_.maxStoreBytes) {
            throw limitExceeded("--max-store-bytes", limits_.maxStoreBytes,
                                "the stored scenes and uploads in progress with this upload's " +
                                    std::to_string(total) + " bytes");
        }
        ++beginning_;
        uploadBytes_ += total;
        std::random_device random;
        id = std::to_string(nextUpload_++) + "-" + std::to_string(random());
    }
    auto upload = std::make_shared<Upload>();
    upload->folder = root_ / "uploads" / id;
    upload->received.resize(files.size());
    upload->bytes = total;
    try {
        for (const StoredFile& f : files) {
            const fs::path p = upload->folder / f.path;
            fs::create_directories(p.parent_path());
            createFile(p, f.size, "start the upload");
        }
    } catch (...) { // e.g. a full disk: leave nothing behind
        removeFolders({upload->folder});
        std::lock_guard lock(mutex_);
        --beginning_;
        uploadBytes_ -= total;
        throw;
    }
    upload->files = std::move(files);
    upload->lastPart = std::chrono::steady_clock::now();
    std::lock_guard lock(mutex_);
    --beginning_;
    uploads_.emplace(id, std::move(upload));
    ++metrics_.uploadsOpen;
    return id;
}

uint64_t SceneStore::part(const std::string& uploadId, uint32_t file, uint64_t offset,
                          std::string_view data) {
    std::shared_ptr<Upload> upload;
    {
        std::lock_guard lock(mutex_);
        const auto it = uploads_.find(uploadId);
        if (it == uploads_.end()) {
            throw notFound("upload '" + uploadId + "'");
        }
        const Upload& u = *it->second;
        if (u.committing) {
            throw ApiError(ApiCode::FailedPrecondition,
                           "upload '" + uploadId + "' is being committed");
        }
        if (file >= u.files.size()) {
            throw invalidArgument("file_index",
                                  std::to_string(file) + " is not a file of the upload");
        }
        if (data.empty() || data.size() > kMaxPartBytes) {
            throw invalidArgument("data",
                                  "a part holds 1 to " + std::to_string(kMaxPartBytes) + " bytes");
        }
        if (offset > u.files[file].size || data.size() > u.files[file].size - offset) {
            throw invalidArgument("offset", "part [" + std::to_string(offset) + ", " +
                                                std::to_string(offset + data.size()) +
                                                ") lies outside the file's " +
                                                std::to_string(u.files[file].size) + " bytes");
        }
        upload = it->second;
        ++upload->writing; // no commit and no expiry until the bytes are in
    }
    struct Written {
        const SceneStore& store;
        Upload& upload;
        ~Written() {
            std::lock_guard lock(store.mutex_);
            --upload.writing;
            upload.lastPart = std::chrono::steady_clock::now();
        }
    };
    Written written{*this, *upload};
    writeAt(upload->folder / upload->files[file].path, offset, data, "store the part");
    std::lock_guard lock(mutex_);
    upload->receivedBytes += addRange(upload->received[file], offset, offset + data.size());
    return upload->receivedBytes;
}

UploadProgress SceneStore::progress(const std::string& uploadId) const {
    std::lock_guard lock(mutex_);
    const auto it = uploads_.find(uploadId);
    if (it == uploads_.end()) {
        throw notFound("upload '" + uploadId + "'");
    }
    return {uploadId, it->second->files, it->second->received};
}

StoredScene SceneStore::commit(const std::string& uploadId) {
    const std::shared_ptr<Upload> upload = claim(uploadId);
    StoredScene s;
    std::shared_ptr<const Scene> scene;
    try {
        verify(*upload);
        std::tie(s, scene) = load(*upload);
    } catch (const SceneError&) {
        discard(uploadId); // complete and intact but no scene: the same bytes would fail again
        throw;
    } catch (...) {
        // Incomplete, corrupt or over a limit: the upload stays, so the client can send what is
        // missing (GetUpload lists what arrived) and commit again.
        std::lock_guard lock(mutex_);
        upload->committing = false;
        upload->lastPart = std::chrono::steady_clock::now();
        throw;
    }
    struct Discard {
        SceneStore& store;
        const std::string& id;
        ~Discard() { store.discard(id); }
    } discardAfterwards{*this, uploadId}; // stored (its files moved) or failed half-way
    s = persist(uploadId, *upload, std::move(s));
    parsed_.put(s.id, std::move(scene));
    return s;
}

std::shared_ptr<SceneStore::Upload> SceneStore::claim(const std::string& uploadId) {
    std::lock_guard lock(mutex_);
    const auto it = uploads_.find(uploadId);
    if (it == uploads_.end()) {
        throw notFound("upload '" + uploadId + "'");
    }
    if (it->second->committing || it->second->writing > 0) {
        throw ApiError(ApiCode::FailedPrecondition,
                       "upload '" + uploadId +
                           (it->second->committing ? "' is being committed"
                                                   : "' has parts being written; commit again"));
    }
    it->second->committing = true;
    return it->second;
}

void SceneStore::discard(const std::string& uploadId) {
    fs::path folder;
    {
        std::lock_guard lock(mutex_);
        const auto it = uploads_.find(uploadId);
        if (it == uploads_.end()) {
            return; // discarded meanwhile (shutdown)
        }
        folder = it->second->folder;
        uploadBytes_ -= it->second->bytes;
        uploads_.erase(it);
        --metrics_.uploadsOpen;
    }
    removeFolders({folder});
}

void SceneStore::verify(const Upload& upload) const {
    for (size_t i = 0; i < upload.files.size(); ++i) {
        const StoredFile& f = upload.files[i];
        const auto& r = upload.received[i];
        const bool complete =
            f.size == 0 || (r.size() == 1 && r[0].first == 0 && r[0].second == f.size);
        if (!complete) {
            throw ApiError(ApiCode::FailedPrecondition,
                           "upload incomplete: " + f.path + " has not received all its " +
                               std::to_string(f.size) + " bytes (GetUpload lists what arrived)");
        }
        if (sha256Hex(readAll(upload.folder / f.path)) != f.sha256) {
            throw ApiError(ApiCode::DataLoss,
                           f.path + ": SHA-256 of the received bytes does not match the checksum "
                                    "given at BeginUpload; send the file's parts again");
        }
    }
}

std::pair<StoredScene, std::shared_ptr<const Scene>> SceneStore::load(const Upload& upload) const {
    StoredScene s;
    s.files = upload.files;
    s.id = contentAddress(s.files);
    s.name = std::find_if(s.files.begin(), s.files.end(), [](const StoredFile& f) {
                 return isSceneFile(f.path);
             })->path;
    auto scene = std::make_shared<Scene>(loadUploaded(upload.folder, s.name));
    scene->source = s.name;
    if (scene->triangleCount() > limits_.maxTriangles) {
        throw limitExceeded("--max-triangles", limits_.maxTriangles,
                            "the scene's " + std::to_string(scene->triangleCount()) + " triangles");
    }
    s.summary = std::make_shared<const pb::SceneInfo>(sceneSummary(*scene));
    s.uploadedUnixSeconds = std::chrono::duration_cast<std::chrono::seconds>(
                                std::chrono::system_clock::now().time_since_epoch())
                                .count();
    return {std::move(s), std::move(scene)};
}

StoredScene SceneStore::persist(const std::string& uploadId, const Upload& upload, StoredScene s) {
    if (auto stored = find(s.id)) {
        return *stored; // the same files again
    }
    const fs::path folder = root_ / "scenes" / s.id;
    const fs::path staging = root_ / "uploads" / (uploadId + ".staging");
    try {
        // Written and synced unlocked: every byte is on disk before the rename shows it.
        fs::create_directories(staging);
        fs::rename(upload.folder, staging / "files");
        writeFile(staging / "scene.json", toJson(s).dump(2) + "\n", "store the scene");
        writeFile(staging / "summary.binpb", s.summary->SerializeAsString(), "store the scene");
        syncTree(staging, "store the scene");
        std::unique_lock lock(mutex_);
        if (const auto it = scenes_.find(s.id); it != scenes_.end()) {
            StoredScene stored = it->second; // stored meanwhile by a commit of the same files
            lock.unlock();
            removeFolders({staging});
            return stored;
        }
        if (fs::exists(folder)) { // a copy that did not load: replaced
            fs::rename(folder, root_ / "trash" / (s.id + "-" + std::to_string(nextTrash_++)));
        }
        fs::rename(staging, folder); // atomic: a crash leaves no half-stored scene
        scenes_.emplace(s.id, s);
        storedBytes_ += bytesOf(s.files);
    } catch (...) {
        removeFolders({staging});
        throw;
    }
    syncPath(folder.parent_path(), "store the scene"); // the rename itself
    spdlog::info("stored scene {} ({}, {} triangles)", s.id, s.name, s.summary->triangles());
    return s;
}

StoredScene SceneStore::importFile(const std::string& path, std::string_view bytes) {
    const std::string id = begin({{path, bytes.size(), sha256Hex(bytes)}});
    for (uint64_t offset = 0; offset < bytes.size(); offset += kMaxPartBytes) {
        part(id, 0, offset, bytes.substr(offset, kMaxPartBytes));
    }
    return commit(id);
}

std::vector<StoredScene> SceneStore::list() const {
    std::vector<StoredScene> all;
    {
        std::lock_guard lock(mutex_);
        for (const auto& [id, s] : scenes_) {
            all.push_back(s);
        }
    }
    std::vector<StoredScene> out;
    for (StoredScene& s : all) {
        try {
            out.push_back(s.summary ? std::move(s) : get(s.id));
        } catch (const ApiError&) { // deleted meanwhile, or its files no longer load
        }
    }
    std::sort(out.begin(), out.end(), [](const StoredScene& a, const StoredScene& b) {
        return a.uploadedUnixSeconds != b.uploadedUnixSeconds
                   ? a.uploadedUnixSeconds > b.uploadedUnixSeconds
                   : a.id < b.id;
    });
    return out;
}

std::optional<StoredScene> SceneStore::find(const std::string& sceneId) const {
    std::lock_guard lock(mutex_);
    const auto it = scenes_.find(sceneId);
    return it == scenes_.end() ? std::nullopt : std::optional(it->second);
}

StoredScene SceneStore::get(const std::string& sceneId) const {
    if (auto s = find(sceneId); s && s->summary) {
        return *s;
    }
    // Stored before summaries were kept: parsed once, and its summary remembered.
    auto summary = std::make_shared<const pb::SceneInfo>(sceneSummary(*scene(sceneId)));
    std::lock_guard lock(mutex_);
    const auto it = scenes_.find(sceneId);
    if (it == scenes_.end()) {
        throw notFound("scene '" + sceneId + "'");
    }
    it->second.summary = std::move(summary);
    return it->second;
}

std::shared_ptr<const Scene> SceneStore::scene(const std::string& sceneId) const {
    const auto s = find(sceneId);
    if (!s) {
        throw notFound("scene '" + sceneId + "'");
    }
    if (auto cached = parsed_.find(sceneId)) {
        return cached;
    }
    auto scene = parse(*s);
    parsed_.put(sceneId, scene);
    return scene;
}

std::shared_ptr<const Scene> SceneStore::parse(const StoredScene& s) const {
    try {
        auto scene =
            std::make_shared<Scene>(loadUploaded(root_ / "scenes" / s.id / "files", s.name));
        scene->source = s.name;
        return scene;
    } catch (const SceneError& e) {
        spdlog::error("stored scene {} no longer loads, dropping it: {}", s.id, e.what());
        forget(s.id);
        throw ApiError(ApiCode::DataLoss, "stored scene '" + s.id + "' no longer loads (" +
                                              e.what() + "); upload its files again");
    }
}

void SceneStore::forget(const std::string& sceneId) const {
    std::lock_guard lock(mutex_);
    if (const auto it = scenes_.find(sceneId); it != scenes_.end()) {
        storedBytes_ -= bytesOf(it->second.files);
        scenes_.erase(it);
    }
}

void SceneStore::remove(const std::string& sceneId) {
    {
        std::lock_guard lock(mutex_);
        const auto it = scenes_.find(sceneId);
        if (it == scenes_.end()) {
            throw notFound("scene '" + sceneId + "'");
        }
        fs::rename(root_ / "scenes" / sceneId,
                   root_ / "trash" / (sceneId + "-" + std::to_string(nextTrash_++)));
        storedBytes_ -= bytesOf(it->second.files);
        scenes_.erase(it);
    }
    parsed_.erase(sceneId);
    janitorWake_.notify_all(); // the files go on the janitor's thread, not the caller's
}

fs::path SceneStore::sceneFolder(const std::string& sceneId) const {
    std::lock_guard lock(mutex_);
    if (scenes_.count(sceneId) == 0) {
        throw notFound("scene '" + sceneId + "'");
    }
    return root_ / "scenes" / sceneId / "files";
}

fs::path SceneStore::sceneFile(const std::string& sceneId, const std::string& path,
                               const std::string& field) const {
    const StoredScene scene = get(sceneId);
    for (const StoredFile& f : scene.files) {
        if (f.path == path) {
            return sceneFolder(sceneId) / f.path; // stored paths were checked at upload
        }
    }
    throw invalidArgument(field, "'" + path + "' is not one of the scene's files (upload it " +
                                     "with the scene)");
}

void SceneStore::discardUploads() {
    std::vector<fs::path> folders;
    {
        std::lock_guard lock(mutex_);
        for (const auto& [id, upload] : uploads_) {
            folders.push_back(upload->folder);
            uploadBytes_ -= upload->bytes;
        }
        metrics_.uploadsOpen -= int64_t(uploads_.size());
        uploads_.clear();
    }
    removeFolders(folders);
}

void SceneStore::janitorLoop() {
    const auto interval =
        std::chrono::duration<double>(std::clamp(limits_.uploadExpirySeconds / 4, 0.05, 1.0));
    std::unique_lock lock(mutex_);
    while (!stopping_) {
        janitorWake_.wait_for(lock, interval);
        if (stopping_) {
            break;
        }
        lock.unlock();
        expireUploads();
        emptyTrash();
        lock.lock();
    }
}

void SceneStore::expireUploads() {
    const auto now = std::chrono::steady_clock::now();
    const std::chrono::duration<double> expiry(limits_.uploadExpirySeconds);
    std::vector<fs::path> folders;
    {
        std::lock_guard lock(mutex_);
        for (auto it = uploads_.begin(); it != uploads_.end();) {
            const Upload& u = *it->second;
            if (u.committing || u.writing > 0 || now - u.lastPart < expiry) {
                ++it;
                continue;
            }
            spdlog::info("upload {} expired: no part for {:.0f} s (--upload-expiry)", it->first,
                         limits_.uploadExpirySeconds);
            folders.push_back(u.folder);
            uploadBytes_ -= u.bytes;
            --metrics_.uploadsOpen;
            it = uploads_.erase(it);
        }
    }
    removeFolders(folders);
}

void SceneStore::emptyTrash() {
    std::vector<fs::path> folders;
    std::error_code ignored;
    for (const auto& entry : fs::directory_iterator(root_ / "trash", ignored)) {
        folders.push_back(entry.path());
    }
    removeFolders(folders);
}

} // namespace ls::server
