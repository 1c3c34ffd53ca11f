// Show files (JSON): the venue, exposure, house light and the spots with their gobos.
// The format is documented in docs/show-format.md.
#pragma once

#include <filesystem>

#include "previs/core/result.hpp"
#include "previs/core/show.hpp"

namespace previs::io {

// Where gobo names ("star") are looked up: DIR/star.png. Paths ("my/gobo.png") are taken
// relative to the show file instead.
std::filesystem::path default_gobo_dir();

// Reads the show, its venue, meshes and gobo images. Nothing is returned half-loaded.
Result<Show> load_show(const std::filesystem::path& file,
                       const std::filesystem::path& gobo_dir = default_gobo_dir());

}  // namespace previs::io

namespace previs::io {

// Adds every gobo image of `gobo_dir` (NAME.png) that the show does not hold yet, so that a
// gobo picker can offer them all. Sorted by name; nothing is added if one fails to load.
Result<void> add_gobo_library(Show& show, const std::filesystem::path& gobo_dir = default_gobo_dir());

}  // namespace previs::io
