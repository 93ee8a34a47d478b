// Shared modules loaded on first use (dlopen). Heavy third-party libraries (OpenImageIO with its
// hundreds of dependencies, OpenVDB) live in modules of their own, so a program loads them only
// when it first reads or writes such a file: `lightscope --help` and the remote commands start
// without them.
#pragma once

#include <stdexcept>
#include <string>

namespace ls {

// The address of `symbol` in the module built at `builtPath`, loading the module on first use.
// The module is looked for next to the running executable (same file name) first, then at
// `builtPath`. Throws std::runtime_error naming the module and the loader's reason.
void* moduleSymbol(const std::string& builtPath, const char* symbol);

// A module's table of functions: `entry` is an extern "C" function returning a pointer to a
// static Api whose first member is `int abiVersion`; a module built from other sources (an
// older build) is refused by that number. Callers keep the reference in a function-local static.
template <class Api>
const Api& loadModule(const std::string& builtPath, const char* entry, int abiVersion) {
    using Entry = const Api* (*)();
    const Api* api = reinterpret_cast<Entry>(moduleSymbol(builtPath, entry))();
    if (api == nullptr || api->abiVersion != abiVersion) {
        throw std::runtime_error(builtPath + ": the module does not match this program (rebuild "
                                             "both from the same sources)");
    }
    return *api;
}

} // namespace ls
