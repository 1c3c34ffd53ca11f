// Fixture type files (JSON): a fixture's data sheet and DMX chart, read into a FixtureType.
// The format is documented in docs/fixture-type-format.md; built-in types live in
// lighting/profiles/.
#pragma once

#include <filesystem>

#include "previs/core/fixture_type.hpp"
#include "previs/core/result.hpp"
#include "previs/io/show_file.hpp"

namespace previs::io {

// Where the built-in fixture types are: DATA/lighting/profiles, DATA being $PREVIS_DATA_DIR when
// set, else the source tree.
std::filesystem::path builtin_profile_dir();

// Reads and validates a fixture type. Gobo wheel slots name images of `gobo_dir` (NAME.png),
// each of which must exist. The first problem found comes back as one line naming the file, the
// JSON path and the value; nothing is returned half-read.
Result<FixtureType> load_fixture_type(const std::filesystem::path& file,
                                      const std::filesystem::path& gobo_dir = default_gobo_dir());

}  // namespace previs::io
