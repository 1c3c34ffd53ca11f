// What `previs replay`, `previs stills` and `bench --stills` share: the show and its cue list
// checked before any GL work, a headless renderer, cameras and cue numbers looked up with
// one-line errors, a progress bar, and a Ctrl-C that stops cleanly. The rig at a moment of
// playback is FrameStep::at's.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "previs/core/cue.hpp"
#include "previs/core/result.hpp"
#include "previs/core/show.hpp"
#include "headless.hpp"
#include "stop_signal.hpp"

namespace previs::app {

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
// to replay or still).
Result<CueShow> open_cue_show(const std::filesystem::path& show_file, const std::filesystem::path& cue_option,
                              std::string_view option_name, std::optional<float> ev = {});

// "1, 2, 2.5, ..." for messages: the first cues of the list, then how many in all.
std::string cue_numbers(const CueList& list);
// A cue by its number as written on the command line; `what` names the option in the message.
Result<std::size_t> cue_index(const CueList& list, const std::filesystem::path& cue_file, std::string_view what,
                              std::string_view number);

// "stills [#####.....] 12/24 cue 5.5 foh" redrawn in place on standard error, only when that is a
// terminal (a log file gets no carriage-return noise); the line is cleared when done.
class ProgressBar {
public:
    ProgressBar(std::string title, std::size_t total);
    ~ProgressBar() { clear(); }
    ProgressBar(const ProgressBar&) = delete;
    ProgressBar& operator=(const ProgressBar&) = delete;

    void show(std::size_t done, std::string_view what);
    void clear();

private:
    std::string title_;
    std::size_t total_;
    bool terminal_;
    bool drawn_ = false;
};

}  // namespace previs::app
