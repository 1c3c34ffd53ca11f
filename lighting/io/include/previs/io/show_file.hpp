// Show files (JSON): the venue, exposure, house light, and the rig: every light, a fixture of a
// fixture type (built-in or a file) with its patch and initial look. The format is documented in
// docs/show-format.md.
#pragma once

#include <filesystem>

#include "previs/core/result.hpp"
#include "previs/core/show.hpp"

namespace previs::io {

// Where gobo names ("star") are looked up: DIR/star.png. Paths ("my/gobo.png") in a fixture type's
// wheels are taken relative to the type file instead.
std::filesystem::path default_gobo_dir();

// Reads the show, its venue, meshes, fixture types and gobo images: every image the rig's gobo
// wheels name (and "open"), each once. Fixture types named bare are built-in
// (io::builtin_profile_dir()). A show with the old `spots` is refused with a message saying how
// to write them as fixtures. Nothing is returned half-loaded.
Result<Show> load_show(const std::filesystem::path& file,
                       const std::filesystem::path& gobo_dir = default_gobo_dir());

}  // namespace previs::io

namespace previs::io {

// Adds every gobo image of `gobo_dir` (NAME.png) that the show does not hold yet, so that a
// gobo picker can offer them all. Sorted by name; nothing is added if one fails to load.
Result<void> add_gobo_library(Show& show, const std::filesystem::path& gobo_dir = default_gobo_dir());

}  // namespace previs::io
