#include "preset_panel.hpp"

#include <imgui.h>

#include <algorithm>

#include "previs/core/text.hpp"
#include "text_field.hpp"

namespace previs::app {

namespace {

// The feature's presets as a grid of buttons: a click applies one to the selection.
void pool(ShowSession& session, const FixturePanelState& fixtures, PresetPanelState& state, Stage::Time now) {
    const float width = ImGui::GetContentRegionAvail().x;
    const ImVec2 size(72, 40);
    float x = 0.0f;
    for (const Preset& p : session.show().presets) {
        if (p.feature != state.feature) continue;
        if (x > 0.0f && x + size.x <= width) ImGui::SameLine();
        else x = 0.0f;
        x += size.x + ImGui::GetStyle().ItemSpacing.x;
        const std::string label =
            std::to_string(p.number) + "\n" + excerpt(p.name, 10) + "##" + std::to_string(p.number);
        if (ImGui::Button(label.c_str(), size)) {
            state.number = p.number;
            state.name = p.name;
            if (auto applied = session.apply_preset(p.feature, p.number, fixtures.selection, now); !applied)
                state.message = applied.error().message;
            else state.message = "applied " + preset_text(p.feature, p.number);
        }
    }
}

}  // namespace

void preset_panel(ShowSession& session, const FixturePanelState& fixtures, PresetPanelState& state, Stage::Time now) {
    for (const Feature f : kFeatures) {
        if (f != kFeatures.front()) ImGui::SameLine();
        if (ImGui::RadioButton(std::string(feature_name(f)).c_str(), state.feature == f)) state.feature = f;
    }
    pool(session, fixtures, state, now);
    ImGui::Separator();
    ImGui::SetNextItemWidth(100);
    ImGui::InputInt("preset", &state.number);
    state.number = std::clamp(state.number, 1, kMaxPresetNumber);
    ImGui::SameLine();
    if (ImGui::Button("store")) {
        const PresetStore how{.merge = true, .per_type = state.per_type};
        if (auto stored = session.store_preset(state.feature, state.number, fixtures.selection, now, how); !stored)
            state.message = "store: " + stored.error().message;
        else state.message = "stored " + preset_text(state.feature, state.number);
    }
    ImGui::SameLine();
    ImGui::Checkbox("per type", &state.per_type);
    if (text_field("name", nullptr, state.name, kMaxNameBytes, ImGuiInputTextFlags_EnterReturnsTrue))
        if (auto renamed = session.rename_preset(state.feature, state.number, state.name, now); !renamed)
            state.message = renamed.error().message;
    ImGui::SameLine();
    if (ImGui::Button("delete preset")) {
        if (auto deleted = session.delete_preset(state.feature, state.number, now); !deleted)
            state.message = deleted.error().message;
        else state.message = "deleted " + preset_text(state.feature, state.number);
    }
    if (!state.message.empty()) ImGui::TextWrapped("%s", state.message.c_str());
}

}  // namespace previs::app
