#include "cue_panel.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cstdio>

#include "previs/core/cue_edit.hpp"
#include "previs/io/cue_file.hpp"

namespace previs::app {

namespace {

// The autosave clock starts at the first change since the last save or autosave. What a designer
// records (a cue recorded, updated, deleted or renumbered) is autosaved at once, so a crash or a
// kill a moment later loses none of it; typing in a label or a time waits for the clock.
enum class Urgency { soon, now };
void changed(CuePanelState& state, Urgency urgency = Urgency::soon) {
    state.changes.mark_changed(std::chrono::steady_clock::now(), urgency == Urgency::now);
}

void save(const Show& show, CuePanelState& state) {
    if (auto saved = io::save_cues(state.file, state.list, show.rig); !saved) {
        state.message = saved.error().message;
        return;
    }
    state.changes.saved();
    state.message = "saved " + state.file.filename().string();
    if (auto discarded = io::discard_autosave(state.file); !discarded) state.message = discarded.error().message;
}

// What a new cue records: the programmer; a cue-only cue must hold its whole look, so there the
// playback's current output too (the programmer on top).
std::vector<CueFixture> recordable(const CuePanelState& state, const Stage& stage, const PlaybackState& output,
                                   Stage::Time now) {
    std::vector<CueFixture> values = held_values(stage, Source::programmer, now);
    if (state.list.mode == CueMode::tracking) return values;
    std::vector<CueFixture> all;
    for (std::size_t f = 0; f < output.params.size(); ++f) {
        CueFixture v{f, output.params[f], output.values[f]};
        const auto programmer = std::find_if(values.begin(), values.end(), [&](const CueFixture& p) { return p.fixture == f; });
        if (programmer != values.end()) {
            for (std::size_t p = 0; p < kParamCount; ++p)
                if (programmer->params.test(p)) copy_param(Param(p), programmer->values, v.values);
            v.params |= programmer->params;
        }
        if (v.params.any()) all.push_back(v);
    }
    return all;
}

void record(const Show& show, Stage& stage, CuePanelState& state, const PlaybackState& output, Stage::Time now) {
    CueNumber number = next_cue_number(state.list);
    if (!state.record_number.empty()) {
        const auto parsed = CueNumber::parse(state.record_number);
        if (!parsed) {
            state.message = "record: \"" + state.record_number + "\" is not a cue number (1, 1.5, 12.25)";
            return;
        }
        number = *parsed;
    }
    const std::vector<CueFixture> values = recordable(state, stage, output, now);
    if (values.empty()) {
        state.message = "record: the programmer is empty";
        return;
    }
    const auto index = record_cue(state.list, number, values, show.fixture_states);
    if (!index) {
        state.message = "record: " + index.error().message;
        return;
    }
    state.selected = *index;
    state.number_edit = number.text();
    state.record_number.clear();
    state.message = "recorded cue " + number.text();
    stage.release(Source::programmer);  // what was recorded now plays back
    changed(state, Urgency::now);
}

void cue_row(CuePanelState& state, std::size_t i, const PlaybackState& output) {
    const Cue& cue = state.list.cues[i];
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    const bool current = output.current == i;
    const std::string label = std::string(current ? "> " : "  ") + cue.number.text();
    if (ImGui::Selectable(label.c_str(), state.selected == i, ImGuiSelectableFlags_SpanAllColumns)) {
        state.selected = i;
        state.number_edit = cue.number.text();
    }
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(cue.label.c_str());
    ImGui::TableNextColumn();
    ImGui::Text("%.1f", cue.timing.fade_s);
    ImGui::TableNextColumn();
    if (cue.follow_s) ImGui::Text("F %.1f", *cue.follow_s);
    ImGui::TableNextColumn();
    for (const RunningCue& r : output.running)
        if (r.cue == i) ImGui::ProgressBar(float(r.progress), ImVec2(-1, 0), "");
}

void timing_editor(const char* label, Timing& timing, bool& edited) {
    ImGui::PushID(label);
    ImGui::SetNextItemWidth(80);
    edited |= ImGui::InputDouble("fade", &timing.fade_s, 0.5, 1.0, "%.1f s");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(80);
    edited |= ImGui::InputDouble("delay", &timing.delay_s, 0.5, 1.0, "%.1f s");
    timing.fade_s = std::max(0.0, timing.fade_s);
    timing.delay_s = std::max(0.0, timing.delay_s);
    ImGui::PopID();
}

// The selected cue: number, label, times (and per group), follow; update with the programmer, delete.
void cue_editor(Stage& stage, CuePanelState& state, Stage::Time now) {
    if (!state.selected || *state.selected >= state.list.cues.size()) return;
    Cue& cue = state.list.cues[*state.selected];
    bool edited = false;
    bool recorded = false;  // the cue's values changed, or the cue went
    ImGui::SetNextItemWidth(80);
    if (ImGui::InputText("number", &state.number_edit, ImGuiInputTextFlags_EnterReturnsTrue)) {
        const auto number = CueNumber::parse(state.number_edit);
        if (!number) {
            state.message = "renumber: \"" + state.number_edit + "\" is not a cue number";
        } else if (auto index = renumber_cue(state.list, *state.selected, *number); !index) {
            state.message = "renumber: " + index.error().message;
        } else {
            state.selected = *index;
            changed(state, Urgency::now);
            return;
        }
    }
    ImGui::SameLine();
    edited |= ImGui::InputText("label", &cue.label);
    timing_editor("cue", cue.timing, edited);
    bool follows = cue.follow_s.has_value();
    if (ImGui::Checkbox("follow after", &follows)) {
        cue.follow_s = follows ? std::optional(cue.timing.end_s()) : std::nullopt;
        edited = true;
    }
    if (cue.follow_s) {
        ImGui::SameLine();
        ImGui::SetNextItemWidth(100);
        edited |= ImGui::InputDouble("##follow", &*cue.follow_s, 0.5, 1.0, "%.1f s");
        *cue.follow_s = std::max(0.0, *cue.follow_s);
    }
    if (ImGui::TreeNode("group times")) {
        static const char* const groups[] = {"position", "colour", "beam", "intensity"};
        for (std::size_t g = 0; g < 4; ++g) {
            bool own = cue.group_timing[g].has_value();
            ImGui::PushID(int(g));
            if (ImGui::Checkbox(groups[g], &own)) {
                cue.group_timing[g] = own ? std::optional(cue.timing) : std::nullopt;
                edited = true;
            }
            if (cue.group_timing[g]) {
                ImGui::SameLine();
                timing_editor(groups[g], *cue.group_timing[g], edited);
            }
            ImGui::PopID();
        }
        ImGui::TreePop();
    }
    if (ImGui::Button("update with programmer")) {
        const std::vector<CueFixture> values = held_values(stage, Source::programmer, now);
        if (values.empty()) {
            state.message = "update: the programmer is empty";
        } else {
            update_cue(state.list, *state.selected, values);
            stage.release(Source::programmer);
            state.message = "updated cue " + cue.number.text();
            recorded = true;
        }
    }
    ImGui::SameLine();
    if (ImGui::Button("delete")) {
        state.message = "deleted cue " + cue.number.text();
        state.list.cues.erase(state.list.cues.begin() + std::ptrdiff_t(*state.selected));
        state.selected.reset();
        recorded = true;
    }
    if (recorded) changed(state, Urgency::now);
    else if (edited) changed(state);
}

void recovery_prompt(const Show& show, CuePanelState& state) {
    if (!state.recovery) return;
    ImGui::OpenPopup("Recover cues?");
    if (ImGui::BeginPopupModal("Recover cues?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::Text("%s is newer than %s:\nthe last session's changes were not saved.",
                    state.recovery->filename().string().c_str(), state.file.filename().string().c_str());
        if (ImGui::Button("recover")) {
            if (auto list = io::load_cues(*state.recovery, show.rig)) {
                state.list = std::move(*list);
                state.message = "recovered " + state.recovery->filename().string() + " (not saved yet)";
                changed(state);
            } else {
                state.message = list.error().message;
            }
            state.recovery.reset();
            ImGui::CloseCurrentPopup();
        }
        ImGui::SameLine();
        if (ImGui::Button("discard")) {
            if (auto discarded = io::discard_autosave(state.file); !discarded) state.message = discarded.error().message;
            state.recovery.reset();
            ImGui::CloseCurrentPopup();
        }
        ImGui::EndPopup();
    }
}

}  // namespace

PlaybackState playback_state(const CuePanelState& state, const Show& show, double t) {
    return state.playback.state(state.list, show.fixture_states, t);
}

void cue_panel(const Show& show, Stage& stage, CuePanelState& state, const PlaybackState& output, double t,
               Stage::Time now) {
    const ImGuiIO& io = ImGui::GetIO();
    // Keys go to the stage only while no text field has focus: there they type.
    if (!io.WantTextInput) {
        if (ImGui::IsKeyPressed(ImGuiKey_Space, false)) state.playback.go(t);
        if (ImGui::IsKeyPressed(ImGuiKey_Backspace, false)) state.playback.back(t);
        if (ImGui::IsKeyPressed(ImGuiKey_Enter, false) && state.selected && *state.selected < state.list.cues.size())
            state.playback.go_to(state.list.cues[*state.selected].number, t);
        // ImGui 1.86 names only a few letter keys; its GLFW backend indexes the others by GLFW
        // key code, which for letters is the upper-case ASCII code. (The Show panel saves the
        // show on the same keys.)
        if (io.KeyCtrl && ImGui::IsKeyPressed('S', false)) save(show, state);
    }

    ImGui::SetNextWindowPos(ImVec2(350, io.DisplaySize.y - 300), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(570, 290), ImGuiCond_FirstUseEver);
    ImGui::Begin("Cues");
    if (ImGui::Button("GO")) state.playback.go(t);
    ImGui::SameLine();
    if (ImGui::Button("BACK")) state.playback.back(t);
    ImGui::SameLine();
    if (ImGui::Button("GOTO") && state.selected && *state.selected < state.list.cues.size())
        state.playback.go_to(state.list.cues[*state.selected].number, t);
    ImGui::SameLine();
    if (ImGui::Button("RELEASE")) state.playback.release(t);
    ImGui::SameLine();
    ImGui::TextDisabled("space, backspace, enter");
    if (output.follow_at_s) ImGui::Text("follow in %.1f s", *output.follow_at_s - t);

    ImGui::SetNextItemWidth(70);
    ImGui::InputTextWithHint("##record_number", next_cue_number(state.list).text().c_str(), &state.record_number);
    ImGui::SameLine();
    if (ImGui::Button("record")) record(show, stage, state, output, now);
    ImGui::SameLine();
    if (ImGui::Button("clear programmer")) stage.release(Source::programmer);
    ImGui::SameLine();
    bool tracking = state.list.mode == CueMode::tracking;
    if (ImGui::Checkbox("tracking", &tracking)) {
        state.list.mode = tracking ? CueMode::tracking : CueMode::cue_only;
        changed(state);
    }
    ImGui::SameLine();
    if (ImGui::Checkbox("move in black", &state.list.move_in_black)) changed(state);

    if (ImGui::BeginTable("cues", 5, ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY | ImGuiTableFlags_BordersInnerV,
                          ImVec2(0, 130))) {
        ImGui::TableSetupColumn("cue", ImGuiTableColumnFlags_WidthFixed, 55);
        ImGui::TableSetupColumn("label");
        ImGui::TableSetupColumn("fade", ImGuiTableColumnFlags_WidthFixed, 35);
        ImGui::TableSetupColumn("follow", ImGuiTableColumnFlags_WidthFixed, 45);
        ImGui::TableSetupColumn("progress", ImGuiTableColumnFlags_WidthFixed, 70);
        ImGui::TableHeadersRow();
        for (std::size_t i = 0; i < state.list.cues.size(); ++i) cue_row(state, i, output);
        ImGui::EndTable();
    }
    cue_editor(stage, state, now);
    if (ImGui::Button("save")) save(show, state);
    ImGui::SameLine();
    ImGui::TextDisabled("%s%s", state.file.filename().string().c_str(), state.changes.dirty() ? " (changed)" : "");
    if (!state.message.empty()) ImGui::TextWrapped("%s", state.message.c_str());
    ImGui::End();
    // Last of the frame's windows: ImGui 1.86 asserts on a window begun after an open modal
    // (ocornut/imgui#4920, fixed in 1.87).
    recovery_prompt(show, state);
}

void autosave(const Show& show, CuePanelState& state, Stage::Time now) {
    if (!state.changes.autosave_due(now)) return;
    if (auto saved = io::autosave_cues(state.file, state.list, show.rig); !saved) {
        state.message = saved.error().message;
        state.changes.autosave_failed(now);  // again later, not every frame
        return;
    }
    state.changes.autosaved();
}

}  // namespace previs::app
