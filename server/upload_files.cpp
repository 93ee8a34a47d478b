// Checks of an upload's file list; see upload_files.h.
#include "server/upload_files.h"

#include "server/api_error.h"

#include <algorithm>
#include <filesystem>
#include <map>

namespace ls::server {

namespace {

std::string pathField(size_t index) {
    return "files[" + std::to_string(index) + "].path";
}

void checkPath(const std::string& path, size_t index) {
    if (path.empty() || path.size() > 255 || path.front() == '/') {
        throw invalidArgument(pathField(index), "must be a relative path of 1 to 255 characters");
    }
    for (char c : path) {
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-' ||
              c == '/' || c == ' ')) {
            throw invalidArgument(pathField(index),
                                  "may hold only letters, digits, '.', '_', '-', ' ' and '/'");
        }
    }
    if (path.back() == '/' || path.find("//") != std::string::npos) {
        throw invalidArgument(pathField(index),
                              "must not contain empty components ('//' or a trailing '/')");
    }
    for (const auto& part : std::filesystem::path(path)) {
        if (part == ".." || part == ".") {
            throw invalidArgument(pathField(index), "must not contain '.' or '..' components");
        }
    }
}

// Every path must name its own file: no path twice, and no file that another path needs as a
// folder ('a' and 'a/b'). Each path's folders are looked up among the files: O(n log n).
void checkDistinct(const std::vector<StoredFile>& files) {
    std::map<std::string, size_t> index;
    for (size_t i = 0; i < files.size(); ++i) {
        if (!index.emplace(files[i].path, i).second) {
            throw invalidArgument(pathField(i), "'" + files[i].path + "' is listed twice");
        }
    }
    for (size_t i = 0; i < files.size(); ++i) {
        const std::string& path = files[i].path;
        for (auto slash = path.find('/'); slash != std::string::npos;
             slash = path.find('/', slash + 1)) {
            const auto folder = index.find(path.substr(0, slash));
            if (folder != index.end()) {
                throw invalidArgument(pathField(std::max(i, folder->second)),
                                      "'" + path + "' and '" + folder->first +
                                          "' cannot both be files: one is the other's folder");
            }
        }
    }
}

} // namespace

bool isSceneFile(const std::string& path) {
    const auto dot = path.find_last_of('.');
    std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    return ext == "glb" || ext == "gltf";
}

uint64_t checkUploadFiles(const std::vector<StoredFile>& files, const Limits& limits) {
    if (files.empty()) {
        throw invalidArgument("files", "an upload needs at least one file");
    }
    if (files.size() > limits.maxUploadFiles) {
        throw limitExceeded("--max-upload-files", limits.maxUploadFiles,
                            "the upload's " + std::to_string(files.size()) + " files");
    }
    uint64_t total = 0;
    bool hasScene = false;
    for (size_t i = 0; i < files.size(); ++i) {
        checkPath(files[i].path, i);
        const std::string& h = files[i].sha256;
        if (h.size() != 64 || h.find_first_not_of("0123456789abcdef") != std::string::npos) {
            throw invalidArgument("files[" + std::to_string(i) + "].sha256",
                                  "must be 64 lower-case hex digits");
        }
        if (files[i].size > limits.maxUploadBytes ||
            total + files[i].size > limits.maxUploadBytes) {
            throw limitExceeded("--max-upload-bytes", limits.maxUploadBytes, "the upload's size");
        }
        total += files[i].size;
        hasScene = hasScene || isSceneFile(files[i].path);
    }
    checkDistinct(files);
    if (!hasScene) {
        throw invalidArgument("files", "no .glb or .gltf file among the files");
    }
    return total;
}

} // namespace ls::server
