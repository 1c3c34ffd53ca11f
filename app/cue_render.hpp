// What `previs replay` and `previs stills` share: the show and its cue list checked before any GL
// work, cameras and cue numbers looked up with one-line errors (io::open_cue_show and its
// fellows), a headless renderer, a progress bar, and a Ctrl-C that stops cleanly. The rig at a
// moment of playback is FrameStep::at's.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "headless.hpp"
#include "previs/io/cue_show.hpp"
#include "stop_signal.hpp"

namespace previs::app {

using io::CueShow;
using io::cue_index;
using io::open_cue_show;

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
