// The tracer backend the tests run on: LIGHTSCOPE_TEST_DEVICES holds a `--devices` value (cpu by
// default; opencl:0 runs every physics, probe and tool test on the first OpenCL device, PoCL in
// CI). A backend that falls back to Embree fails the test, so an OpenCL run cannot pass quietly
// on the CPU.
#pragma once

#include "device/tracer_backend.h"

namespace ls::test {

DeviceSpec testDevices();

// makePhotonTracer with testDevices(), failing the test when it fell back to Embree.
TracerBackend makeTestTracer(const Accel& accel, ThreadPool& pool, const TraceSettings& settings);

} // namespace ls::test
