// The window's rig building around its panels: the Patch tab (undo, redo and the patch panel),
// rig edits and undo steps put into the show between frames (so no part of a frame sees the rig
// change under it), the clicks that hang fixtures, and the selection drawn over the 3D view.
#pragma once

#include <span>
#include <vector>

#include "cue_panel.hpp"
#include "fixture_panel.hpp"
#include "patch_panel.hpp"
#include "previs/core/camera.hpp"
#include "previs/core/history.hpp"
#include "previs/core/raycast.hpp"
#include "previs/control/frame_step.hpp"
#include "previs/core/show_document.hpp"
#include "previs/core/stage.hpp"
#include "previs/render/renderer.hpp"
#include "window_layout.hpp"

namespace previs::app {

struct RigEditor {
    RigEditor(const Show& show, const CueList& cues, const Stage& stage, Stage::Time now)
        : history(capture(show, cues, stage, now)), loaded_gobos(show.gobos.size()) {}

    PatchPanelState patch;
    History<ShowDocument> history;  // the rig, its looks, the cue list and the programmer
    std::size_t loaded_gobos;       // the show's gobos the renderer and the thumbnails have
    bool undo = false, redo = false;  // asked for by the buttons
};

// The Patch tab, inside a window the caller opened.
void rig_panel(Show& show, RigEditor& editor, const FixturePanelState& fixtures);

// At the start of a frame, before anything reads the rig: an undo or redo (the buttons, or ctrl+Z
// and ctrl+shift+Z while no text field has focus), or else the patch panel's pending edit, put
// into the show, the cue list, the stage (the programmer kept), the heads and the selection;
// the renderer and the gobo thumbnails reloaded when a new type brought gobos. Then, unless
// something is being dragged or typed, what the show is now becomes the history's current state
// (an edit of the rig, the programmer or the cue list since the last one is an undo step).
// Returns whether the rig or its looks were edited (the show has changes to save then).
bool edit_rig(Show& show, RigEditor& editor, CuePanelState& cues, control::FrameStep& step,
              FixturePanelState& fixtures, gl::Renderer& renderer, Stage::Time now);

// An MVR imported into a copy of the show (show_panel's ShowPanelState::imported) put into it: its
// rig, looks, types, gobos and venue, as one edit of the rig (an undo step; the cue list, the
// stage and the selection follow, the new fixtures selected), the renderer reloaded for them.
void put_imported(Show& show, Show imported, RigEditor& editor, CuePanelState& cues, control::FrameStep& step,
                  FixturePanelState& fixtures, gl::Renderer& renderer, Stage::Time now);

// A click in the view along `ray`: in a hang mode, the point on the venue it meets hangs the
// selection (see hang_click). Returns whether it used the click.
bool rig_click(const Show& show, RigEditor& editor, const FixturePanelState& fixtures, const Ray& ray);

// Over the 3D view (behind the panels): an outline of each selected fixture's body, the truss's
// first click, and with labels on every fixture's number.
void rig_overlay(const Show& show, const RigEditor& editor, const FixturePanelState& fixtures, const Camera& camera,
                 const ViewRect& view);

// The selected fixtures' indices, in rig order.
std::vector<std::size_t> selected_fixtures(const FixturePanelState& fixtures);

}  // namespace previs::app
