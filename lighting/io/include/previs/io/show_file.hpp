// Show files (JSON): the venue, exposure, house light, and the rig: every light, a fixture of a
// fixture type (built-in or a file) with its patch and initial look. Read, and written back
// atomically with an autosave beside the file for recovery (autosave.hpp). The format is
// documented in docs/show-format.md.
#pragma once

#include <filesystem>

#include "previs/core/result.hpp"
#include "previs/core/show.hpp"
#include "previs/io/autosave.hpp"

namespace previs::io {

// Where gobo names ("star") are looked up: DIR/star.png. Paths ("my/gobo.png") in a fixture type's
// wheels are taken relative to the type file instead.
std::filesystem::path default_gobo_dir();

// Reads the show, its venue, meshes, fixture types and gobo images: every image the rig's gobo
// wheels name (and "open"), each once. Fixture types named bare are built-in
// (io::builtin_profile_dir()). A show with the old `spots` is refused with a message saying how
// to write them as fixtures. Nothing is returned half-loaded. An .mvr is opened as a show
// (load_mvr_show, mvr_file.hpp).
Result<Show> load_show(const std::filesystem::path& file, const std::filesystem::path& gobo_dir = default_gobo_dir());

// The text of `show` as a show file at `file`: the venue and the fixture type files as the show
// names them (relative to the folder it was read from: save it there), the cue file relative to
// `file`'s folder, the exposure, the house light, and the rig, each fixture's look written as
// explicit physical values (wheel slots by name where the name is unambiguous), so that
// load_show gives back the same show and saving that gives the same bytes.
// Precondition: one type_refs entry per rig type and one fixture_states entry per rig fixture, in
// the same order (as load_show gives them), each state's wheel slots within its type's wheels.
std::string show_to_json(const Show& show, const std::filesystem::path& file);

// Writes show_to_json atomically: a failed save leaves the previous file intact.
Result<void> save_show(const std::filesystem::path& file, const Show& show);
// The same into autosave_path(file); a newer one (newer_autosave(file)) is recovered with
// load_show(autosave_path(file)).
Result<void> autosave_show(const std::filesystem::path& file, const Show& show);

}  // namespace previs::io

namespace previs::io {

// Adds every gobo image of `gobo_dir` (NAME.png) that the show does not hold yet, so that a
// gobo picker can offer them all. Sorted by name; nothing is added if one fails to load.
Result<void> add_gobo_library(Show& show, const std::filesystem::path& gobo_dir = default_gobo_dir());

}  // namespace previs::io
