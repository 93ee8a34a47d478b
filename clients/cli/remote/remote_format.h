// What the remote subcommands share for showing and saving answers: numbers with units (bytes,
// counts, vectors in metres), the --select / --lpe options as an API Selection, messages as JSON,
// and binary output files.
#pragma once

#include "lightscope/v1/common.pb.h"
#include "lightscope/v1/sessions.pb.h"
#include "selection_options.h"

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace ls::cli {

// "512 B", "12.3 KiB", "4.56 MiB", "1.20 GiB".
std::string formatBytes(uint64_t bytes);

// "950", "12.3 k", "4.56 M", "1.2 G" (photons, photons/s).
std::string formatCount(double count);

// "(x, y, z)" with up to 4 significant digits; the caller appends the unit.
std::string formatVec(const lightscope::v1::Vec3& v);
std::string formatRgb(const lightscope::v1::Rgb& c);

// values[first .. first + 2] as a Vec3 (from numberList).
lightscope::v1::Vec3 vec3(const std::vector<float>& values, size_t first);

// The preset, or the expression when one is given (the server compiles and checks it).
lightscope::v1::Selection selectionProto(const SelectionOptions& options);

// The message as JSON with the .proto field names (64-bit integers as strings, as ProtoJSON
// writes them; bytes as base64: clear big payloads first).
nlohmann::json messageJson(const google::protobuf::Message& message);

// Writes `bytes` to `path`; throws std::runtime_error naming the file when that fails.
void writeBinaryFile(const std::string& path, std::string_view bytes);

// The file name part of a path ("out/probe.raw" -> "probe.raw"), for sidecars naming their data.
std::string fileName(const std::string& path);

} // namespace ls::cli
