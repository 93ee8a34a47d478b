// `lightscope upload`; see upload_command.h. Every file is hashed (SHA-256) before BeginUpload;
// the parts are at most the server's max_part_bytes. A part that fails with a transient status is
// retried after a pause, starting from what GetUpload says has arrived, so nothing is sent twice.
#include "upload_command.h"

#include "core/sha256.h"
#include "progress.h"
#include "remote_connection.h"
#include "remote_format.h"
#include "scenes_command.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

namespace ls::cli {

namespace {

namespace fs = std::filesystem;

constexpr int kRetries = 4; // per part, after its first try
constexpr std::chrono::seconds kPartTimeout{60}, kCommitTimeout{600};

struct LocalFile {
    fs::path local;
    pb::UploadFile upload; // path relative to the scene's folder, size, SHA-256
};

using Ranges = std::vector<std::pair<uint64_t, uint64_t>>; // [start, end)

std::string lowerExtension(const fs::path& p) {
    std::string e = p.extension().string();
    std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(tolower(c)); });
    return e;
}

std::string sha256OfFile(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw std::runtime_error(path.string() + ": cannot be read");
    }
    Sha256 hash;
    std::string buffer(1 << 20, '\0');
    while (in) {
        in.read(buffer.data(), std::streamsize(buffer.size()));
        hash.update(std::string_view(buffer.data(), size_t(in.gcount())));
    }
    return hash.hex();
}

// The scene first, then the other files with their paths relative to the scene's folder.
std::vector<LocalFile> describeFiles(const std::vector<std::string>& paths) {
    const fs::path scene = paths.front();
    const std::string ext = lowerExtension(scene);
    if (ext != ".glb" && ext != ".gltf") {
        throw std::runtime_error(scene.string() +
                                 ": the first file must be the .glb or .gltf scene");
    }
    const fs::path folder = fs::absolute(scene).parent_path();
    std::vector<LocalFile> files;
    for (const std::string& p : paths) {
        if (!fs::is_regular_file(p)) {
            throw std::runtime_error(p + ": no such file");
        }
        const std::string relative = fs::absolute(p).lexically_relative(folder).generic_string();
        if (relative.empty() || relative.rfind("..", 0) == 0) {
            throw std::runtime_error(p + ": not inside the scene's folder " + folder.string());
        }
        LocalFile f{p, {}};
        f.upload.set_path(relative);
        f.upload.set_size(fs::file_size(p));
        f.upload.set_sha256(sha256OfFile(p));
        files.push_back(std::move(f));
    }
    return files;
}

// What is still missing of [0, size) given the received ranges.
Ranges missingRanges(uint64_t size, Ranges received) {
    std::sort(received.begin(), received.end());
    Ranges missing;
    uint64_t at = 0;
    for (const auto& [start, end] : received) {
        if (start > at) {
            missing.emplace_back(at, std::min(start, size));
        }
        at = std::max(at, end);
    }
    if (at < size) {
        missing.emplace_back(at, size);
    }
    return missing;
}

bool transient(grpc::StatusCode code) {
    return code == grpc::StatusCode::UNAVAILABLE || code == grpc::StatusCode::DEADLINE_EXCEEDED ||
           code == grpc::StatusCode::ABORTED || code == grpc::StatusCode::INTERNAL ||
           code == grpc::StatusCode::UNKNOWN;
}

class Uploader {
public:
    Uploader(Remote& remote, std::vector<LocalFile> files)
        : remote_(remote), files_(std::move(files)), progress_("upload") {
        for (const LocalFile& f : files_) {
            missing_.push_back(missingRanges(f.upload.size(), {}));
            total_ += f.upload.size();
        }
    }

    pb::SceneInfo run() {
        pb::BeginUploadRequest begin;
        for (const LocalFile& f : files_) {
            *begin.add_files() = f.upload;
        }
        const auto started = remote_.call(&pb::SceneService::Stub::BeginUpload, begin);
        uploadId_ = started.upload_id();
        partBytes_ = std::max<uint32_t>(1, started.max_part_bytes());
        int failures = 0;
        for (;;) {
            const grpc::Status status = sendMissing(failures);
            if (status.ok()) {
                break;
            }
            if (!transient(status.error_code()) || ++failures > kRetries) {
                throw RemoteError(status);
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(250 << failures));
            resume();
        }
        progress_.finish();
        pb::CommitUploadRequest commit;
        commit.set_upload_id(uploadId_);
        return remote_.call(&pb::SceneService::Stub::CommitUpload, commit, kCommitTimeout);
    }

    double seconds() const {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }
    uint64_t totalBytes() const { return total_; }

private:
    // Sends every missing range in parts; the first failed part's status, or OK. A part that
    // arrives resets `failures`, so the retry limit is per part.
    grpc::Status sendMissing(int& failures) {
        for (size_t i = 0; i < files_.size(); ++i) {
            std::ifstream in(files_[i].local, std::ios::binary);
            Ranges& ranges = missing_[i];
            while (!ranges.empty()) {
                auto& [start, end] = ranges.front();
                pb::UploadPartRequest part;
                part.set_upload_id(uploadId_);
                part.set_file_index(uint32_t(i));
                part.set_offset(start);
                std::string data(size_t(std::min<uint64_t>(partBytes_, end - start)), '\0');
                in.seekg(std::streamoff(start));
                in.read(data.data(), std::streamsize(data.size()));
                if (!in) {
                    throw std::runtime_error(files_[i].local.string() + ": cannot be read");
                }
                part.set_data(std::move(data));
                pb::UploadPartResponse response;
                const grpc::Status status = remote_.scenes().UploadPart(
                    remote_.context(kPartTimeout).get(), part, &response);
                if (!status.ok()) {
                    return status;
                }
                failures = 0;
                start += part.data().size();
                if (start >= end) {
                    ranges.erase(ranges.begin());
                }
                show(response.received_bytes());
            }
        }
        return grpc::Status::OK;
    }

    // Asks the server what has arrived; keeps the old plan when that fails too.
    void resume() {
        pb::GetUploadRequest get;
        get.set_upload_id(uploadId_);
        pb::UploadStatus status;
        if (!remote_.scenes().GetUpload(remote_.context().get(), get, &status).ok() ||
            size_t(status.files_size()) != files_.size()) {
            return;
        }
        uint64_t received = total_;
        for (size_t i = 0; i < files_.size(); ++i) {
            const auto& r = status.files(int(i)).received_ranges();
            Ranges ranges;
            for (int k = 0; k + 1 < r.size(); k += 2) {
                ranges.emplace_back(r[k], r[k + 1]);
            }
            missing_[i] = missingRanges(files_[i].upload.size(), std::move(ranges));
            for (const auto& [a, b] : missing_[i]) {
                received -= b - a;
            }
        }
        std::fprintf(stderr, "\nupload: resuming at %s of %s\n", formatBytes(received).c_str(),
                     formatBytes(total_).c_str());
    }

    void show(uint64_t received) {
        const double rate = double(received) / std::max(1e-6, seconds());
        progress_.update(total_ ? double(received) / double(total_) : 1.0,
                         formatBytes(received) + " / " + formatBytes(total_) + ", " +
                             formatBytes(uint64_t(rate)) + "/s");
    }

    Remote& remote_;
    std::vector<LocalFile> files_;
    std::vector<Ranges> missing_;
    uint64_t total_ = 0;
    std::string uploadId_;
    uint32_t partBytes_ = 1;
    Progress progress_;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

} // namespace

void addUploadCommand(CLI::App& app, int& exitCode) {
    auto paths = std::make_shared<std::vector<std::string>>();
    CLI::App* cmd = addRemoteCommand(
        app, "upload",
        "Upload a scene to the server: FILE is the .glb or .gltf, MORE_FILES the buffers and "
        "images a .gltf refers to (paths relative to the scene's folder)",
        exitCode, [paths](Remote& remote) {
            Uploader uploader(remote, describeFiles(*paths));
            const pb::SceneInfo scene = uploader.run();
            printScene(scene, false);
            std::printf("uploaded %s in %.2f s\n", formatBytes(uploader.totalBytes()).c_str(),
                        uploader.seconds());
            return 0;
        });
    cmd->add_option("files", *paths, "FILE [MORE_FILES...]")->required()->check(CLI::ExistingFile);
}

} // namespace ls::cli
