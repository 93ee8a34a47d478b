// Names the calling thread, so that top -H, perf and gdb tell the server's threads apart.
#pragma once

#include <string>

namespace ls {

// Linux keeps the first 15 characters.
void nameThisThread(const std::string& name);

} // namespace ls
