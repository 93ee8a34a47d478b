// The local commands' --devices option; see device_option.h.
#include "device_option.h"

#include "device/device_spec.h"

namespace ls::cli {

void addDevicesOption(CLI::App& command, std::string& devices) {
    command
        .add_option("--devices", devices,
                    "Where photons are traced: cpu (Embree), gpu (every OpenCL GPU), all (every "
                    "OpenCL device) or opencl:N[,N...]; OpenCL falls back to Embree, saying "
                    "why, when it cannot run the scene")
        ->capture_default_str()
        ->check(CLI::Validator(deviceSpecError, "DEVICES"));
}

} // namespace ls::cli
