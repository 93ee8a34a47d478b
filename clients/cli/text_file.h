// Writing the text outputs of the subcommands (JSON sidecars, light paths) with one clear error.
#pragma once

#include <string>

namespace ls::cli {

// Writes `text` and a newline; throws std::runtime_error naming the file when that fails.
void writeTextFile(const std::string& path, const std::string& text);

} // namespace ls::cli
