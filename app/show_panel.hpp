// The window's Show panel: the show saved atomically (the "save show" button, or ctrl+S while no
// text field has focus) or saved as another file with its cue list ("save as"), a newer autosave offered for recovery at start, an MVR imported into it
// or the show exported as one, the exposure (exposure_panel.hpp) and the haze (haze_panel.hpp).
// The widgets only: the session (ShowSession) edits, saves and autosaves the show.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "exposure_panel.hpp"
#include "haze_panel.hpp"
#include "previs/core/result.hpp"
#include "previs/core/show_session.hpp"
#include "previs/io/session_files.hpp"

namespace previs::app {

struct ShowPanelState {
    std::string message;  // the last save, recovery, import, export or error, shown in the panel
    std::string mvr;      // the MVR file to import or export, relative to the show's folder
    std::string save_as;  // "save as": a show file, relative to the show's folder (or absolute)
    // An MVR imported into a copy of the show, for the window to put in (ShowSession::import).
    std::optional<Show> imported;
    std::optional<std::filesystem::path> recovery;  // a newer autosave, offered at start
    ExposureState exposure;
    HazeState haze;
};

// The state for the show opened from `opened` and saved to files.show_file(), with its autosave
// offered when newer.
ShowPanelState open_show_panel(const std::filesystem::path& opened, const io::SessionFiles& files);

// Saves the show over its file (the message says so, or why not); whether it saved.
bool save_show_file(ShowSession& session, io::SessionFiles& files, ShowPanelState& state);

// "Save as": the show and its cue list saved as `file` (relative to the show's folder, or
// absolute; a missing folder is made) and its NAME.cues.json, naming from there the venue and the
// type files where they are (io::save_show_as); the session goes on in the new files. The
// message says where, or why not (nothing changed then); whether it saved.
bool save_show_as_file(ShowSession& session, io::SessionFiles& files, ShowPanelState& state, const std::string& file);

// The MVR `file` (relative to the show's folder) imported into a copy of the show, left in
// state.imported for the window to put in; or the show exported as `file`. The message says what
// was done, or why not; whether it was.
bool import_mvr_file(const Show& show, const io::SessionFiles& files, ShowPanelState& state, const std::string& file);
bool export_mvr_file(const Show& show, const io::SessionFiles& files, ShowPanelState& state, const std::string& file);

// The panel's sections (inside a window the caller opened) and ctrl+S. `frame_air` is the air of
// the frame being drawn (Frame::atmosphere).
void show_panel(ShowSession& session, io::SessionFiles& files, ShowPanelState& state, const Atmosphere& frame_air,
                ShowSession::Time now);

// The recovery prompt (a modal): call it after every other window of the frame. Returns the
// recovered show (gobo library added) when the designer chose it and `accept` took it (what
// depends on the rig, such as the cue list, fits it), for ShowSession::recover. Refused, nothing
// changes.
using AcceptShow = std::function<Result<void>(const Show&)>;
std::optional<Show> show_recovery_prompt(ShowPanelState& state, const io::SessionFiles& files,
                                         const AcceptShow& accept);

}  // namespace previs::app
