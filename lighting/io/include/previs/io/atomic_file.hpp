// Atomic saves: the new contents go to a temporary file beside the target, reach the disk, and are
// renamed over it, so readers and a crash see the old file or the new one, never half of either.
#pragma once

#include <filesystem>
#include <functional>
#include <string_view>

#include "previs/core/result.hpp"

namespace previs::io {

// Writes `content` to `file` atomically. On failure the temporary is removed, any old file is
// untouched, and the message names the file, the step and the system's reason:
// "FILE: cannot save: rename: Is a directory".
Result<void> write_file_atomic(const std::filesystem::path& file, std::string_view content);

// Called once the temporary is complete on disk, just before it is renamed over the target. A test
// seam: an error (or a process killed here) plays an interrupted save.
using BeforeRename = std::function<Result<void>(const std::filesystem::path& temporary)>;
Result<void> write_file_atomic(const std::filesystem::path& file, std::string_view content,
                               const BeforeRename& before_rename);

// For writers that must create the file themselves (an image library given a path): a temporary
// name beside `file`, hidden, unique in this process, ending in file's extension (libraries pick
// the format from it).
std::filesystem::path temporary_path(const std::filesystem::path& file);

// Flushes the finished `temporary` to disk and renames it over `file`, then syncs the directory.
// On failure removes the temporary; the message is "FILE: WHAT: STEP: REASON".
Result<void> replace_with_temporary(const std::filesystem::path& file, const std::filesystem::path& temporary,
                                    std::string_view what = "cannot save", const BeforeRename& before_rename = {});

}  // namespace previs::io
