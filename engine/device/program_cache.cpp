// Program building and the on-disk binary cache; see program_cache.h.
#include "device/program_cache.h"

#include "core/sha256.h"

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <system_error>
#include <unistd.h>

namespace ls {

namespace {

std::string cacheKey(const OpenClDevice& device, const std::string& source,
                     const std::string& options) {
    Sha256 hash;
    for (const std::string& part :
         {source, options, device.platformName, device.name, device.driverVersion}) {
        hash.update(part);
        hash.update(std::string_view("\0", 1));
    }
    return hash.hex();
}

std::string readFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return in ? std::string(std::istreambuf_iterator<char>(in), {}) : std::string();
}

// Writes through a temporary file and a rename, so a concurrent reader never sees half a binary.
void writeFile(const std::filesystem::path& path, const std::vector<unsigned char>& bytes) {
    const std::filesystem::path temporary = path.string() + ".tmp" + std::to_string(::getpid());
    {
        std::ofstream out(temporary, std::ios::binary);
        out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
        if (!out) {
            return;
        }
    }
    std::error_code ignored;
    std::filesystem::rename(temporary, path, ignored);
}

std::string buildLog(const cl::Program& program, const cl::Device& device) {
    try {
        return program.getBuildInfo<CL_PROGRAM_BUILD_LOG>(device);
    } catch (const cl::Error&) {
        return "(no build log)";
    }
}

// Builds `program`; throws ProgramBuildError with the log when the driver refuses it.
void build(cl::Program& program, const OpenClDevice& device, const std::string& options) {
    try {
        program.build({device.device}, options.c_str());
    } catch (const cl::Error& e) {
        throw ProgramBuildError("OpenCL program build failed on " + device.describe() + " (" +
                                e.what() + " " + std::to_string(e.err()) + "):\n" +
                                buildLog(program, device.device));
    }
}

} // namespace

std::filesystem::path kernelCacheFolder() {
    std::filesystem::path folder;
    if (const char* dir = std::getenv("LIGHTSCOPE_KERNEL_CACHE"); dir && *dir) {
        folder = dir;
    } else if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) {
        folder = std::filesystem::path(xdg) / "lightscope" / "kernels";
    } else if (const char* home = std::getenv("HOME"); home && *home) {
        folder = std::filesystem::path(home) / ".cache" / "lightscope" / "kernels";
    }
    std::error_code error;
    if (folder.empty() || (std::filesystem::create_directories(folder, error), error)) {
        return {};
    }
    return folder;
}

cl::Program buildProgram(const cl::Context& context, const OpenClDevice& device,
                         const std::string& source, const std::string& options) {
    const std::filesystem::path folder = kernelCacheFolder();
    const std::filesystem::path file =
        folder.empty() ? folder : folder / (cacheKey(device, source, options) + ".bin");
    if (!file.empty()) {
        const std::string binary = readFile(file);
        if (!binary.empty()) {
            try {
                cl::Program program(context, {device.device},
                                    {std::vector<unsigned char>(binary.begin(), binary.end())});
                program.build({device.device}, options.c_str());
                return program;
            } catch (const cl::Error&) {
                // A stale or foreign binary: build from source and replace it below.
            }
        }
    }
    cl::Program program(context, source);
    build(program, device, options);
    if (!file.empty()) {
        const auto binaries = program.getInfo<CL_PROGRAM_BINARIES>();
        if (!binaries.empty() && !binaries.front().empty()) {
            writeFile(file, binaries.front());
        }
    }
    return program;
}

} // namespace ls
