// The window's rig building around its panels: the Patch tab (undo, redo and the patch panel),
// rig edits and undo steps put into the session between frames (so no part of a frame sees the
// rig change under it), the clicks that hang fixtures, and the selection drawn over the 3D view.
#pragma once

#include <span>
#include <vector>

#include "fixture_panel.hpp"
#include "patch_panel.hpp"
#include "previs/core/camera.hpp"
#include "previs/core/raycast.hpp"
#include "previs/core/show_session.hpp"
#include "window_layout.hpp"

namespace previs::app {

struct RigEditor {
    PatchPanelState patch;
    bool undo = false, redo = false;  // asked for by the buttons
};

// The Patch tab, inside a window the caller opened.
void rig_panel(ShowSession& session, RigEditor& editor, const FixturePanelState& fixtures);

// At the start of a frame, before anything reads the rig: an undo or redo (the buttons, or ctrl+Z
// and ctrl+shift+Z while no text field has focus), or else the patch panel's pending edit, put
// into the session. Then, unless something is being dragged or typed, what the show is now
// becomes the history's current state (ShowSession::commit). What changed, for the window.
SessionChange edit_rig(ShowSession& session, RigEditor& editor, Stage::Time now);

// A click in the view along `ray`: in a hang mode, the point on the venue it meets hangs the
// selection (see hang_click). Returns whether it used the click.
bool rig_click(const Show& show, RigEditor& editor, const FixturePanelState& fixtures, const Ray& ray);

// Over the 3D view (behind the panels): an outline of each selected fixture's body, the truss's
// first click, and with labels on every fixture's number.
void rig_overlay(const Show& show, const RigEditor& editor, const FixturePanelState& fixtures, const Camera& camera,
                 const ViewRect& view);

// The selected fixtures' indices, in the selection's order (a cell's fixture once).
std::vector<std::size_t> selected_fixtures(const FixturePanelState& fixtures);

}  // namespace previs::app
