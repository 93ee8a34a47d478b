// The one place that turns a DeviceSpec into a photon tracer: the Embree backend for `cpu`, the
// OpenCL backend on the chosen devices otherwise. When the OpenCL backend cannot run (no such
// device, a program that does not build, a scene feature the kernels lack, a lost device) the
// reason is logged with the driver's message and the Embree backend runs instead.
#pragma once

#include "accel/accel.h"
#include "core/thread_pool.h"
#include "device/device_spec.h"
#include "trace/photon_tracer.h"

#include <memory>
#include <string>

namespace ls {

struct TracerBackend {
    std::unique_ptr<PhotonTracer> tracer;
    std::string name;           // "embree", or "opencl" followed by the devices
    std::string fallbackReason; // why OpenCL was asked for and Embree runs; empty otherwise
};

// Throws only when the scene does not fit a chosen device's memory (DeviceMemoryError, a
// std::runtime_error naming the device and the sizes): a refusal, not a fall back.
TracerBackend makePhotonTracer(const Accel& accel, ThreadPool& pool, const TraceSettings& settings,
                               const DeviceSpec& devices);

// Whether this build has the OpenCL backend.
bool openClBuilt();

} // namespace ls
