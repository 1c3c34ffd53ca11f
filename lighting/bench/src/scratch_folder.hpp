// A folder for a bench's files, removed with everything in it when done.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>
#include <utility>

#include "previs/core/result.hpp"

namespace previs::bench {

class ScratchFolder {
public:
    static Result<ScratchFolder> create() {
        std::error_code ec;
        const std::filesystem::path dir =
            std::filesystem::temp_directory_path() / ("previs-bench-" + std::to_string(::getpid()));
        std::filesystem::create_directories(dir, ec);
        if (ec) return fail(dir.string() + ": cannot create the folder: " + ec.message());
        return ScratchFolder(dir);
    }
    ScratchFolder(ScratchFolder&& other) noexcept : dir_(std::exchange(other.dir_, {})) {}
    ScratchFolder& operator=(ScratchFolder&&) = delete;
    ~ScratchFolder() {
        if (dir_.empty()) return;
        std::error_code ignored;
        std::filesystem::remove_all(dir_, ignored);
    }
    const std::filesystem::path& path() const { return dir_; }

private:
    explicit ScratchFolder(std::filesystem::path dir) : dir_(std::move(dir)) {}
    std::filesystem::path dir_;
};

}  // namespace previs::bench
