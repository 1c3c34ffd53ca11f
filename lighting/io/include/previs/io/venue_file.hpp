// Venue files (JSON): materials, objects (primitives and mesh files) and named cameras.
// The format is documented in docs/show-format.md.
#pragma once

#include <filesystem>

#include "previs/core/result.hpp"
#include "previs/core/show.hpp"

namespace previs::io {

// An .mvr's venue is read by load_mvr_venue (mvr_file.hpp).
Result<Venue> load_venue(const std::filesystem::path& file);

}  // namespace previs::io
