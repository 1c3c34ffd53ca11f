// The window's Show panel: the show saved atomically (the "save show" button, or ctrl+S while no
// text field has focus), autosaved while it has unsaved changes, a newer autosave offered for
// recovery at start, an MVR imported into it or the show exported as one, the exposure
// (exposure_panel.hpp) and the haze (haze_panel.hpp).
#pragma once

#include <chrono>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "exposure_panel.hpp"
#include "haze_panel.hpp"
#include "previs/core/result.hpp"
#include "previs/core/show.hpp"
#include "previs/core/autosave_clock.hpp"

namespace previs::app {

struct ShowPanelState {
    std::filesystem::path file;  // where the show is saved: the file it was opened from
    // What edits the show (the rig, the looks, the exposure, the haze) calls changes.changed(now); the
    // autosave then follows AutosaveClock::kDelay later.
    AutosaveClock changes;
    std::string message;  // the last save, recovery, import, export or error, shown in the panel
    std::string mvr;      // the MVR file to import or export, relative to the show's folder
    // An MVR imported into a copy of the show, for the window to put in (rig_view's put_imported).
    std::optional<Show> imported;
    std::optional<std::filesystem::path> recovery;  // a newer autosave, offered at start
    ExposureState exposure;
    HazeState haze;
};

// The state for the show opened from `file`, with its autosave offered when newer. A show opened
// from an MVR is saved as a show file beside it (SCENE.json, or SCENE 2.json... where that is
// taken), never over the MVR.
ShowPanelState open_show_panel(const std::filesystem::path& file);

// Saves the show over its file (the message says so, or why not); whether it saved.
bool save_show_file(const Show& show, ShowPanelState& state);

// The MVR `file` (relative to the show's folder) imported into a copy of the show, left in
// state.imported for the window to put in; or the show exported as `file`. The message says what
// was done, or why not; whether it was.
bool import_mvr_file(const Show& show, ShowPanelState& state, const std::string& file);
bool export_mvr_file(const Show& show, ShowPanelState& state, const std::string& file);

// The panel's sections (inside a window the caller opened), ctrl+S, and the autosave when due.
// `frame_air` is the air of the frame being drawn (control::Frame::atmosphere).
void show_panel(Show& show, ShowPanelState& state, const Atmosphere& frame_air, AutosaveClock::Time now);

// The recovery prompt (a modal): call it after every other window of the frame. Returns the
// recovered show (gobo library added) when the designer chose it and `accept` took it (what
// depends on the rig, such as the cue list, fits it): the window then reopens it in place of its
// show. It has changes then (not saved yet), already in the autosave. Refused, nothing changes.
using AcceptShow = std::function<Result<void>(const Show&)>;
std::optional<Show> show_recovery_prompt(ShowPanelState& state, AutosaveClock::Time now,
                                         const AcceptShow& accept);

// When the window closes: changes the autosave lacks go into it, so that the next start offers
// them.
void close_show_panel(const Show& show, ShowPanelState& state);

}  // namespace previs::app
