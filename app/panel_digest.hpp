// Whether ImGui's panels look as they did last frame: their draw data (vertices, indices, clip
// rectangles, textures) compared with the last frame's. When neither they nor the 3D view changed,
// the window draws and swaps nothing and waits for input or the next frame's time instead; when
// only the view changed, the panels are not painted again (previs/render/window_canvas.hpp).
#pragma once

#include <imgui.h>

#include <span>
#include <vector>

#include "window_layout.hpp"

namespace previs::app {

class PanelDigest {
public:
    // Whether `data`, less the draw list `except` (the overlay drawn over the views, digested on
    // its own), differs from what the last call was given (the first call: true).
    bool changed(const ImDrawData& data, const ImDrawList* except = nullptr);
    // Whether `list` differs from the last call's.
    bool changed(const ImDrawList& list);

private:
    void append_list(const ImDrawList& list);
    bool settle();  // next_ against last_, then next_ becomes last_

    std::vector<char> last_, next_;
};

// How far a docked panel's drawing reaches past its edge: the anti-aliased fringe of its border.
inline constexpr float kPanelFringe = 1.5f;

// `area` (ImGui's coordinates) less the fringe of the panels docked at its sides (not at the
// display's edges): what painting the views alone may touch, the panels kept.
ViewRect unfringed(const ViewRect& area, glm::vec2 display);

// Whether any draw list of `data` but `except` draws inside `area` (unfringed): a panel floating
// over the 3D view (the help, a popup, a tooltip) is painted with the view then.
bool draws_into(const ImDrawData& data, const ImDrawList* except, const ViewRect& area);

}  // namespace previs::app
