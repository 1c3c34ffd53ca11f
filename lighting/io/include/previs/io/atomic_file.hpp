// Atomic saves: the new contents go to a temporary file beside the target, reach the disk, and are
// renamed over it, so readers and a crash see the old file or the new one, never half of either.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

#include "previs/core/result.hpp"

namespace previs::io {

// Called once the temporary is complete on disk, just before it is renamed over the target. A test
// seam: an error (or a process killed here) plays an interrupted save.
using BeforeRename = std::function<Result<void>(const std::filesystem::path& temporary)>;

// Writes `content` to `file` atomically. On failure the temporary is removed, any old file is
// untouched, and the message names the file, the step and the system's reason:
// "FILE: cannot save: rename: Is a directory".
Result<void> write_file_atomic(const std::filesystem::path& file, std::string_view content,
                               const BeforeRename& before_rename = {});

// A temporary beside a target, for writers that produce a file in steps or through another
// program (ffmpeg). Its name is hidden, unpredictable and ends in the target's extension
// (".STEM.tmpPID-RANDOM.EXT": programs pick the format by it); it is created with O_EXCL, so it is
// never a file or link someone else left. Creating one first removes the temporaries that earlier
// saves of the same target left when their process died. Removed on destruction unless committed.
class TemporaryFile {
public:
    // `what` starts the messages: "FILE: WHAT: STEP: REASON".
    static Result<TemporaryFile> create(const std::filesystem::path& target, std::string_view what);
    TemporaryFile(TemporaryFile&& other) noexcept;
    TemporaryFile& operator=(TemporaryFile&&) = delete;
    TemporaryFile(const TemporaryFile&) = delete;
    ~TemporaryFile();

    const std::filesystem::path& path() const { return path_; }
    Result<void> write(std::string_view bytes);
    // Closes, flushes to disk, renames over the target and syncs the directory. On failure the
    // temporary is removed and the target untouched.
    Result<void> commit(const BeforeRename& before_rename = {});

private:
    TemporaryFile(std::filesystem::path target, std::filesystem::path path, std::string what, int fd);
    Error failure(std::string_view step, int error) const;

    std::filesystem::path target_;
    std::filesystem::path path_;  // empty once committed or moved from
    std::string what_;
    int fd_ = -1;
};

}  // namespace previs::io
