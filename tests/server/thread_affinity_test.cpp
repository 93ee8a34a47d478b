// Thread placement of a real server process: only the render pool's own workers are pinned to a
// core; every other thread (main, gRPC, HTTP, scheduler, ticker) may run on all of the cores the
// server was started with.
#include "server/session_helpers.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

namespace ls::test {
namespace {

// The value of a "Key:\tvalue" line of a /proc status file ("" if absent).
std::string statusField(const std::filesystem::path& status, const std::string& key) {
    std::ifstream in(status);
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind(key + ":", 0) == 0) {
            const auto value = line.find_first_not_of(" \t", key.size() + 1);
            return value == std::string::npos ? "" : line.substr(value);
        }
    }
    return "";
}

TEST(ServerThreads, OnlyThePoolsWorkersArePinned) {
    ServerProcess server({"--threads=3"});
    pb::RenderSettings settings;
    settings.set_width(64);
    settings.set_height(64);
    settings.set_photons_per_iteration(4000);
    const DemoSession demo = openDemoSession(server, settings); // every kind of thread has run
    waitForState(server, demo.sessionId, pb::SESSION_STATE_RUNNING);
    const std::string allCores = statusField("/proc/self/status", "Cpus_allowed_list");
    ASSERT_FALSE(allCores.empty());
    int workers = 0, others = 0;
    const auto tasks = std::filesystem::path("/proc") / std::to_string(server.pid()) / "task";
    for (const auto& task : std::filesystem::directory_iterator(tasks)) {
        const std::string name = statusField(task.path() / "status", "Name");
        const std::string cores = statusField(task.path() / "status", "Cpus_allowed_list");
        if (name.empty() || cores.empty()) {
            continue; // the thread ended meanwhile
        }
        if (name.rfind("ls-pool-", 0) == 0) {
            ++workers;
            EXPECT_EQ(cores.find_first_of(",-"), std::string::npos) << name << ": " << cores;
        } else {
            ++others;
            EXPECT_EQ(cores, allCores) << "thread " << name << " is confined to cores " << cores;
        }
    }
    EXPECT_EQ(workers, 2); // --threads=3: the caller of each pass and two workers
    EXPECT_GT(others, 3);
}

} // namespace
} // namespace ls::test
