// Running the real `lightscope` binary from a test (LIGHTSCOPE_CLI is its path) and the files it
// writes: the command's status and output, a per-process scratch folder, whole-file reads.
#pragma once

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace ls::test {

struct CommandResult {
    int status = -1;
    std::string output; // stdout and stderr
};

inline CommandResult lightscope(const std::string& arguments) {
    CommandResult run;
    const std::string command = std::string(LIGHTSCOPE_CLI) + " " + arguments + " 2>&1";
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) {
        return run;
    }
    std::array<char, 4096> buffer;
    while (size_t n = fread(buffer.data(), 1, buffer.size(), pipe)) {
        run.output.append(buffer.data(), n);
    }
    const int raw = pclose(pipe);
    run.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    return run;
}

inline std::string readText(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline std::filesystem::path tempDir() {
    const auto dir = std::filesystem::temp_directory_path() /
                     ("lightscope-cli-test-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    return dir;
}

} // namespace ls::test
