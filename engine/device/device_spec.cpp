// `--devices` parsing; see device_spec.h.
#include "device/device_spec.h"

#include <algorithm>
#include <charconv>
#include <stdexcept>

namespace ls {

namespace {

constexpr std::string_view kForms = "expected cpu, gpu, all or opencl:N[,N...]";

[[noreturn]] void reject(std::string_view text, std::string_view why) {
    std::string message = "--devices '";
    message.append(text).append("': ").append(why).append(" (").append(kForms).append(")");
    throw std::invalid_argument(message);
}

} // namespace

std::string DeviceSpec::toString() const {
    switch (kind) {
    case DeviceKind::Cpu:
        return "cpu";
    case DeviceKind::Gpu:
        return "gpu";
    case DeviceKind::All:
        return "all";
    case DeviceKind::OpenClList:
        break;
    }
    std::string s = "opencl:";
    for (size_t i = 0; i < indices.size(); ++i) {
        if (i > 0) {
            s += ',';
        }
        s += std::to_string(indices[i]);
    }
    return s;
}

DeviceSpec parseDeviceSpec(std::string_view text) {
    if (text == "cpu") {
        return {};
    }
    if (text == "gpu") {
        return {DeviceKind::Gpu, {}};
    }
    if (text == "all") {
        return {DeviceKind::All, {}};
    }
    constexpr std::string_view prefix = "opencl:";
    if (!text.starts_with(prefix)) {
        reject(text, "unknown device");
    }
    DeviceSpec spec{DeviceKind::OpenClList, {}};
    std::string_view rest = text.substr(prefix.size());
    while (true) {
        const size_t comma = rest.find(',');
        const std::string_view item = rest.substr(0, comma);
        int index = -1;
        const auto [end, error] = std::from_chars(item.data(), item.data() + item.size(), index);
        if (item.empty() || error != std::errc() || end != item.data() + item.size() || index < 0 ||
            index > 255) {
            std::string why = "'";
            why.append(item).append("' is not a device index (0..255)");
            reject(text, why);
        }
        spec.indices.push_back(index);
        if (comma == std::string_view::npos) {
            break;
        }
        rest = rest.substr(comma + 1);
    }
    std::sort(spec.indices.begin(), spec.indices.end());
    if (std::adjacent_find(spec.indices.begin(), spec.indices.end()) != spec.indices.end()) {
        reject(text, "a device is named twice");
    }
    return spec;
}

std::string deviceSpecError(std::string_view text) {
    try {
        parseDeviceSpec(text);
        return {};
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
}

} // namespace ls
