// Showing and saving remote answers; see remote_format.h.
#include "remote_format.h"

#include "enum_words.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <google/protobuf/util/json_util.h>
#include <stdexcept>

namespace ls::cli {

std::string formatBytes(uint64_t bytes) {
    const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB"};
    double value = double(bytes);
    int unit = 0;
    while (value >= 1024 && unit < 4) {
        value /= 1024, ++unit;
    }
    char text[32];
    if (unit == 0) {
        std::snprintf(text, sizeof text, "%llu B", static_cast<unsigned long long>(bytes));
    } else {
        std::snprintf(text, sizeof text, "%.*f %s", value < 10 ? 2 : (value < 100 ? 1 : 0), value,
                      units[unit]);
    }
    return text;
}

std::string formatCount(double count) {
    const char* suffixes[] = {"", " k", " M", " G", " T"};
    int s = 0;
    while (std::abs(count) >= 1000 && s < 4) {
        count /= 1000, ++s;
    }
    char text[32];
    std::snprintf(text, sizeof text, s == 0 ? "%.0f%s" : "%.3g%s", count, suffixes[s]);
    return text;
}

std::string formatVec(const lightscope::v1::Vec3& v) {
    char text[96];
    std::snprintf(text, sizeof text, "(%.4g, %.4g, %.4g)", double(v.x()), double(v.y()),
                  double(v.z()));
    return text;
}

std::string formatRgb(const lightscope::v1::Rgb& c) {
    char text[96];
    std::snprintf(text, sizeof text, "(%.4g, %.4g, %.4g)", double(c.r()), double(c.g()),
                  double(c.b()));
    return text;
}

lightscope::v1::Vec3 vec3(const std::vector<float>& values, size_t first) {
    lightscope::v1::Vec3 v;
    v.set_x(values.at(first));
    v.set_y(values.at(first + 1));
    v.set_z(values.at(first + 2));
    return v;
}

lightscope::v1::Selection selectionProto(const SelectionOptions& options) {
    lightscope::v1::Selection selection;
    if (options.expression.empty()) {
        selection.set_preset(
            enumValue<lightscope::v1::SelectionPreset>(options.preset, "--select"));
    } else {
        selection.set_expression(options.expression);
    }
    return selection;
}

nlohmann::json messageJson(const google::protobuf::Message& message) {
    google::protobuf::util::JsonPrintOptions print;
    print.preserve_proto_field_names = true;
    print.always_print_primitive_fields = true;
    std::string text;
    if (!google::protobuf::util::MessageToJsonString(message, &text, print).ok()) {
        throw std::runtime_error("cannot write " + message.GetTypeName() + " as JSON");
    }
    return nlohmann::json::parse(text);
}

void writeBinaryFile(const std::string& path, std::string_view bytes) {
    std::ofstream out(path, std::ios::binary);
    out.write(bytes.data(), std::streamsize(bytes.size()));
    if (!out) {
        throw std::runtime_error(path + ": cannot write the file");
    }
}

std::string fileName(const std::string& path) {
    return std::filesystem::path(path).filename().string();
}

} // namespace ls::cli
