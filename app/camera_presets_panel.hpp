// The window's camera presets: a button for each of the show's cameras (Show::cameras, the venue's
// then the ones saved with the show) that puts the active view there, the active view saved as a
// named camera of the show (as the command line's `save camera NAME`), and a saved camera deleted.
// Saving and deleting are edits of the show: undoable, written by save.
#pragma once

#include <string>

#include "previs/core/orbit_camera.hpp"
#include "previs/core/result.hpp"
#include "previs/core/show_session.hpp"

namespace previs::app {

struct CameraPresetsState {
    std::string name;     // the name the view is saved under, as it is typed
    std::string message;  // the last refusal or what was done
};

// `view` kept with the show as camera `name` (ShowSession::save_camera), an undo step of its own;
// what was done ("saved camera "balcony"") or why not.
Result<std::string> save_view_camera(ShowSession& session, const std::string& name, const Camera& view,
                                     Stage::Time now);

// Inside a window the caller opened; `orbit` is the active view's camera.
void camera_presets(ShowSession& session, CameraPresetsState& state, OrbitCamera& orbit, Stage::Time now);

}  // namespace previs::app
