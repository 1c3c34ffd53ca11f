#include "effects_list.hpp"

#include <imgui.h>

#include <string>

#include "previs/core/effect_syntax.hpp"

namespace previs::app {

namespace {

std::string line_of(const RunningEffect& r, double t) {
    std::string line = "effect " + std::to_string(r.effect.number);
    if (!r.effect.name.empty()) line += " \"" + r.effect.name + "\"";
    line += ": " + effect_words(r.effect) + " (" + std::to_string(r.effect.members.size()) + " members)";
    if (r.stop_s) line += " fading out";
    else if (effect_amount(r, t) < 1.0f) line += " fading in";
    return line;
}

}  // namespace

void effects_list(ShowSession& session, const PlaybackState& output, double t) {
    const std::vector<RunningEffect>& programmer = session.programmer_effects();
    if (programmer.empty() && output.effects.empty()) return;
    ImGui::TextDisabled("effects on stage");
    std::optional<int> stop;
    for (const RunningEffect& r : programmer) {
        ImGui::PushID(r.effect.number);
        if (!r.stop_s && ImGui::SmallButton("stop")) stop = r.effect.number;
        ImGui::SameLine();
        ImGui::Text("programmer %s", line_of(r, t).c_str());
        ImGui::PopID();
    }
    if (stop) session.stop_effect(*stop, t);
    if (!programmer.empty() && ImGui::SmallButton("stop all")) session.stop_effects(t);
    for (const RunningEffect& r : output.effects) {
        const std::string from = r.cue && *r.cue < session.cues().list().cues.size()
                                     ? "cue " + session.cues().list().cues[*r.cue].number.text()
                                     : std::string("cue");
        ImGui::Text("%s %s", from.c_str(), line_of(r, t).c_str());
    }
}

}  // namespace previs::app
