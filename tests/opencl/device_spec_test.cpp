// `--devices` parsing: the four forms, their round trip through toString, and clear refusals.
#include "device/device_spec.h"

#include <gtest/gtest.h>
#include <stdexcept>

namespace ls {
namespace {

TEST(DeviceSpec, ParsesTheFourForms) {
    EXPECT_EQ(parseDeviceSpec("cpu"), DeviceSpec{});
    EXPECT_FALSE(parseDeviceSpec("cpu").usesOpenCl());
    EXPECT_EQ(parseDeviceSpec("gpu").kind, DeviceKind::Gpu);
    EXPECT_EQ(parseDeviceSpec("all").kind, DeviceKind::All);
    const DeviceSpec list = parseDeviceSpec("opencl:2,0");
    EXPECT_EQ(list.kind, DeviceKind::OpenClList);
    EXPECT_EQ(list.indices, (std::vector<int>{0, 2}));
    EXPECT_TRUE(list.usesOpenCl());
    for (const char* text : {"cpu", "gpu", "all", "opencl:0", "opencl:0,1,7"}) {
        EXPECT_EQ(parseDeviceSpec(text).toString(), text);
    }
}

TEST(DeviceSpec, RefusesWhatItCannotReadWithTheAcceptedForms) {
    for (const char* text : {"", "GPU", "cuda", "opencl:", "opencl:a", "opencl:1,", "opencl:-1",
                             "opencl:1,1", "opencl:256", "opencl:0 ", "opencl:+1"}) {
        try {
            parseDeviceSpec(text);
            ADD_FAILURE() << "accepted '" << text << "'";
        } catch (const std::invalid_argument& e) {
            EXPECT_NE(std::string(e.what()).find("cpu, gpu, all or opencl:N"), std::string::npos)
                << e.what();
        }
    }
}

} // namespace
} // namespace ls
