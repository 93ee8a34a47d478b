// Cached web-root files and their gzip encodings; see static_file_cache.h.
#include "server/static_file_cache.h"

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <zlib.h>

namespace ls::server {

namespace fs = std::filesystem;

std::string gzipOf(const std::string& bytes) {
    z_stream z{};
    constexpr int kGzipWindow = 15 + 16; // 32 KiB window, gzip header and trailer
    if (deflateInit2(&z, Z_BEST_COMPRESSION, Z_DEFLATED, kGzipWindow, 9, Z_DEFAULT_STRATEGY) !=
        Z_OK) {
        throw std::runtime_error("zlib: deflateInit2 failed");
    }
    std::string out(deflateBound(&z, uLong(bytes.size())), '\0');
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
    z.avail_in = uInt(bytes.size());
    z.next_out = reinterpret_cast<Bytef*>(out.data());
    z.avail_out = uInt(out.size());
    const int result = deflate(&z, Z_FINISH);
    out.resize(z.total_out);
    deflateEnd(&z);
    if (result != Z_STREAM_END) {
        throw std::runtime_error("zlib: deflate did not finish");
    }
    return out;
}

std::shared_ptr<const StaticFile> StaticFileCache::get(const fs::path& file, bool compressible) {
    const fs::file_time_type modified = fs::last_write_time(file);
    const uintmax_t size = fs::file_size(file);
    const std::string key = file.string();
    {
        std::lock_guard lock(mutex_);
        if (const auto it = entries_.find(key);
            it != entries_.end() && it->second.modified == modified && it->second.size == size) {
            return it->second.file;
        }
    }
    std::ifstream in(file, std::ios::binary);
    std::stringstream read;
    read << in.rdbuf();
    if (!in) {
        throw std::runtime_error("cannot read " + key);
    }
    auto loaded = std::make_shared<StaticFile>();
    loaded->bytes = read.str();
    if (compressible && size <= kMaxCachedBytes) {
        std::string gzip = gzipOf(loaded->bytes);
        if (gzip.size() < loaded->bytes.size()) {
            loaded->gzip = std::move(gzip);
        }
    }
    const uintmax_t cost = loaded->bytes.size() + loaded->gzip.size();
    std::lock_guard lock(mutex_);
    if (size <= kMaxCachedBytes) {
        if (const auto it = entries_.find(key); it != entries_.end()) {
            totalBytes_ -= it->second.file->bytes.size() + it->second.file->gzip.size();
            entries_.erase(it);
        }
        if (totalBytes_ + cost <= kMaxTotalBytes) {
            entries_[key] = {modified, size, loaded};
            totalBytes_ += cost;
        }
    }
    return loaded;
}

} // namespace ls::server
