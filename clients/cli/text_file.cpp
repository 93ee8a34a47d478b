// Text output files; see text_file.h.
#include "text_file.h"

#include <fstream>
#include <stdexcept>

namespace ls::cli {

void writeTextFile(const std::string& path, const std::string& text) {
    std::ofstream out(path);
    out << text << '\n';
    if (!out) {
        throw std::runtime_error(path + ": cannot write the file");
    }
}

} // namespace ls::cli
