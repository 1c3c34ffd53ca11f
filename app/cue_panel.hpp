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
#include "window_layout.hpp"

namespace previs::app {

struct CuePanelState {
    std::filesystem::path file;  // where the list is saved
    CueList list;
    Playback playback;
    std::optional<std::size_t> selected;
    std::string record_number;   // empty: the next whole number after the last cue
    std::string number_edit;     // the selected cue's number, being edited
    bool dirty = false;          // changes not saved to `file`
    std::chrono::steady_clock::time_point changed{};  // the first change since the last (auto)save
    bool autosaved = false;      // the changes since the last save are in the autosave
    std::string message;         // the last save, refusal or error, shown in the panel
    std::optional<std::filesystem::path> recovery;  // a newer autosave, offered at start
};

// The playback's output at `t` seconds on the window's clock.
PlaybackState playback_state(const CuePanelState& state, const Show& show, double t);

// The panel; `output` is this frame's playback_state. Keys work while no text field has focus.
// Call it after every other window of the frame (it may open the recovery prompt, a modal); it
// docks below the view.
void cue_panel(const Show& show, Stage& stage, CuePanelState& state, const PlaybackState& output, double t,
               Stage::Time now, WindowLayout& layout);

// The list changed outside the panel (a rig edit, an undo): marked for saving and autosaved as
// the panel's own edits are.
void list_changed(CuePanelState& state);

// Writes the autosave once the list has changes `every` old (at once for a recorded, updated,
// renumbered or deleted cue), so the designer's work survives a crash or a kill.
void autosave(const Show& show, CuePanelState& state, std::chrono::steady_clock::duration every);

}  // namespace previs::app
