// Test backend choice; see test_backend.h.
#include "support/test_backend.h"

#include <cstdlib>
#include <gtest/gtest.h>

namespace ls::test {

DeviceSpec testDevices() {
    const char* text = std::getenv("LIGHTSCOPE_TEST_DEVICES");
    return text && *text ? parseDeviceSpec(text) : DeviceSpec{};
}

TracerBackend makeTestTracer(const Accel& accel, ThreadPool& pool, const TraceSettings& settings) {
    TracerBackend backend = makePhotonTracer(accel, pool, settings, testDevices());
    EXPECT_EQ(backend.fallbackReason, "") << "LIGHTSCOPE_TEST_DEVICES asked for OpenCL";
    return backend;
}

} // namespace ls::test
