// The OpenCL devices of this machine: every device of every platform, GPUs first, with what a
// user needs to pick one (name, memory, compute units), and the choice a DeviceSpec makes.
#pragma once

#include "device/device_spec.h"
#include "device/opencl_api.h"

#include <cstdint>
#include <string>
#include <vector>

namespace ls {

struct OpenClDevice {
    int index = 0; // position in enumerateOpenClDevices(): what `--devices opencl:N` names
    cl::Platform platform;
    cl::Device device;
    std::string name;
    std::string platformName;
    std::string driverVersion;
    bool gpu = false;
    uint64_t globalMemoryBytes = 0;
    uint64_t maxAllocationBytes = 0;
    uint32_t computeUnits = 0;

    // One line, e.g. "opencl:0 NVIDIA H100 (GPU, NVIDIA CUDA, 80 GiB, 132 compute units)".
    std::string describe() const;
};

// Every device of every platform, GPUs before other devices (each group in platform order).
// No OpenCL platform (no driver installed) gives an empty list, never an error.
std::vector<OpenClDevice> enumerateOpenClDevices();

// The devices `spec` names. Throws std::invalid_argument when it names none that exist (gpu on a
// machine without an OpenCL GPU, an index past the list); cpu selects none.
std::vector<OpenClDevice> selectOpenClDevices(const DeviceSpec& spec,
                                              const std::vector<OpenClDevice>& devices);

} // namespace ls
