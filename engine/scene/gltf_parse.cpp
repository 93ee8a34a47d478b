// Container validation and the tinygltf call; see gltf_parse.h.
#include "scene/gltf_parse.h"

#include <bit>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <limits>
#include <string_view>
#include <utility>

namespace ls::gltf {

static_assert(std::endian::native == std::endian::little, "glTF data is little-endian");

namespace {

constexpr size_t kMaxJsonDepth = 256;
constexpr uint64_t kMaxInputBytes = std::numeric_limits<uint32_t>::max(); // tinygltf's limit
constexpr uint32_t kChunkJson = 0x4E4F534A;                               // "JSON"

uint32_t readU32(std::span<const uint8_t> bytes, size_t offset) {
    uint32_t value = 0;
    std::memcpy(&value, bytes.data() + offset, sizeof value);
    return value;
}

struct Container {
    std::span<const uint8_t> file; // what tinygltf gets
    std::span<const uint8_t> json;
};

// Checks the GLB header and chunk bounds. tinygltf 2.7 checks most of this, but its BIN chunk
// bound forgets the 8-byte chunk header, so it could read past the end of the input.
Container validateGlb(std::span<const uint8_t> bytes, const Diagnostics& diag) {
    if (bytes.size() < 20) {
        diag.fail(
            fmt::format("truncated GLB: {} bytes, fewer than the 20-byte header", bytes.size()));
    }
    if (const uint32_t version = readU32(bytes, 4); version != 2) {
        diag.fail(fmt::format("unsupported GLB version {} (only 2 is supported)", version));
    }
    const uint32_t length = readU32(bytes, 8);
    if (length > bytes.size()) {
        diag.fail(fmt::format("truncated GLB: the header declares {} bytes but only {} are present",
                              length, bytes.size()));
    }
    const uint32_t jsonLength = readU32(bytes, 12);
    if (readU32(bytes, 16) != kChunkJson || jsonLength == 0) {
        diag.fail("invalid GLB: the first chunk is not a non-empty JSON chunk");
    }
    const uint64_t jsonEnd = 20ull + jsonLength;
    if (jsonEnd > length) {
        diag.fail(fmt::format("truncated GLB: the JSON chunk ({} bytes) ends past the declared "
                              "length of {} bytes",
                              jsonLength, length));
    }
    if (jsonEnd < length) {
        if (jsonEnd + 8 > length || jsonEnd + 8 + readU32(bytes, jsonEnd) > length) {
            diag.fail(fmt::format("truncated GLB: the chunk after the JSON chunk ends past the "
                                  "declared length of {} bytes",
                                  length));
        }
    }
    return {bytes.first(length), bytes.subspan(20, jsonLength)};
}

// tinygltf converts extensions and extras to tinygltf::Value recursively: bound the nesting.
void checkJsonDepth(std::span<const uint8_t> json, const Diagnostics& diag) {
    size_t depth = 0;
    bool inString = false;
    bool escaped = false;
    for (const uint8_t c : json) {
        if (escaped) {
            escaped = false;
        } else if (inString) {
            escaped = c == '\\';
            inString = c != '"';
        } else if (c == '"') {
            inString = true;
        } else if (c == '{' || c == '[') {
            if (++depth > kMaxJsonDepth) {
                diag.fail(fmt::format("JSON nested deeper than {} levels", kMaxJsonDepth));
            }
        } else if ((c == '}' || c == ']') && depth > 0) {
            --depth;
        }
    }
}

// File access for tinygltf: only paths inside the base directory are read.
struct FileAccess {
    std::string prefix;    // base directory with a trailing '/'; empty: no external files
    std::string failedUri; // the first external file that could not be read
    std::string failure;   // why, as a message

    void record(const std::string& uri, std::string message) {
        if (failedUri.empty()) {
            failedUri = uri;
            failure = std::move(message);
        }
    }
    void refuse(const std::string& uri, std::string_view reason) {
        record(uri, fmt::format("external file '{}' refused: {}", uri, reason));
    }
};

// True when the relative URI path `uri` stays below its base directory.
bool staysInside(const std::string& uri) {
    const std::filesystem::path normal = std::filesystem::path(uri).lexically_normal();
    return !normal.empty() && normal.is_relative() && *normal.begin() != "..";
}

// tinygltf looks for `<baseDir>/<uri>`, then `./<uri>` (the current directory, never allowed).
bool fileExists(const std::string& path, void* user) {
    auto& access = *static_cast<FileAccess*>(user);
    if (access.prefix.empty()) {
        access.refuse(path, "no base directory was given for external files");
        return false;
    }
    if (!path.starts_with(access.prefix)) {
        return false;
    }
    const std::string uri = path.substr(access.prefix.size());
    if (!staysInside(uri)) {
        access.refuse(uri, "it lies outside the base directory");
        return false;
    }
    return true; // existence is left to readWholeFile, which can say why a file is unreadable
}

std::string keepPath(const std::string& path, void*) {
    return path;
}

bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                   void* user) {
    auto& access = *static_cast<FileAccess*>(user);
    std::string reason;
    if (readFile(path, *out, reason)) {
        return true;
    }
    access.record(path.substr(access.prefix.size()),
                  fmt::format("cannot read external file '{}': {}", path, reason));
    *err = reason;
    return false;
}

// tinygltf calls this for every image. URI images come with their bytes, kept for gltf_image.h.
// For bufferView images it passes an unchecked pointer into the buffer, which is not read here:
// gltf_image.h reads those from the validated bufferView.
bool keepEncodedImage(tinygltf::Image* image, int, std::string*, std::string*, int, int,
                      const unsigned char* bytes, int size, void*) {
    if (image->bufferView < 0 && bytes != nullptr && size > 0) {
        image->image.assign(bytes, bytes + size);
        image->as_is = true;
    }
    return true;
}

} // namespace

bool isGlb(std::span<const uint8_t> bytes) {
    return bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
}

bool readFile(const std::string& path, std::vector<uint8_t>& out, std::string& reason) {
    std::error_code error;
    const auto status = std::filesystem::status(path, error);
    if (error || !std::filesystem::is_regular_file(status)) {
        reason = error ? error.message() : "not a regular file";
        return false;
    }
    const uintmax_t size = std::filesystem::file_size(path, error);
    if (error || size > kMaxInputBytes) {
        reason = error ? error.message() : "larger than 4 GiB";
        return false;
    }
    std::ifstream in(path, std::ios::binary);
    out.resize(size);
    if (!in.read(reinterpret_cast<char*>(out.data()), static_cast<std::streamsize>(size))) {
        reason = std::strerror(errno);
        return false;
    }
    return true;
}

tinygltf::Model parseGltf(std::span<const uint8_t> bytes, const std::string& baseDir,
                          const Diagnostics& diag) {
    if (bytes.empty()) {
        diag.fail("empty input");
    }
    if (bytes.size() > kMaxInputBytes) {
        diag.fail("input larger than 4 GiB");
    }
    const bool glb = isGlb(bytes);
    const Container container = glb ? validateGlb(bytes, diag) : Container{bytes, bytes};
    checkJsonDepth(container.json, diag);

    FileAccess access;
    if (!baseDir.empty()) {
        access.prefix = baseDir.ends_with('/') ? baseDir : baseDir + '/';
    }
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(&keepEncodedImage, nullptr);
    loader.SetFsCallbacks({&fileExists, &keepPath, &readWholeFile, nullptr, &access});

    tinygltf::Model model;
    std::string err;
    std::string warn; // only about images, which gltf_image.h reports itself
    bool ok = false;
    try {
        const auto size = static_cast<unsigned int>(container.file.size());
        ok = glb ? loader.LoadBinaryFromMemory(&model, &err, &warn, container.file.data(), size,
                                               baseDir)
                 : loader.LoadASCIIFromString(&model, &err, &warn,
                                              reinterpret_cast<const char*>(container.file.data()),
                                              size, baseDir);
    } catch (const std::exception& e) {
        diag.fail(fmt::format("invalid glTF: {}", e.what()));
    }
    if (!ok) {
        // tinygltf reports unreadable buffer files by their URI (unreadable images are warnings).
        if (!access.failedUri.empty() && err.find(access.failedUri) != std::string::npos) {
            diag.fail(access.failure, "buffer uri");
        }
        diag.fail(fmt::format("invalid glTF: {}", err.empty() ? "rejected by the parser" : err));
    }
    return model;
}

} // namespace ls::gltf
