// A real `lightscope-server` process for tests (LIGHTSCOPE_SERVER is its path): started on free
// loopback ports with a scratch data directory, ready when it prints "ready", stopped with
// SIGTERM; plus gRPC stubs on a real socket and the process's resident memory. The scratch
// folders are removed when the test process exits (kept with LIGHTSCOPE_KEEP_TEST_DATA=1).
#pragma once

#include "lightscope/v1/scenes.grpc.pb.h"
#include "lightscope/v1/sessions.grpc.pb.h"

#include <filesystem>
#include <grpcpp/grpcpp.h>
#include <memory>
#include <string>
#include <vector>

namespace ls::test {

namespace pb = ::lightscope::v1;

class ServerProcess {
public:
    // Starts the server with these extra flags (--listen, --http and --data-dir are added unless
    // given). Throws std::runtime_error if it does not get ready within 60 s or exits first (the
    // message holds its exit status and output).
    explicit ServerProcess(std::vector<std::string> flags = {}, std::filesystem::path dataDir = {});
    ~ServerProcess(); // SIGKILL if still running

    // SIGTERM and wait (SIGKILL after 30 s); returns the exit status (or -signal).
    int stop();
    bool running();
    pid_t pid() const { return pid_; }
    const std::string& address() const { return address_; }
    int httpPort() const { return httpPort_; }
    const std::filesystem::path& dataDir() const { return dataDir_; }
    std::string output() const; // everything the process printed so far
    long residentKb() const;    // VmRSS from /proc
    // RssAnon from /proc: the resident memory the process allocated, without the pages of its
    // files (shared libraries, which a lazily loaded module adds once).
    long anonymousResidentKb() const;

    std::shared_ptr<grpc::Channel> channel() const;
    std::unique_ptr<pb::SceneService::Stub> scenes() const;
    std::unique_ptr<pb::SessionService::Stub> sessions() const;

private:
    pid_t pid_ = -1;
    int exitStatus_ = 0; // once running() saw it exit
    std::string address_;
    int httpPort_ = 0;
    std::filesystem::path dataDir_, log_;
};

// A TCP connection to 127.0.0.1:port (a blocking socket; the caller closes it), or -1.
int connectLoopback(int port);

// GET http://127.0.0.1:port/path; returns the body ("" on failure).
std::string httpGet(int port, const std::string& path);
// A value of the server's /metrics (Prometheus text); -1 when it is not there.
double metricValue(const ServerProcess& server, const std::string& name);

// The built-in demo scene as .glb bytes.
std::string demoSceneGlb();

// BeginUpload of files given as (path, bytes); returns the status and fills `uploadId` (when
// given) on success.
grpc::Status beginUpload(pb::SceneService::Stub& stub,
                         const std::vector<std::pair<std::string, std::string>>& files,
                         std::string* uploadId = nullptr);
// Sends files through BeginUpload / UploadPart in 64 KiB parts, sent in reverse order to exercise
// out-of-order parts, and leaves the upload uncommitted; fills `uploadId` on success.
grpc::Status sendUpload(pb::SceneService::Stub& stub,
                        const std::vector<std::pair<std::string, std::string>>& files,
                        std::string* uploadId);
// sendUpload, then CommitUpload. Returns the first failed status or the commit's; fills `info`
// on success.
grpc::Status upload(pb::SceneService::Stub& stub,
                    const std::vector<std::pair<std::string, std::string>>& files,
                    pb::SceneInfo* info);

// One UploadPart of file 0, one CommitUpload, one GetUpload.
grpc::Status uploadPart(pb::SceneService::Stub& stub, const std::string& uploadId, uint64_t offset,
                        const std::string& data);
grpc::Status commitUpload(pb::SceneService::Stub& stub, const std::string& uploadId,
                          pb::SceneInfo* info);
grpc::Status getUpload(pb::SceneService::Stub& stub, const std::string& uploadId);

} // namespace ls::test
