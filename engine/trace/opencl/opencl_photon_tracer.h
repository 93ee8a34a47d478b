// The OpenCL photon tracer: the PhotonTracer interface on one or more OpenCL devices. Each device
// holds the packed scene (DeviceScene) and traces a range of the pass's photons with the kernels
// in kernels/; photon i of pass p draws from its own Philox stream, so the batch is the same for
// any device count, split or work-group size. A pass is split between devices by their measured
// speed, so that a slow device gets fewer photons and all finish together.
#pragma once

#include "device/device_memory_error.h"
#include "device/opencl_devices.h"
#include "trace/opencl/device_scene.h"
#include "trace/photon_tracer.h"

#include <memory>
#include <vector>

namespace ls {

struct OpenClTraceOptions {
    size_t workGroupSize = 0;                  // 0 = the driver's choice
    size_t passBufferBytes = size_t(64) << 20; // per device: path vertices of one launch
    uint64_t memoryBudgetBytes = 0;            // per device; 0 = 90 % of the device's global memory
};

class OpenClPhotonTracer final : public PhotonTracer {
public:
    // Packs and uploads the scene to every device and builds the kernels (from the disk cache
    // when it has them). Throws UnsupportedOnDevice, ProgramBuildError, DeviceMemoryError, or
    // cl::Error for a device that fails.
    OpenClPhotonTracer(const Scene& scene, TraceSettings settings,
                       std::vector<OpenClDevice> devices, OpenClTraceOptions options = {});
    ~OpenClPhotonTracer() override;

    // Traces every pass in full: `cutShort` is not looked at (a kernel launch is not split).
    void trace(uint32_t pass, uint64_t photonCount, SegmentBatch& batch,
               const std::atomic<bool>* cutShort = nullptr) override;

    size_t deviceCount() const { return devices_.size(); }
    // Photons each device traced in the last pass (the speed-balanced split).
    std::vector<uint64_t> lastSplit() const;

private:
    struct Device;
    void traceRange(Device& device, uint32_t pass, size_t firstBlock, size_t blockCount,
                    SegmentBatch& batch, std::vector<EnergyTally>& tallies) const;

    TraceSettings settings_;
    OpenClTraceOptions options_;
    DeviceScene scene_;
    std::vector<std::unique_ptr<Device>> devices_;
};

// The kernels' source (kernels/*.cl, embedded at build time).
extern const char* const kPhotonKernelSource;

} // namespace ls
