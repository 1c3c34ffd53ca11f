#include "oiio_module.hpp"

#include <dlfcn.h>

#include <filesystem>
#include <mutex>
#include <system_error>
#include <vector>

namespace previs::io {

namespace {

constexpr const char* kModuleName = "previs_oiio.so";

// The folder of the running executable: an installed previs keeps the module beside itself.
std::filesystem::path executable_dir() {
    std::error_code ec;
    const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    return ec ? std::filesystem::path() : exe.parent_path();
}

Result<const OiioCodec*> load() {
    // Never a relative path: a module in the working folder is not previs's.
    std::vector<std::filesystem::path> candidates;
    if (const auto dir = executable_dir(); !dir.empty()) candidates.push_back(dir / kModuleName);
    candidates.emplace_back(PREVIS_OIIO_MODULE);
    std::string tried;
    for (const std::filesystem::path& file : candidates) {
        std::error_code ec;
        if (!std::filesystem::exists(file, ec)) {
            tried += (tried.empty() ? "" : ", ") + file.string();
            continue;
        }
        // RTLD_LOCAL: OpenImageIO's symbols stay the module's. Never closed: its plugins and
        // threads live to the end of the process.
        void* module = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!module) return fail(file.string() + ": cannot load OpenImageIO's module: " + dlerror());
        const auto entry = reinterpret_cast<const OiioCodec* (*)()>(dlsym(module, "previs_oiio_codec"));
        if (!entry) return fail(file.string() + ": not previs's OpenImageIO module: " + dlerror());
        return entry();
    }
    return fail(std::string("OpenImageIO's module ") + kModuleName + " is not installed (looked for " + tried + ")");
}

}  // namespace

Result<const OiioCodec*> oiio_codec() {
    static std::once_flag once;
    static Result<const OiioCodec*> codec = fail("not loaded");
    std::call_once(once, [] { codec = load(); });
    return codec;
}

}  // namespace previs::io
