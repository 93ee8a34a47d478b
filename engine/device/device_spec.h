// Which render devices to use, as the user writes it in `--devices`: cpu (the Embree backend),
// gpu (every OpenCL GPU), all (every OpenCL device, GPUs first) or opencl:0,2 (OpenCL devices by
// their index in the device list). Parsing only; no OpenCL needed.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace ls {

enum class DeviceKind { Cpu, Gpu, All, OpenClList };

struct DeviceSpec {
    DeviceKind kind = DeviceKind::Cpu;
    std::vector<int> indices; // OpenClList: device indices, ascending, no repeats

    bool usesOpenCl() const { return kind != DeviceKind::Cpu; }
    std::string toString() const;
    bool operator==(const DeviceSpec&) const = default;
};

// Throws std::invalid_argument with a message that shows the accepted forms.
DeviceSpec parseDeviceSpec(std::string_view text);

// The message parseDeviceSpec would throw, or "" when `text` is valid (for option checks).
std::string deviceSpecError(std::string_view text);

} // namespace ls
