// Benchmark (not a test): start-up time of the `lightscope` command line, whole processes. Runs
// `--help`, each remote command's `--help` (the remote commands connect only after this start-up,
// which is all the process does before its first request) and a small local render to EXR (which
// loads the image module) --runs times each, and prints JSON with the median wall and CPU (user +
// system) milliseconds per command against the goal: --help and remote commands under 50 ms. The
// load average is printed too: on a loaded machine wall times grow, CPU times far less.
#include "support/statistics.h"

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <spawn.h>
#include <sstream>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <vector>

extern char** environ;

namespace ls {
namespace {

struct Timing {
    double wallMs = 0, cpuMs = 0;
};

struct Command {
    std::string name;
    std::vector<std::string> arguments;
    bool hasGoal = true; // --help and remote commands: under the goal
};

double millis(const timeval& t) {
    return 1e3 * double(t.tv_sec) + 1e-3 * double(t.tv_usec);
}

// One run of `program arguments`, its output to /dev/null.
Timing runOnce(const std::string& program, const std::vector<std::string>& arguments) {
    std::vector<char*> argv{const_cast<char*>(program.c_str())};
    for (const std::string& a : arguments) {
        argv.push_back(const_cast<char*>(a.c_str()));
    }
    argv.push_back(nullptr);
    posix_spawn_file_actions_t files;
    posix_spawn_file_actions_init(&files);
    posix_spawn_file_actions_addopen(&files, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&files, 2, "/dev/null", O_WRONLY, 0);
    const auto start = std::chrono::steady_clock::now();
    pid_t pid = 0;
    if (posix_spawn(&pid, program.c_str(), &files, nullptr, argv.data(), environ) != 0) {
        throw std::runtime_error("cannot start " + program);
    }
    posix_spawn_file_actions_destroy(&files);
    int status = 0;
    rusage usage{};
    wait4(pid, &status, 0, &usage);
    const double wall =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        throw std::runtime_error(program + " " + arguments.front() + " failed");
    }
    return {wall, millis(usage.ru_utime) + millis(usage.ru_stime)};
}

std::string loadAverage() {
    std::ifstream in("/proc/loadavg");
    std::string one;
    in >> one;
    return one.empty() ? "null" : one;
}

} // namespace
} // namespace ls

int main(int argc, char** argv) {
    using namespace ls;
    CLI::App app{"Start-up time of the lightscope command line (JSON)"};
    std::string program = LIGHTSCOPE_CLI;
    int runs = 21;
    double goalMs = 50;
    app.add_option("--cli", program, "The lightscope binary")->capture_default_str();
    app.add_option("--runs", runs, "Runs per command (the median is reported)")
        ->capture_default_str()
        ->check(CLI::Range(1, 10000));
    app.add_option("--goal-ms", goalMs, "Goal for --help and the remote commands")
        ->capture_default_str();
    CLI11_PARSE(app, argc, argv);

    const std::string exr =
        (std::filesystem::temp_directory_path() / "lightscope-startup-bench.exr").string();
    std::vector<Command> commands{{"--help", {"--help"}}};
    for (const char* remote :
         {"upload", "scenes", "sessions", "probes", "volumes", "emitters", "watch"}) {
        commands.push_back({std::string(remote) + " --help", {remote, "--help"}});
    }
    commands.push_back(
        {"render demo 8x8 1 pass to EXR",
         {"render", "demo", "-W", "8", "-H", "8", "-n", "1", "-p", "100", "-j", "1", "-o", exr},
         false});
    std::ostringstream json;
    bool allMeet = true;
    json << "{\n  \"cli\": \"" << program << "\",\n  \"runs\": " << runs
         << ",\n  \"goal_ms\": " << goalMs << ",\n  \"load_average_before\": " << loadAverage()
         << ",\n  \"commands\": [\n";
    for (size_t c = 0; c < commands.size(); ++c) {
        std::vector<double> wall, cpu;
        runOnce(program, commands[c].arguments); // warm the page cache
        for (int r = 0; r < runs; ++r) {
            const Timing t = runOnce(program, commands[c].arguments);
            wall.push_back(t.wallMs);
            cpu.push_back(t.cpuMs);
        }
        const double wallMedian = test::median(wall), cpuMedian = test::median(cpu);
        const bool meets = wallMedian < goalMs;
        allMeet = allMeet && (meets || !commands[c].hasGoal);
        char line[512];
        std::snprintf(line, sizeof line,
                      "    {\"command\": \"%s\", \"wall_ms_median\": %.2f, \"cpu_ms_median\": "
                      "%.2f, \"has_goal\": %s, \"meets_goal\": %s}%s\n",
                      commands[c].name.c_str(), wallMedian, cpuMedian,
                      commands[c].hasGoal ? "true" : "false",
                      commands[c].hasGoal ? (meets ? "true" : "false") : "null",
                      c + 1 < commands.size() ? "," : "");
        json << line;
    }
    json << "  ],\n  \"load_average_after\": " << loadAverage()
         << ",\n  \"all_meet_goal\": " << (allMeet ? "true" : "false") << "\n}\n";
    std::fputs(json.str().c_str(), stdout);
    std::filesystem::remove(exr);
    return 0;
}
