// The window's haze: whether the view shows the air at all (a view setting, like the view mode:
// never saved), the show's own haze as a slider (part of the show, as its exposure is), and what
// the renderer gets, the show's and the hazers' together.
#pragma once

#include "previs/core/atmosphere.hpp"
#include "previs/core/show.hpp"

namespace previs::app {

struct HazeState {
    bool shown = true;  // off: the view is drawn in clear air, whatever the show and its hazers hold
};

// The air a window frame is drawn in (drawn_atmosphere): the frame's, or clear air when hidden.
inline Atmosphere frame_air(const HazeState& state, const Atmosphere& frame) {
    return drawn_atmosphere(frame, state.shown ? std::nullopt : std::optional(0.0f));
}

// The panel's section; `frame` is the air of the frame being drawn (the show's haze as it was
// stepped, and the hazers'). Returns whether the show's haze changed (the show has changes then).
bool haze_section(Show& show, HazeState& state, const Atmosphere& frame);

}  // namespace previs::app
