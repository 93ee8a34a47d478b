// The web root's files in memory, each with its gzip encoding made once (zlib, best
// compression) when its type compresses: the page's assets go out compressed without being
// compressed again on every request. (httplib's own compression picks Brotli at quality 11 for
// any client that accepts it: five seconds of one core for the page's 860 kB script.) A file
// changed on disk is read again; files over kMaxCachedBytes are read for each request and
// sent as they are.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>

namespace ls::server {

struct StaticFile {
    std::string bytes;
    std::string gzip; // empty: the type does not compress, or compressing did not pay
};

class StaticFileCache {
public:
    static constexpr uintmax_t kMaxCachedBytes = 16u << 20;
    static constexpr uintmax_t kMaxTotalBytes = 256u << 20;

    // The file's bytes (and gzip encoding when `compressible`); throws on a read error.
    std::shared_ptr<const StaticFile> get(const std::filesystem::path& file, bool compressible);

private:
    struct Entry {
        std::filesystem::file_time_type modified;
        uintmax_t size = 0;
        std::shared_ptr<const StaticFile> file;
    };
    std::mutex mutex_;
    std::unordered_map<std::string, Entry> entries_;
    uintmax_t totalBytes_ = 0;
};

// `bytes` as a gzip stream (RFC 1952) at zlib's best compression.
std::string gzipOf(const std::string& bytes);

} // namespace ls::server
