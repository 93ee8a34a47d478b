// Checked, synced file I/O of the scene store; see durable_files.h.
#include "server/durable_files.h"

#include "server/storage_error.h"

#include <cerrno>
#include <fcntl.h>
#include <unistd.h>

namespace ls::server {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(int error, std::string_view action, const fs::path& path) {
    throw storageError(std::error_code(error, std::generic_category()), action, path.string());
}

// An open descriptor, closed (and the close checked) by finish().
class File {
public:
    File(const fs::path& path, int flags, std::string_view action)
        : fd_(::open(path.c_str(), flags | O_CLOEXEC, 0644)), path_(path), action_(action) {
        if (fd_ < 0) {
            fail(errno, action_, path_);
        }
    }
    ~File() {
        if (fd_ >= 0) {
            ::close(fd_);
        }
    }
    File(const File&) = delete;
    File& operator=(const File&) = delete;

    void write(uint64_t offset, std::string_view data) {
        size_t done = 0;
        while (done < data.size()) {
            const ssize_t n =
                ::pwrite(fd_, data.data() + done, data.size() - done, off_t(offset + done));
            if (n < 0 && errno != EINTR) {
                fail(errno, action_, path_);
            }
            done += n > 0 ? size_t(n) : 0;
        }
    }
    void resize(uint64_t size) {
        if (::ftruncate(fd_, off_t(size)) != 0) {
            fail(errno, action_, path_);
        }
    }
    void sync() {
        if (::fsync(fd_) != 0) {
            fail(errno, action_, path_);
        }
    }
    void finish() {
        const int fd = fd_;
        fd_ = -1;
        if (::close(fd) != 0) {
            fail(errno, action_, path_);
        }
    }

private:
    int fd_;
    fs::path path_;
    std::string_view action_;
};

} // namespace

void createFile(const fs::path& path, uint64_t size, std::string_view action) {
    File f(path, O_WRONLY | O_CREAT | O_TRUNC, action);
    f.resize(size);
    f.finish();
}

void writeAt(const fs::path& path, uint64_t offset, std::string_view data,
             std::string_view action) {
    File f(path, O_WRONLY, action);
    f.write(offset, data);
    f.finish();
}

void writeFile(const fs::path& path, std::string_view data, std::string_view action) {
    File f(path, O_WRONLY | O_CREAT | O_TRUNC, action);
    f.write(0, data);
    f.finish();
}

void syncPath(const fs::path& path, std::string_view action) {
    File f(path, O_RDONLY, action);
    f.sync();
    f.finish();
}

void syncTree(const fs::path& root, std::string_view action) {
    for (const auto& entry : fs::recursive_directory_iterator(root)) {
        syncPath(entry.path(), action);
    }
    syncPath(root, action);
}

} // namespace ls::server
