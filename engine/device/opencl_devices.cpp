// OpenCL device enumeration; see opencl_devices.h.
#include "device/opencl_devices.h"

#include <algorithm>
#include <stdexcept>

namespace ls {

namespace {

std::string trimmed(std::string s) {
    while (!s.empty() && (s.back() == '\0' || s.back() == ' ')) {
        s.pop_back();
    }
    return s;
}

std::string gibibytes(uint64_t bytes) {
    const double gib = double(bytes) / double(1ull << 30);
    char text[32];
    std::snprintf(text, sizeof text, gib >= 10 ? "%.0f GiB" : "%.1f GiB", gib);
    return text;
}

} // namespace

std::string OpenClDevice::describe() const {
    return "opencl:" + std::to_string(index) + " " + name + " (" + (gpu ? "GPU" : "CPU") + ", " +
           platformName + ", " + gibibytes(globalMemoryBytes) + ", " +
           std::to_string(computeUnits) + " compute units)";
}

std::vector<OpenClDevice> enumerateOpenClDevices() {
    std::vector<OpenClDevice> found;
    std::vector<cl::Platform> platforms;
    try {
        cl::Platform::get(&platforms);
    } catch (const cl::Error&) {
        return found; // CL_PLATFORM_NOT_FOUND_KHR: no driver installed
    }
    for (const cl::Platform& platform : platforms) {
        std::vector<cl::Device> devices;
        try {
            platform.getDevices(CL_DEVICE_TYPE_ALL, &devices);
        } catch (const cl::Error&) {
            continue; // a platform without devices
        }
        for (const cl::Device& device : devices) {
            OpenClDevice d;
            d.platform = platform;
            d.device = device;
            d.name = trimmed(device.getInfo<CL_DEVICE_NAME>());
            d.platformName = trimmed(platform.getInfo<CL_PLATFORM_NAME>());
            d.driverVersion = trimmed(device.getInfo<CL_DRIVER_VERSION>());
            d.gpu = (device.getInfo<CL_DEVICE_TYPE>() & CL_DEVICE_TYPE_GPU) != 0;
            d.globalMemoryBytes = device.getInfo<CL_DEVICE_GLOBAL_MEM_SIZE>();
            d.maxAllocationBytes = device.getInfo<CL_DEVICE_MAX_MEM_ALLOC_SIZE>();
            d.computeUnits = device.getInfo<CL_DEVICE_MAX_COMPUTE_UNITS>();
            found.push_back(std::move(d));
        }
    }
    std::stable_partition(found.begin(), found.end(), [](const OpenClDevice& d) { return d.gpu; });
    for (size_t i = 0; i < found.size(); ++i) {
        found[i].index = static_cast<int>(i);
    }
    return found;
}

std::vector<OpenClDevice> selectOpenClDevices(const DeviceSpec& spec,
                                              const std::vector<OpenClDevice>& devices) {
    std::vector<OpenClDevice> chosen;
    switch (spec.kind) {
    case DeviceKind::Cpu:
        break;
    case DeviceKind::Gpu:
        std::copy_if(devices.begin(), devices.end(), std::back_inserter(chosen),
                     [](const OpenClDevice& d) { return d.gpu; });
        if (chosen.empty()) {
            throw std::invalid_argument("--devices gpu: no OpenCL GPU on this machine");
        }
        break;
    case DeviceKind::All:
        chosen = devices;
        break;
    case DeviceKind::OpenClList:
        for (const int i : spec.indices) {
            if (i >= static_cast<int>(devices.size())) {
                throw std::invalid_argument("--devices " + spec.toString() +
                                            ": there is no "
                                            "OpenCL device " +
                                            std::to_string(i) + " (" +
                                            std::to_string(devices.size()) + " found)");
            }
            chosen.push_back(devices[size_t(i)]);
        }
        break;
    }
    return chosen;
}

} // namespace ls
