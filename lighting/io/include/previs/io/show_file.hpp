// Show files (JSON): the venue, exposure, house light, the spots with their gobos, and the rig:
// moving heads of fixture types (built-in or files) with their patch and initial looks.
// The format is documented in docs/show-format.md.
#pragma once

#include <filesystem>

#include "previs/core/result.hpp"
#include "previs/core/show.hpp"

namespace previs::io {

// Where gobo names ("star") are looked up: DIR/star.png. Paths ("my/gobo.png") are taken
// relative to the show file instead.
std::filesystem::path default_gobo_dir();

// Reads the show, its venue, meshes, fixture types and gobo images: the spots' and every image
// the rig's gobo wheels name (and "open"), each once. Fixture types named bare are built-in
// (io::builtin_profile_dir()). Nothing is returned half-loaded.
Result<Show> load_show(const std::filesystem::path& file,
                       const std::filesystem::path& gobo_dir = default_gobo_dir());

}  // namespace previs::io

namespace previs::io {

// Adds every gobo image of `gobo_dir` (NAME.png) that the show does not hold yet, so that a
// gobo picker can offer them all. Sorted by name; nothing is added if one fails to load.
Result<void> add_gobo_library(Show& show, const std::filesystem::path& gobo_dir = default_gobo_dir());

}  // namespace previs::io
