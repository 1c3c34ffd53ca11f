// The window's cue list: playback (GO with the space bar, BACK with backspace, GOTO the selected
// cue with enter, RELEASE), fade progress, and editing (record the programmer into a new cue,
// update, delete, renumber, label, times), saved atomically and autosaved while it has changes.
// The widgets only: what an edit does and when it is autosaved is previs::CueSession's.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "previs/core/cue_session.hpp"
#include "previs/core/playback.hpp"
#include "previs/core/show.hpp"
#include "previs/core/stage.hpp"
#include "window_layout.hpp"

namespace previs::app {

struct CuePanelState {
    std::filesystem::path file;  // where the list is saved
    CueSession session;
    std::optional<std::size_t> selected;
    std::string record_number;   // empty: the next whole number after the last cue
    std::string number_edit;     // the selected cue's number, being edited
    std::string message;         // the last save, refusal or error, shown in the panel
    std::optional<std::filesystem::path> recovery;  // a newer autosave, offered at start
};

// The panel; `output` is this frame's playback output, `t` the show clock and `now` the stage's.
// Keys work while no text field has focus. Call it after every other window of the frame (it may
// open the recovery prompt, a modal).
// It docks below the view.
void cue_panel(const Show& show, Stage& stage, Playback& playback, CuePanelState& state,
               const PlaybackState& output, double t, Stage::Time now, WindowLayout& layout);

// Saves the list over its file (the message says so, or why not); whether it saved.
bool save_cue_list(const Show& show, CuePanelState& state);

// Writes the autosave when the session has it due (io::autosave_session), or with `closing`
// whatever it lacks; a failure is shown in the panel, or with `closing` on stderr.
void autosave(const Show& show, CuePanelState& state, Stage::Time now, bool closing = false);

}  // namespace previs::app
