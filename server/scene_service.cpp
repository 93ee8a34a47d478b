// SceneService: uploads, the scene library and downloads; see services.h.
#include "server/convert.h"
#include "server/services.h"

#include <filesystem>
#include <fstream>

namespace ls::server {

namespace {

// Streams a stored scene's files in chunks, reading one chunk per write.
class DownloadReactor final : public grpc::ServerWriteReactor<pb::FileChunk> {
public:
    DownloadReactor(std::filesystem::path folder, std::vector<StoredFile> files)
        : folder_(std::move(folder)), files_(std::move(files)) {
        next();
    }
    void OnWriteDone(bool ok) override {
        if (!ok) {
            Finish(grpc::Status(grpc::StatusCode::CANCELLED, "the client went away"));
            return;
        }
        next();
    }
    void OnDone() override { delete this; }

private:
    void next() {
        if (file_ >= files_.size()) {
            Finish(grpc::Status::OK);
            return;
        }
        const StoredFile& f = files_[file_];
        if (!in_.is_open()) {
            in_.open(folder_ / f.path, std::ios::binary);
        }
        const uint64_t size = std::min<uint64_t>(SceneStore::kMaxPartBytes, f.size - offset_);
        std::string data(size, '\0');
        in_.read(data.data(), std::streamsize(size));
        if (!in_) {
            Finish(grpc::Status(grpc::StatusCode::DATA_LOSS, "cannot read stored file " + f.path));
            return;
        }
        chunk_.set_path(f.path);
        chunk_.set_offset(offset_);
        chunk_.set_size(f.size);
        chunk_.set_data(std::move(data));
        offset_ += size;
        if (offset_ >= f.size) { // an empty file gets one empty chunk
            ++file_, offset_ = 0;
            in_.close();
        }
        StartWrite(&chunk_);
    }

    std::filesystem::path folder_;
    std::vector<StoredFile> files_;
    size_t file_ = 0;
    uint64_t offset_ = 0;
    std::ifstream in_;
    pb::FileChunk chunk_;
};

} // namespace

grpc::ServerUnaryReactor* SceneServiceImpl::BeginUpload(grpc::CallbackServerContext* c,
                                                        const pb::BeginUploadRequest* r,
                                                        pb::BeginUploadResponse* out) {
    return guardUnary(env_, "BeginUpload", c, [&] {
        std::vector<StoredFile> files;
        for (const auto& f : r->files()) {
            files.push_back({f.path(), f.size(), f.sha256()});
        }
        out->set_upload_id(store_.begin(std::move(files)));
        out->set_max_part_bytes(SceneStore::kMaxPartBytes);
    });
}

grpc::ServerUnaryReactor* SceneServiceImpl::UploadPart(grpc::CallbackServerContext* c,
                                                       const pb::UploadPartRequest* r,
                                                       pb::UploadPartResponse* out) {
    return guardUnary(env_, "UploadPart", c, [&] {
        out->set_received_bytes(
            store_.part(r->upload_id(), r->file_index(), r->offset(), r->data()));
    });
}

grpc::ServerUnaryReactor* SceneServiceImpl::GetUpload(grpc::CallbackServerContext* c,
                                                      const pb::GetUploadRequest* r,
                                                      pb::UploadStatus* out) {
    return guardUnary(env_, "GetUpload", c, [&] {
        const UploadProgress p = store_.progress(r->upload_id());
        out->set_upload_id(p.id);
        for (size_t i = 0; i < p.files.size(); ++i) {
            auto* f = out->add_files();
            f->set_path(p.files[i].path);
            f->set_size(p.files[i].size);
            for (const auto& [a, b] : p.received[i]) {
                f->add_received_ranges(a);
                f->add_received_ranges(b);
            }
        }
    });
}

grpc::ServerUnaryReactor* SceneServiceImpl::CommitUpload(grpc::CallbackServerContext* c,
                                                         const pb::CommitUploadRequest* r,
                                                         pb::SceneInfo* out) {
    return guardHeavy(env_, "CommitUpload", c,
                      [=, this] { toProto(store_.commit(r->upload_id()), *out); });
}

grpc::ServerUnaryReactor* SceneServiceImpl::ListScenes(grpc::CallbackServerContext* c,
                                                       const pb::ListScenesRequest*,
                                                       pb::ListScenesResponse* out) {
    return guardHeavy(env_, "ListScenes", c, [=, this] {
        for (const StoredScene& s : store_.list()) {
            toProto(s, *out->add_scenes());
        }
    });
}

grpc::ServerUnaryReactor* SceneServiceImpl::GetScene(grpc::CallbackServerContext* c,
                                                     const pb::GetSceneRequest* r,
                                                     pb::SceneInfo* out) {
    return guardHeavy(env_, "GetScene", c, [=, this] { toProto(store_.get(r->scene_id()), *out); });
}

grpc::ServerUnaryReactor* SceneServiceImpl::DeleteScene(grpc::CallbackServerContext* c,
                                                        const pb::DeleteSceneRequest* r,
                                                        pb::DeleteSceneResponse*) {
    return guardUnary(env_, "DeleteScene", c, [&] {
        sessions_.removeScene(r->scene_id(), [&] { store_.remove(r->scene_id()); });
    });
}

grpc::ServerWriteReactor<pb::FileChunk>*
SceneServiceImpl::DownloadScene(grpc::CallbackServerContext* c, const pb::DownloadSceneRequest* r) {
    return guardStream<pb::FileChunk>(env_, "DownloadScene", c, [&] {
        const StoredScene s = store_.get(r->scene_id());
        return new DownloadReactor(store_.sceneFolder(s.id), s.files);
    });
}

} // namespace ls::server
