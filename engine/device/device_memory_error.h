// The refusal of a scene or tool set that does not fit a render device's memory; what() names
// the device and the sizes. The server answers it with RESOURCE_EXHAUSTED.
#pragma once

#include <stdexcept>

namespace ls {

class DeviceMemoryError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

} // namespace ls
