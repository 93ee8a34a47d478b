// A real `lightscope-server` (LIGHTSCOPE_SERVER_BIN) run as a child process for a test: started on
// a port the system picks, with a fresh data folder and its output in a log file, ready once it
// prints "ready"; stopped with SIGTERM (SIGKILL if it hangs) when the object goes.
#pragma once

#include <chrono>
#include <filesystem>
#include <string>
#include <sys/types.h>
#include <vector>

namespace ls::test {

class ServerProcess {
public:
    // Starts the server with `arguments` after --listen 127.0.0.1:0 --http '' --data-dir; throws
    // std::runtime_error (with the log) when it exits or is not ready within `timeout`.
    explicit ServerProcess(const std::vector<std::string>& arguments = {},
                           std::chrono::seconds timeout = std::chrono::seconds(30));
    ~ServerProcess();
    ServerProcess(const ServerProcess&) = delete;
    ServerProcess& operator=(const ServerProcess&) = delete;

    // "127.0.0.1:PORT", for --server.
    std::string address() const { return "127.0.0.1:" + std::to_string(port_); }
    // Everything the server printed so far.
    std::string log() const;
    // The folder this server owns (data, log); removed when it stops.
    const std::filesystem::path& folder() const { return folder_; }

private:
    void stop();

    std::filesystem::path folder_, logFile_;
    pid_t pid_ = -1;
    int port_ = 0;
};

} // namespace ls::test
