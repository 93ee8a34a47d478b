// Uploads and the content-addressed scene store; see scene_store.h.
#include "server/scene_store.h"

#include "core/sha256.h"
#include "scene/gltf_loader.h"
#include "server/api_error.h"
#include "server/durable_files.h"
#include "server/storage_error.h"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <spdlog/spdlog.h>

namespace ls::server {

namespace fs = std::filesystem;

struct SceneStore::Upload {
    fs::path folder;
    std::vector<StoredFile> files;
    std::vector<std::vector<std::pair<uint64_t, uint64_t>>> received;
    uint64_t receivedBytes = 0;
    bool committing = false; // a CommitUpload is checking it: no parts, no second commit
};

namespace {

bool isSceneFile(const std::string& path) {
    const auto dot = path.find_last_of('.');
    std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    return ext == "glb" || ext == "gltf";
}

void checkPath(const std::string& path, size_t index) {
    const std::string field = "files[" + std::to_string(index) + "].path";
    if (path.empty() || path.size() > 255 || path.front() == '/') {
        throw invalidArgument(field, "must be a relative path of 1 to 255 characters");
    }
    for (char c : path) {
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-' ||
              c == '/' || c == ' ')) {
            throw invalidArgument(field,
                                  "may hold only letters, digits, '.', '_', '-', ' ' and '/'");
        }
    }
    if (path.back() == '/' || path.find("//") != std::string::npos) {
        throw invalidArgument(field, "must not contain empty components ('//' or a trailing '/')");
    }
    for (const auto& part : fs::path(path)) {
        if (part == ".." || part == ".") {
            throw invalidArgument(field, "must not contain '.' or '..' components");
        }
    }
}

// Two paths of one upload must name two different files: neither the same path nor a file that
// another path would need as a folder ('a' and 'a/b').
void checkDistinct(const std::string& earlier, const std::string& path, size_t index) {
    const std::string field = "files[" + std::to_string(index) + "].path";
    if (earlier == path) {
        throw invalidArgument(field, "'" + path + "' is listed twice");
    }
    const auto inside = [](const std::string& folder, const std::string& p) {
        return p.size() > folder.size() && p.compare(0, folder.size(), folder) == 0 &&
               p[folder.size()] == '/';
    };
    if (inside(earlier, path) || inside(path, earlier)) {
        throw invalidArgument(field, "'" + path + "' and '" + earlier +
                                         "' cannot both be files: one is the other's folder");
    }
}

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

} // namespace

SceneStore::SceneStore(fs::path dataDir, const Limits& limits, Metrics& metrics)
    : root_(std::move(dataDir)), limits_(limits), metrics_(metrics) {
    fs::remove_all(root_ / "uploads");
    fs::create_directories(root_ / "uploads");
    fs::create_directories(root_ / "scenes");
    std::vector<fs::path> folders;
    for (const auto& entry : fs::directory_iterator(root_ / "scenes")) {
        folders.push_back(entry.path());
    }
    for (const fs::path& folder : folders) {
        try {
            StoredScene s = readStored(folder);
            scenes_.emplace(s.id, std::move(s));
        } catch (const nlohmann::json::exception& e) { // scene.json missing or cut short
            spdlog::warn("removing half-written scene folder {}: {}", folder.string(), e.what());
            fs::remove_all(folder);
        } catch (const std::exception& e) { // kept; uploading the same files again replaces it
            spdlog::warn("skipping stored scene {}: {}", folder.string(), e.what());
        }
    }
    spdlog::info("scene store {}: {} scene(s)", root_.string(), scenes_.size());
}

SceneStore::~SceneStore() {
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
    s.scene = std::make_shared<const Scene>(loadGltfFile((folder / "files" / s.name).string()));
    return s;
}

std::string SceneStore::begin(std::vector<StoredFile> files) {
    if (files.empty()) {
        throw invalidArgument("files", "an upload needs at least one file");
    }
    uint64_t total = 0;
    bool hasScene = false;
    for (size_t i = 0; i < files.size(); ++i) {
        checkPath(files[i].path, i);
        for (size_t j = 0; j < i; ++j) {
            checkDistinct(files[j].path, files[i].path, i);
        }
        const std::string& h = files[i].sha256;
        if (h.size() != 64 || h.find_first_not_of("0123456789abcdef") != std::string::npos) {
            throw invalidArgument("files[" + std::to_string(i) + "].sha256",
                                  "must be 64 lower-case hex digits");
        }
        if (files[i].size > limits_.maxUploadBytes ||
            total + files[i].size > limits_.maxUploadBytes) {
            throw limitExceeded("--max-upload-bytes", limits_.maxUploadBytes, "the upload's size");
        }
        total += files[i].size;
        hasScene = hasScene || isSceneFile(files[i].path);
    }
    if (!hasScene) {
        throw invalidArgument("files", "no .glb or .gltf file among the files");
    }
    std::lock_guard lock(mutex_);
    std::random_device random;
    const std::string id = std::to_string(nextUpload_++) + "-" + std::to_string(random());
    auto upload = std::make_shared<Upload>();
    upload->folder = root_ / "uploads" / id;
    upload->received.resize(files.size());
    try {
        for (const StoredFile& f : files) {
            const fs::path p = upload->folder / f.path;
            fs::create_directories(p.parent_path());
            createFile(p, f.size, "start the upload");
        }
    } catch (...) { // e.g. a full disk: leave nothing behind
        std::error_code ignored;
        fs::remove_all(upload->folder, ignored);
        throw;
    }
    upload->files = std::move(files);
    uploads_.emplace(id, std::move(upload));
    ++metrics_.uploadsOpen;
    return id;
}

uint64_t SceneStore::part(const std::string& uploadId, uint32_t file, uint64_t offset,
                          std::string_view data) {
    std::lock_guard lock(mutex_);
    const auto it = uploads_.find(uploadId);
    if (it == uploads_.end()) {
        throw notFound("upload '" + uploadId + "'");
    }
    Upload& u = *it->second;
    if (u.committing) {
        throw ApiError(ApiCode::FailedPrecondition, "upload '" + uploadId + "' is being committed");
    }
    if (file >= u.files.size()) {
        throw invalidArgument("file_index", std::to_string(file) + " is not a file of the upload");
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
    writeAt(u.folder / u.files[file].path, offset, data, "store the part");
    u.receivedBytes += addRange(u.received[file], offset, offset + data.size());
    return u.receivedBytes;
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
    try {
        verify(*upload);
        s = load(*upload);
    } catch (const SceneError&) {
        discard(uploadId); // complete and intact but no scene: the same bytes would fail again
        throw;
    } catch (...) {
        // Incomplete, corrupt or over a limit: the upload stays, so the client can send what is
        // missing (GetUpload lists what arrived) and commit again.
        std::lock_guard lock(mutex_);
        upload->committing = false;
        throw;
    }
    struct Discard {
        SceneStore& store;
        const std::string& id;
        ~Discard() { store.discard(id); }
    } discardAfterwards{*this, uploadId}; // stored (its files moved) or failed half-way
    return persist(uploadId, *upload, std::move(s));
}

std::shared_ptr<SceneStore::Upload> SceneStore::claim(const std::string& uploadId) {
    std::lock_guard lock(mutex_);
    const auto it = uploads_.find(uploadId);
    if (it == uploads_.end()) {
        throw notFound("upload '" + uploadId + "'");
    }
    if (it->second->committing) {
        throw ApiError(ApiCode::FailedPrecondition, "upload '" + uploadId + "' is being committed");
    }
    it->second->committing = true;
    return it->second;
}

void SceneStore::discard(const std::string& uploadId) {
    std::lock_guard lock(mutex_);
    const auto it = uploads_.find(uploadId);
    if (it == uploads_.end()) {
        return; // discarded meanwhile (shutdown)
    }
    std::error_code ignored;
    fs::remove_all(it->second->folder, ignored);
    uploads_.erase(it);
    --metrics_.uploadsOpen;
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

StoredScene SceneStore::load(const Upload& upload) const {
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
    s.scene = std::move(scene);
    s.uploadedUnixSeconds = std::chrono::duration_cast<std::chrono::seconds>(
                                std::chrono::system_clock::now().time_since_epoch())
                                .count();
    return s;
}

StoredScene SceneStore::persist(const std::string& uploadId, const Upload& upload, StoredScene s) {
    std::lock_guard lock(mutex_);
    if (const auto it = scenes_.find(s.id); it != scenes_.end()) {
        return it->second; // the same files again
    }
    const fs::path folder = root_ / "scenes" / s.id;
    const fs::path staging = root_ / "uploads" / (uploadId + ".staging");
    try {
        fs::create_directories(staging);
        fs::rename(upload.folder, staging / "files");
        writeFile(staging / "scene.json", toJson(s).dump(2) + "\n", "store the scene");
        syncTree(staging, "store the scene"); // every byte on disk before the rename shows it
        if (fs::exists(folder)) {             // a copy that did not load at start: replaced
            fs::remove_all(folder);
        }
        fs::rename(staging, folder); // atomic: a crash leaves no half-stored scene
        syncPath(folder.parent_path(), "store the scene"); // the rename itself
    } catch (...) {
        std::error_code ignored;
        fs::remove_all(staging, ignored);
        throw;
    }
    scenes_.emplace(s.id, s);
    spdlog::info("stored scene {} ({}, {} triangles)", s.id, s.name, s.scene->triangleCount());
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
    std::lock_guard lock(mutex_);
    std::vector<StoredScene> out;
    for (const auto& [id, s] : scenes_) {
        out.push_back(s);
    }
    std::sort(out.begin(), out.end(), [](const StoredScene& a, const StoredScene& b) {
        return a.uploadedUnixSeconds != b.uploadedUnixSeconds
                   ? a.uploadedUnixSeconds > b.uploadedUnixSeconds
                   : a.id < b.id;
    });
    return out;
}

StoredScene SceneStore::get(const std::string& sceneId) const {
    std::lock_guard lock(mutex_);
    const auto it = scenes_.find(sceneId);
    if (it == scenes_.end()) {
        throw notFound("scene '" + sceneId + "'");
    }
    return it->second;
}

void SceneStore::remove(const std::string& sceneId) {
    std::lock_guard lock(mutex_);
    if (scenes_.erase(sceneId) == 0) {
        throw notFound("scene '" + sceneId + "'");
    }
    fs::remove_all(root_ / "scenes" / sceneId);
}

fs::path SceneStore::sceneFolder(const std::string& sceneId) const {
    get(sceneId);
    return root_ / "scenes" / sceneId / "files";
}

void SceneStore::discardUploads() {
    std::lock_guard lock(mutex_);
    for (const auto& [id, upload] : uploads_) {
        std::error_code ignored;
        fs::remove_all(upload->folder, ignored);
    }
    metrics_.uploadsOpen -= int64_t(uploads_.size());
    uploads_.clear();
}

} // namespace ls::server
