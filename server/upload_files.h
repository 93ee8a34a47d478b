// The files an upload lists, checked before anything is written: safe relative paths, no path
// listed twice or used both as a file and as a folder, well-formed checksums, one scene file
// (.glb/.gltf), and the per-upload limits (--max-upload-files, --max-upload-bytes).
#pragma once

#include "server/options.h"

#include <cstdint>
#include <string>
#include <vector>

namespace ls::server {

struct StoredFile {
    std::string path; // relative, '/'-separated
    uint64_t size = 0;
    std::string sha256; // lower-case hex
};

// Whether the path names a scene file (.glb or .gltf, any case).
bool isSceneFile(const std::string& path);

// Throws ApiError: INVALID_ARGUMENT naming files[i].path or .sha256, RESOURCE_EXHAUSTED naming
// --max-upload-files or --max-upload-bytes. Returns the upload's bytes, all files together.
// O(n log n) in the number of files.
uint64_t checkUploadFiles(const std::vector<StoredFile>& files, const Limits& limits);

} // namespace ls::server
