// The window's cue list: playback (GO with the space bar, BACK with backspace, GOTO the selected
// cue with enter, RELEASE), fade progress, and editing (record the programmer into a new cue,
// update, delete, renumber, label, times), saved atomically and autosaved while it has changes,
// and the effects on stage (effects_list.hpp).
// The widgets only: what an edit does and when it is autosaved is previs::CueSession's, and the
// session (ShowSession) saves it.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "previs/core/show_session.hpp"
#include "previs/io/session_files.hpp"
#include "window_layout.hpp"

namespace previs::app {

struct CuePanelState {
    std::optional<std::size_t> selected;
    std::string record_number;                      // what record takes: "5 fade 3"; empty: the next number
    std::string number_edit;                        // the selected cue's number, being edited
    std::string message;                            // the last save, refusal or error, shown in the panel
    std::optional<std::filesystem::path> recovery;  // a newer autosave, offered at start
};

// The panel; `output` is this frame's playback output, `t` the show clock and `now` the stage's.
// Keys work while no text field has focus. Call it after every other window of the frame (it may
// open the recovery prompt, a modal).
// It docks below the view.
void cue_panel(ShowSession& session, io::SessionFiles& files, CuePanelState& state, const PlaybackState& output,
               double t, Stage::Time now, WindowLayout& layout);

// Saves the list over its file (the message says so, or why not); whether it saved.
bool save_cue_list(ShowSession& session, io::SessionFiles& files, CuePanelState& state);

}  // namespace previs::app
