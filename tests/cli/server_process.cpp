// Server processes for tests; see server_process.h.
#include "cli/server_process.h"

#include <atomic>
#include <csignal>
#include <fcntl.h>
#include <fstream>
#include <iterator>
#include <regex>
#include <stdexcept>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace ls::test {

namespace {

std::filesystem::path freshFolder() {
    static std::atomic<int> next{0};
    const auto dir =
        std::filesystem::temp_directory_path() /
        ("lightscope-server-test-" + std::to_string(::getpid()) + "-" + std::to_string(next++));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir / "data");
    return dir;
}

} // namespace

ServerProcess::ServerProcess(const std::vector<std::string>& arguments,
                             std::chrono::seconds timeout)
    : folder_(freshFolder()), logFile_(folder_ / "server.log") {
    std::vector<std::string> args = {
        LIGHTSCOPE_SERVER_BIN,      "--listen", "127.0.0.1:0", "--http", "", "--data-dir",
        (folder_ / "data").string()};
    args.insert(args.end(), arguments.begin(), arguments.end());
    std::vector<char*> argv;
    for (std::string& a : args) {
        argv.push_back(a.data());
    }
    argv.push_back(nullptr);
    const int out = ::open(logFile_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (out < 0) {
        throw std::runtime_error("cannot create " + logFile_.string());
    }
    pid_ = ::fork();
    if (pid_ == 0) {
        ::dup2(out, STDOUT_FILENO);
        ::dup2(out, STDERR_FILENO);
        ::execv(argv[0], argv.data());
        ::_exit(127);
    }
    ::close(out);
    if (pid_ < 0) {
        throw std::runtime_error("fork failed");
    }
    const std::regex listening(R"(gRPC on [^ ]*:(\d+))");
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    for (;;) {
        const std::string text = log();
        std::smatch m;
        if (text.find("lightscope-server: ready") != std::string::npos &&
            std::regex_search(text, m, listening)) {
            port_ = std::stoi(m[1]);
            return;
        }
        int status = 0;
        const bool exited = ::waitpid(pid_, &status, WNOHANG) == pid_;
        if (exited || std::chrono::steady_clock::now() > deadline) {
            if (exited) {
                pid_ = -1;
            }
            stop();
            throw std::runtime_error(std::string("lightscope-server ") +
                                     (exited ? "exited" : "was not ready in time") + ":\n" + text);
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
}

ServerProcess::~ServerProcess() {
    stop();
    std::error_code ignored;
    std::filesystem::remove_all(folder_, ignored);
}

std::string ServerProcess::log() const {
    std::ifstream in(logFile_, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void ServerProcess::stop() {
    if (pid_ <= 0) {
        return;
    }
    ::kill(pid_, SIGTERM);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    int status = 0;
    while (::waitpid(pid_, &status, WNOHANG) == 0) {
        if (std::chrono::steady_clock::now() > deadline) {
            ::kill(pid_, SIGKILL);
            ::waitpid(pid_, &status, 0);
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    pid_ = -1;
}

} // namespace ls::test
