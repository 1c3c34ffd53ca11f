#include "exposure_panel.hpp"

#include <imgui.h>

#include <vector>

#include "previs/core/exposure.hpp"

namespace previs::app {

namespace {

// The pixels it meters, spread over the frame: enough for a stable log average, a readback far
// smaller than the frame's.
constexpr glm::ivec2 kMeterGrid{64, 36};

}  // namespace

bool exposure_section(Show& show, ExposureState& state) {
    bool changed = false;
    AutoExposure& automatic = state.automatic;
    ImGui::BeginDisabled(automatic.on);
    changed = ImGui::SliderFloat("exposure", &show.exposure_ev100, kMinEv100, kMaxEv100, "EV100 %.2f",
                                 ImGuiSliderFlags_AlwaysClamp);
    ImGui::EndDisabled();
    if (bool on = automatic.on; ImGui::Checkbox("auto", &on)) {
        if (on) automatic.start(show.exposure_ev100);
        else automatic.on = false;
    }
    if (automatic.on) {
        ImGui::SameLine();
        ImGui::Checkbox("lock", &automatic.locked);
        ImGui::SameLine();
        ImGui::Text("EV100 %.2f", automatic.ev100);
        ImGui::SameLine();
        if (ImGui::Button("keep")) {  // the automatic exposure becomes the show's
            show.exposure_ev100 = automatic.ev100;
            automatic.on = false;
            changed = true;
        }
    }
    ImGui::Checkbox("meter", &state.metering);
    ImGui::SameLine();
    ImGui::TextDisabled("click the view (or alt+click)");
    if (state.meter_pixel) {
        // Read every frame while shown (one pixel read back), so it follows fades and moves.
        if (state.reading) ImGui::Text("%.3g cd/m2, %.3g lux", state.reading->cd_m2, state.reading->lux);
        else ImGui::TextDisabled("the meter reads the lit view");
        ImGui::SameLine();
        if (ImGui::SmallButton("clear")) state.meter_pixel.reset();
        if (state.reading) ImGui::TextDisabled("grey at EV100 %.1f", ev100_from_luminance(state.reading->cd_m2));
    }
    return changed;
}

bool meter_click(ExposureState& state, glm::ivec2 pixel, bool alt) {
    if (!state.metering && !alt) return false;
    state.meter_pixel = pixel;
    return true;
}

void after_frame(ExposureState& state, gl::Renderer& renderer, const Show& show, bool lit_view, float dt_s,
                 glm::vec2 picture_scale) {
    state.reading.reset();
    if (!lit_view) return;
    if (state.meter_pixel)
        if (const auto texel = renderer.read_scene_pixel(glm::ivec2(glm::vec2(*state.meter_pixel) * picture_scale)))
            state.reading = MeterReading{luminance(glm::vec3(*texel)), texel->w};
    if (!state.automatic.on || state.automatic.locked) return;  // no readback then
    const Image grid = renderer.sample_scene(kMeterGrid);
    std::vector<glm::vec4> samples;
    for (std::size_t i = 0; i + 3 < grid.pixels.size(); i += 4)
        samples.emplace_back(grid.pixels[i], grid.pixels[i + 1], grid.pixels[i + 2], grid.pixels[i + 3]);
    state.automatic.follow(samples, show.house_lux, dt_s);
}

}  // namespace previs::app
