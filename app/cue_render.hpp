// What `previs replay` and `previs stills` share: the show and its cue list checked before any GL
// work, cameras and cue numbers looked up with one-line errors (io::open_cue_show and its
// fellows), a headless renderer, a progress bar (io::ProgressBar), and a Ctrl-C that stops
// cleanly. The rig at a moment of playback is FrameStep::at's.
#pragma once

#include "headless.hpp"
#include "previs/io/cue_show.hpp"
#include "previs/io/progress_bar.hpp"
#include "stop_signal.hpp"

namespace previs::app {

using io::CueShow;
using io::cue_index;
using io::open_cue_show;
using io::ProgressBar;

}  // namespace previs::app
