// The window's cue list: playback (GO with the space bar, BACK with backspace, GOTO the selected
// cue with enter, RELEASE), fade progress, and editing (record the programmer into a new cue,
// update, delete, renumber, label, times), saved atomically and autosaved while it has changes.
#pragma once

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>

#include "previs/core/playback.hpp"
#include "previs/core/show.hpp"
#include "previs/core/stage.hpp"
#include "previs/core/unsaved_changes.hpp"

namespace previs::app {

struct CuePanelState {
    std::filesystem::path file;  // where the list is saved
    CueList list;
    Playback playback;
    std::optional<std::size_t> selected;
    std::string record_number;   // empty: the next whole number after the last cue
    std::string number_edit;     // the selected cue's number, being edited
    UnsavedChanges changes{std::chrono::seconds(5)};  // since the list was last saved to `file`
    std::string message;         // the last save, refusal or error, shown in the panel
    std::optional<std::filesystem::path> recovery;  // a newer autosave, offered at start
};

// The playback's output at `t` seconds on the window's clock.
PlaybackState playback_state(const CuePanelState& state, const Show& show, double t);

// The panel; `output` is this frame's playback_state. Keys work while no text field has focus.
// Call it after every other window of the frame (it may open the recovery prompt, a modal).
void cue_panel(const Show& show, Stage& stage, CuePanelState& state, const PlaybackState& output, double t,
               Stage::Time now);

// Writes the autosave once it is due (CuePanelState::changes: 5 s after an edit, at once for a
// recorded, updated, renumbered or deleted cue), so the designer's work survives a crash or a kill.
void autosave(const Show& show, CuePanelState& state, Stage::Time now);

}  // namespace previs::app
