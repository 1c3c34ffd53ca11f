// Command files: the window's command lines (core/command_line.hpp) kept in a text file, one a line,
// run in order at start (`previs SHOW --command-file FILE`), as a console's macro: a way to program
// a show from a script, and the demo's cues as a designer would type them (venues/demo/cues.commands).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "previs/core/result.hpp"

namespace previs::io {

// The largest command file read: far more than a show's programming.
inline constexpr std::uintmax_t kMaxCommandFileBytes = 1 << 20;

// The command lines of `file`, each checked by parse_command; blank lines and lines starting with
// "#" are left out. A line it cannot take is refused naming the file and the line:
// `cues.commands:12: pan: expected degrees, got "x"`.
Result<std::vector<std::string>> read_command_file(const std::filesystem::path& file);

}  // namespace previs::io
