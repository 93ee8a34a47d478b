// Test server processes and helpers; see server_process.h.
#include "server/server_process.h"

#include "core/sha256.h"
#include "scene/demo_scenes.h"
#include "scene/gltf_builder.h"

#include <arpa/inet.h>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <fcntl.h>
#include <fstream>
#include <netinet/in.h>
#include <sstream>
#include <stdexcept>
#include <sys/socket.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace ls::test {

namespace fs = std::filesystem;

namespace {

// The port that follows `prefix` in the server's output (it prints the ports it listens on).
int printedPort(const std::string& output, const std::string& prefix) {
    const auto at = output.find(prefix);
    if (at == std::string::npos) {
        throw std::runtime_error("lightscope-server did not print '" + prefix + "':\n" + output);
    }
    return std::stoi(output.substr(at + prefix.size()));
}

// The scratch folders this test process made, removed when it exits (all servers are gone by
// then; a later server of the same test may reuse an earlier one's data directory) unless
// LIGHTSCOPE_KEEP_TEST_DATA is set.
class ScratchFolders {
public:
    ~ScratchFolders() {
        if (std::getenv("LIGHTSCOPE_KEEP_TEST_DATA") != nullptr) {
            return;
        }
        for (const fs::path& folder : folders_) {
            std::error_code ignored;
            fs::remove_all(folder, ignored);
        }
    }
    void add(fs::path folder) { folders_.push_back(std::move(folder)); }

private:
    std::vector<fs::path> folders_;
};

ScratchFolders& scratchFolders() {
    static ScratchFolders folders;
    return folders;
}

} // namespace

ServerProcess::ServerProcess(std::vector<std::string> flags, fs::path dataDir) {
    // A new folder each time (mkdtemp): a folder left by an earlier process of the same pid
    // would hold its log, whose "ready" line and ports would be read before this server's.
    std::string pattern = (fs::temp_directory_path() / "lightscope-server-test-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) {
        throw std::runtime_error("cannot create a scratch folder in " +
                                 fs::temp_directory_path().string());
    }
    const fs::path scratch = pattern;
    scratchFolders().add(scratch);
    dataDir_ = dataDir.empty() ? scratch / "data" : dataDir;
    log_ = scratch / "server.log";
    const auto has = [&](const std::string& flag) {
        for (const auto& f : flags) {
            if (f == flag || f.rfind(flag + "=", 0) == 0) { // not --http-threads for --http
                return true;
            }
        }
        return false;
    };
    // Ports the server picks itself (port 0, read back from what it prints): two tests that
    // each took a "free" port could otherwise get the same one.
    const bool ownListen = !has("--listen"), ownHttp = !has("--http");
    if (ownListen) {
        flags.push_back("--listen=127.0.0.1:0");
    } else {
        for (const auto& f : flags) {
            if (f.rfind("--listen=", 0) == 0) {
                address_ = f.substr(9);
            }
        }
    }
    if (ownHttp) {
        flags.push_back("--http=127.0.0.1:0");
    }
    if (!has("--data-dir")) {
        flags.push_back("--data-dir=" + dataDir_.string());
    }
    pid_ = ::fork();
    if (pid_ == 0) {
        const int fd = ::open(log_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        ::dup2(fd, 1);
        ::dup2(fd, 2);
        std::vector<char*> argv{const_cast<char*>(LIGHTSCOPE_SERVER)};
        for (auto& f : flags) {
            argv.push_back(f.data());
        }
        argv.push_back(nullptr);
        ::execv(LIGHTSCOPE_SERVER, argv.data());
        ::_exit(127);
    }
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (std::chrono::steady_clock::now() < deadline) {
        if (const std::string out = output();
            out.find("lightscope-server: ready") != std::string::npos) {
            if (ownListen) {
                address_ = "127.0.0.1:" + std::to_string(printedPort(out, "gRPC on 127.0.0.1:"));
            }
            if (ownHttp) {
                const bool tls = out.find("metrics on https://") != std::string::npos;
                httpPort_ = printedPort(out, tls ? "metrics on https://127.0.0.1:"
                                                 : "metrics on http://127.0.0.1:");
            }
            return;
        }
        if (!running()) {
            throw std::runtime_error("lightscope-server exited early (status " +
                                     std::to_string(exitStatus_) + "):\n" + output());
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    throw std::runtime_error("lightscope-server not ready after 60 s:\n" + output());
}

ServerProcess::~ServerProcess() {
    if (pid_ > 0) {
        ::kill(pid_, SIGKILL);
        ::waitpid(pid_, nullptr, 0);
    }
}

bool ServerProcess::running() {
    if (pid_ <= 0) {
        return false;
    }
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        exitStatus_ = WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
        return false;
    }
    return true;
}

int ServerProcess::stop() {
    if (pid_ <= 0) {
        return -1;
    }
    ::kill(pid_, SIGTERM);
    int status = 0;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (::waitpid(pid_, &status, WNOHANG) == 0) {
        if (std::chrono::steady_clock::now() > deadline) { // a shutdown that hangs is a failure
            ::kill(pid_, SIGKILL);
            ::waitpid(pid_, &status, 0);
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

std::string ServerProcess::output() const {
    std::ifstream in(log_);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

namespace {

// A "Name:   N kB" line of /proc/PID/status; -1 when it is not there.
long statusKb(int pid, const std::string& name) {
    std::ifstream in("/proc/" + std::to_string(pid) + "/status");
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind(name + ":", 0) == 0) {
            return std::stol(line.substr(name.size() + 1));
        }
    }
    return -1;
}

} // namespace

long ServerProcess::residentKb() const {
    return statusKb(pid_, "VmRSS");
}

long ServerProcess::anonymousResidentKb() const {
    return statusKb(pid_, "RssAnon");
}

std::shared_ptr<grpc::Channel> ServerProcess::channel() const {
    grpc::ChannelArguments args;
    args.SetMaxReceiveMessageSize(256 << 20);
    return grpc::CreateCustomChannel(address_, grpc::InsecureChannelCredentials(), args);
}

std::unique_ptr<pb::SceneService::Stub> ServerProcess::scenes() const {
    return pb::SceneService::NewStub(channel());
}

std::unique_ptr<pb::SessionService::Stub> ServerProcess::sessions() const {
    return pb::SessionService::NewStub(channel());
}

int connectLoopback(int port) {
    const int s = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(uint16_t(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::connect(s, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
        ::close(s);
        return -1;
    }
    return s;
}

std::string httpGet(int port, const std::string& path) {
    const int s = connectLoopback(port);
    if (s < 0) {
        return "";
    }
    const std::string request =
        "GET " + path + " HTTP/1.1\r\nHost: localhost\r\nConnection: close\r\n\r\n";
    ::send(s, request.data(), request.size(), 0);
    std::string reply;
    char buffer[4096];
    ssize_t n;
    while ((n = ::recv(s, buffer, sizeof buffer, 0)) > 0) {
        reply.append(buffer, size_t(n));
    }
    ::close(s);
    const auto body = reply.find("\r\n\r\n");
    return body == std::string::npos ? "" : reply.substr(body + 4);
}

double metricValue(const ServerProcess& server, const std::string& name) {
    std::string text = "\n", line = "\n";
    text += httpGet(server.httpPort(), "/metrics");
    line += name;
    line += ' ';
    const size_t at = text.find(line);
    return at == std::string::npos ? -1 : std::strtod(text.c_str() + at + line.size(), nullptr);
}

std::string demoSceneGlb() {
    const std::vector<uint8_t> glb = makeCornellBox(CornellLight::Area).toGlb();
    return {glb.begin(), glb.end()};
}

grpc::Status beginUpload(pb::SceneService::Stub& stub,
                         const std::vector<std::pair<std::string, std::string>>& files,
                         std::string* uploadId) {
    pb::BeginUploadRequest begin;
    for (const auto& [path, bytes] : files) {
        auto* f = begin.add_files();
        f->set_path(path);
        f->set_size(bytes.size());
        f->set_sha256(sha256Hex(bytes));
    }
    pb::BeginUploadResponse started;
    grpc::ClientContext c;
    const grpc::Status s = stub.BeginUpload(&c, begin, &started);
    if (uploadId) {
        *uploadId = started.upload_id();
    }
    return s;
}

grpc::Status sendUpload(pb::SceneService::Stub& stub,
                        const std::vector<std::pair<std::string, std::string>>& files,
                        std::string* uploadId) {
    if (auto s = beginUpload(stub, files, uploadId); !s.ok()) {
        return s;
    }
    constexpr size_t kPart = 64 << 10;
    for (uint32_t i = 0; i < files.size(); ++i) {
        const std::string& bytes = files[i].second;
        const size_t parts = (bytes.size() + kPart - 1) / kPart;
        for (size_t p = parts; p-- > 0;) {
            pb::UploadPartRequest part;
            part.set_upload_id(*uploadId);
            part.set_file_index(i);
            part.set_offset(p * kPart);
            part.set_data(bytes.substr(p * kPart, kPart));
            pb::UploadPartResponse done;
            grpc::ClientContext c;
            if (auto s = stub.UploadPart(&c, part, &done); !s.ok()) {
                return s;
            }
        }
    }
    return grpc::Status::OK;
}

grpc::Status upload(pb::SceneService::Stub& stub,
                    const std::vector<std::pair<std::string, std::string>>& files,
                    pb::SceneInfo* info) {
    std::string uploadId;
    if (auto s = sendUpload(stub, files, &uploadId); !s.ok()) {
        return s;
    }
    return commitUpload(stub, uploadId, info);
}

grpc::Status uploadPart(pb::SceneService::Stub& stub, const std::string& uploadId, uint64_t offset,
                        const std::string& data) {
    pb::UploadPartRequest r;
    r.set_upload_id(uploadId);
    r.set_offset(offset);
    r.set_data(data);
    pb::UploadPartResponse out;
    grpc::ClientContext c;
    return stub.UploadPart(&c, r, &out);
}

grpc::Status commitUpload(pb::SceneService::Stub& stub, const std::string& uploadId,
                          pb::SceneInfo* info) {
    pb::CommitUploadRequest r;
    r.set_upload_id(uploadId);
    pb::SceneInfo ignored;
    grpc::ClientContext c;
    return stub.CommitUpload(&c, r, info ? info : &ignored);
}

grpc::Status getUpload(pb::SceneService::Stub& stub, const std::string& uploadId) {
    pb::GetUploadRequest r;
    r.set_upload_id(uploadId);
    pb::UploadStatus out;
    grpc::ClientContext c;
    return stub.GetUpload(&c, r, &out);
}

} // namespace ls::test
