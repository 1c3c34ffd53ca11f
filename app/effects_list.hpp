// The window's list of the effects on stage, in the cue panel: the programmer's, each with a stop
// button (and one to stop them all), and those the cues run, which a cue or RELEASE stops. Each
// as the command-line words that make it (effect_words). The widgets only: what starting and
// stopping does is previs::ShowSession's.
#pragma once

#include "previs/core/show_session.hpp"

namespace previs::app {

// `output` is this frame's playback output, `t` the show clock.
void effects_list(ShowSession& session, const PlaybackState& output, double t);

}  // namespace previs::app
