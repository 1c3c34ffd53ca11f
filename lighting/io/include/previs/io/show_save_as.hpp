// "Save as": a show and its cue list written as a show file in another folder, naming from there
// what the show needs, so that it opens there as it did where it was: the venue and the type files
// named relative to the new folder (built-in types by their bare names, QLC+'s library by its
// "qlcplus:" names; show_to_json, portable_type_name), the gobo images coming with their types as
// before, and the cue list written beside it as NAME.cues.json. Nothing is copied: the new show
// names the files where they are.
#pragma once

#include <filesystem>

#include "previs/core/cue.hpp"
#include "previs/core/result.hpp"
#include "previs/core/show.hpp"

namespace previs::io {

// `show`, read from `show_file`, with its venue and type files named by absolute paths (built-in
// types and QLC+'s library by their names, as before): names that mean the same wherever the show
// is saved next. The window keeps its session's show so (app/window_app.cpp): its history and a
// save as then agree on what every name means.
Show with_absolute_names(Show show, const std::filesystem::path& show_file);

// Writes `show` (read from, or last saved to, `show_file`) as a show file at `new_show_file` and
// `cues` as its cue list, NEW_STEM.cues.json beside it, which the show names; creates the folder
// if it is missing; returns the cue file. All or nothing: both files are written to temporaries
// first and renamed into place only when both are complete; on failure neither is there (a file
// they would have replaced is kept, and a folder made for them removed) and the message is one
// line naming the file and why. `new_show_file` must be named .json.
Result<std::filesystem::path> save_show_as(const Show& show, const std::filesystem::path& show_file,
                                           const CueList& cues, const std::filesystem::path& new_show_file);

}  // namespace previs::io
