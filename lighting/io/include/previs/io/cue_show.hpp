// A show file and its cue list opened for the headless cue commands (`previs replay`, `previs
// stills`, `previs bench --stills`), checked before any GL work, and its cameras and cues looked up
// as a command line writes them, each with a one-line error naming the file.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "previs/core/cue.hpp"
#include "previs/core/result.hpp"
#include "previs/core/show.hpp"

namespace previs::io {

// cue_file_of, required to exist: a show without a cue file is an error naming the show and the
// option (`option_name`, --cues or --cue-file; empty: none) that gives one.
Result<std::filesystem::path> existing_cue_file(const Show& show, const std::filesystem::path& show_file,
                                                const std::filesystem::path& option, std::string_view option_name);

// A show and its cue list, read and checked before any GL work, so that a bad request fails at
// once (and on a machine without GL, with its own message).
struct CueShow {
    Show show;
    std::filesystem::path cue_file;
    CueList list;
};

// The show and its cue list read against its rig; an empty list is an error too (there is nothing
// to replay or still). `ev` (--ev): the exposure instead of the show's.
Result<CueShow> open_cue_show(const std::filesystem::path& show_file, const std::filesystem::path& cue_option,
                              std::string_view option_name, std::optional<float> ev = {});

// For `previs stills`: as open_cue_show, except that a show with no cue file of its own (and none
// given as `cue_option`) opens with an empty list and an empty cue_file: an MVR or a show just
// made, whose stills are the show's look.
Result<CueShow> open_show_for_stills(const std::filesystem::path& show_file, const std::filesystem::path& cue_option,
                                     std::string_view option_name, std::optional<float> ev = {});

// "1, 2, 2.5, ..." for messages: the first cues of the list, then how many in all.
std::string cue_numbers(const CueList& list);
// A cue by its number as written on the command line; `what` names the option in the message.
Result<std::size_t> cue_index(const CueList& list, const std::filesystem::path& cue_file, std::string_view what,
                              std::string_view number);

// "foh, side, top": the show's cameras (Show::cameras), the venue's then the saved ones.
std::string camera_names(const Show& show);
// A camera of Show::cameras by name (empty: the first); unknown: "SHOW: unknown camera "x"
// (cameras: foh, side)".
Result<std::size_t> camera_index(const Show& show, const std::filesystem::path& show_file, const std::string& name);

// "1, 2.5, 4-6": numbers and inclusive ranges of cue numbers (a cue number has no sign, so '-'
// can only be a range); the cues in list order, each once. Empty: every cue. `cue_file` names the
// list in messages (`--cues: ...`).
Result<std::vector<std::size_t>> choose_cues(const CueList& list, const std::filesystem::path& cue_file,
                                             std::string_view text);

// A still's file name: "cue-2.5-foh.png", the camera's name with anything but letters, digits,
// '.', '_' and '-' as '_' (file_part).
std::string file_part(std::string_view name);
std::string still_file(std::string_view cue_number, std::string_view camera);
// The still of the show's look (a show without a cue list): "look-foh.png".
std::string look_still_file(std::string_view camera);

// Refuses two of `cameras` (indices into Show::cameras) whose stills would share a file name
// ("foh 2" and "foh/2", or one name twice): one would silently overwrite the other.
Result<void> check_distinct_files(const Show& show, const std::filesystem::path& show_file,
                                  const std::vector<std::size_t>& cameras);

}  // namespace previs::io
