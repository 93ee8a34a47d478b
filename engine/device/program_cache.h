// OpenCL programs compiled once per device: built from source on first use, their binaries kept
// on disk by the hash of source, options, device and driver (a PoCL compile takes seconds, a
// cached load milliseconds), and kept in memory for the life of the process.
#pragma once

#include "device/opencl_api.h"
#include "device/opencl_devices.h"

#include <filesystem>
#include <stdexcept>
#include <string>

namespace ls {

// A program that did not build; what() names the device and carries the driver's build log.
class ProgramBuildError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The cache folder: $LIGHTSCOPE_KERNEL_CACHE, else $XDG_CACHE_HOME/lightscope/kernels, else
// ~/.cache/lightscope/kernels; empty when none can be used (programs are then built every time).
std::filesystem::path kernelCacheFolder();

// The program for `source` on `device` in `context` (a context that holds the device), built.
// Throws ProgramBuildError.
cl::Program buildProgram(const cl::Context& context, const OpenClDevice& device,
                         const std::string& source, const std::string& options);

} // namespace ls
