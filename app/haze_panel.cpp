#include "haze_panel.hpp"

#include <imgui.h>

#include <algorithm>

namespace previs::app {

bool haze_section(Show& show, HazeState& state, const Atmosphere& frame) {
    // Read before the slider moves it: the frame was stepped with this value, so what is left
    // of the frame's haze is the hazers' (less where the total is held at 100 %).
    const float show_percent = show.atmosphere.haze_percent;
    const float hazers_percent = std::max(0.0f, frame.haze_percent - show_percent);
    // Its own ID: the View section's "haze" mode is in the same window.
    ImGui::Checkbox("haze##shown", &state.shown);
    ImGui::SameLine();
    if (state.shown)
        ImGui::TextDisabled("air %.3g %% (show %.3g %%, hazers %.3g %%)", frame.haze_percent, show_percent,
                            hazers_percent);
    else ImGui::TextDisabled("clear air in the view (show %.3g %%, hazers %.3g %%)", show_percent, hazers_percent);
    return ImGui::SliderFloat("show haze", &show.atmosphere.haze_percent, 0.0f, kMaxHazePercent, "%.1f %%",
                              ImGuiSliderFlags_AlwaysClamp);
}

}  // namespace previs::app
