// Loading modules on first use; see loadable_module.h.
#include "core/loadable_module.h"

#include <dlfcn.h>
#include <filesystem>
#include <system_error>

namespace ls {

namespace {

void* openModule(const std::string& builtPath) {
    std::error_code error;
    const std::filesystem::path executable = std::filesystem::read_symlink("/proc/self/exe", error);
    const std::filesystem::path besideExecutable =
        executable.parent_path() / std::filesystem::path(builtPath).filename();
    if (!error && std::filesystem::exists(besideExecutable, error)) {
        if (void* handle = dlopen(besideExecutable.c_str(), RTLD_NOW | RTLD_LOCAL)) {
            return handle;
        }
    }
    if (void* handle = dlopen(builtPath.c_str(), RTLD_NOW | RTLD_LOCAL)) {
        return handle;
    }
    const char* reason = dlerror();
    throw std::runtime_error("cannot load the module " + builtPath + ": " +
                             (reason ? reason : "unknown reason"));
}

} // namespace

void* moduleSymbol(const std::string& builtPath, const char* symbol) {
    void* handle = openModule(builtPath); // dlopen counts references: a second open is cheap
    void* address = dlsym(handle, symbol);
    if (address == nullptr) {
        throw std::runtime_error(builtPath + ": the module has no entry point " + symbol);
    }
    return address;
}

} // namespace ls
