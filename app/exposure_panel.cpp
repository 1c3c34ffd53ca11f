#include "exposure_panel.hpp"

#include <imgui.h>

#include <vector>

#include "previs/core/exposure.hpp"

namespace previs::app {

namespace {

// How fast the automatic exposure follows the frame: about an eye's quick adaptation, slow
// enough that a strobe hit or a beam crossing the view does not pump the picture.
constexpr double kAdaptTime_s = 0.5;
// The pixels it meters, spread over the frame: enough for a stable log average, a readback far
// smaller than the frame's.
constexpr glm::ivec2 kMeterGrid{64, 36};

}  // namespace

std::optional<float> frame_exposure(const ExposureState& state) {
    if (!state.automatic) return std::nullopt;
    return state.auto_ev100;
}

bool exposure_section(Show& show, ExposureState& state) {
    bool changed = false;
    ImGui::BeginDisabled(state.automatic);
    changed = ImGui::SliderFloat("exposure", &show.exposure_ev100, kMinEv100, kMaxEv100, "EV100 %.2f",
                                 ImGuiSliderFlags_AlwaysClamp);
    ImGui::EndDisabled();
    if (ImGui::Checkbox("auto", &state.automatic) && state.automatic) {
        state.auto_ev100 = show.exposure_ev100;  // adapts from where the picture is
        state.locked = false;
    }
    if (state.automatic) {
        ImGui::SameLine();
        ImGui::Checkbox("lock", &state.locked);
        ImGui::SameLine();
        ImGui::Text("EV100 %.2f", state.auto_ev100);
        ImGui::SameLine();
        if (ImGui::Button("keep")) {  // the automatic exposure becomes the show's
            show.exposure_ev100 = state.auto_ev100;
            state.automatic = false;
            changed = true;
        }
    }
    ImGui::Checkbox("meter", &state.metering);
    ImGui::SameLine();
    ImGui::TextDisabled("click the view (or alt+click)");
    if (state.meter_pixel) {
        // Read every frame while shown (one pixel read back), so it follows fades and moves.
        if (state.reading)
            ImGui::Text("%.3g cd/m2, %.3g lux", state.reading->cd_m2, state.reading->lux);
        else
            ImGui::TextDisabled("the meter reads the lit view");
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

void after_frame(ExposureState& state, gl::Renderer& renderer, const Show& show, bool lit_view, float dt_s) {
    state.reading.reset();
    if (!lit_view) return;
    if (state.meter_pixel)
        if (const auto texel = renderer.read_scene_pixel(*state.meter_pixel))
            state.reading = MeterReading{luminance(glm::vec3(*texel)), texel->w};
    if (!state.automatic || state.locked) return;
    const Image grid = renderer.sample_scene(kMeterGrid);
    std::vector<glm::vec4> samples;
    for (std::size_t i = 0; i + 3 < grid.pixels.size(); i += 4)
        samples.emplace_back(grid.pixels[i], grid.pixels[i + 1], grid.pixels[i + 2], grid.pixels[i + 3]);
    if (const auto average = metered_luminance(samples, show.house_lux))  // a blackout holds the exposure
        state.auto_ev100 = adapt_ev100(state.auto_ev100, ev100_from_luminance(*average), dt_s, kAdaptTime_s);
}

}  // namespace previs::app
