// Autosaves of the files the window edits (the cue list, the show): FILE.autosave beside the file,
// written atomically like a save (write_file_atomic). On start, an autosave newer than its file
// (or one whose file does not exist) is offered for recovery; once the file is really saved, the
// autosave is discarded.
#pragma once

#include <filesystem>
#include <optional>

#include "previs/core/result.hpp"

namespace previs::io {

std::filesystem::path autosave_path(const std::filesystem::path& file);
// The autosave of `file` if it holds changes the file lacks: it is newer, or the file is missing.
std::optional<std::filesystem::path> newer_autosave(const std::filesystem::path& file);
Result<void> discard_autosave(const std::filesystem::path& file);  // no autosave is fine

}  // namespace previs::io
