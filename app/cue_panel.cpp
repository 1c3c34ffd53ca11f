#include "cue_panel.hpp"

#include "effects_list.hpp"
#include "previs/core/text.hpp"
#include "text_field.hpp"

#include <imgui.h>

#include <algorithm>

#include "previs/core/command_run.hpp"
#include "previs/core/cue_edit.hpp"  // next_cue_number
#include "previs/io/cue_file.hpp"
#include "recovery_prompt.hpp"

namespace previs::app {

bool save_cue_list(ShowSession& session, io::SessionFiles& files, CuePanelState& state) {
    if (auto saved = session.save_cues(files); !saved) {
        state.message = saved.error().message;
        return false;
    }
    state.message = "saved " + files.cue_file().filename().string();
    return true;
}

namespace {

// The field takes what the command line's record takes after its verb ("5", "5 fade 3 label
// wash"; empty, the next number), run by the same command (run_command), so both record alike.
void record(ShowSession& session, CuePanelState& state, const PlaybackState& output, double t, Stage::Time now) {
    const auto parsed = parse_command("record " + state.record_number);
    if (!parsed) {
        state.message = parsed.error().message;
        return;
    }
    // The verb leads the line, so it is a record command with nothing selected.
    const RecordCommand& command = std::get<RecordCommand>(*parsed->command);
    const CueNumber number = command.cue.value_or(next_cue_number(session.cues().list()));
    std::vector<CellRef> selection;  // record takes the programmer, whatever is selected
    CommandContext context{.session = session, .selection = selection, .output = output, .t = t, .now = now};
    const auto done = run_command(*parsed, context);
    if (!done) {
        state.message = done.error().message;
        return;
    }
    const auto& cues = session.cues().list().cues;
    if (const auto at = std::ranges::find(cues, number, &Cue::number); at != cues.end())
        state.selected = std::size_t(at - cues.begin());
    state.number_edit = number.text();
    state.record_number.clear();
    state.message = *done;
}

void cue_row(const CueList& list, CuePanelState& state, std::size_t i, const PlaybackState& output) {
    const Cue& cue = list.cues[i];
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
void cue_editor(ShowSession& show_session, CuePanelState& state, Stage::Time now) {
    CueSession& session = show_session.cues();
    if (!state.selected || *state.selected >= session.list().cues.size()) return;
    const std::size_t selected = *state.selected;
    ImGui::SetNextItemWidth(80);
    if (text_field("number", nullptr, state.number_edit, kNumberBytes, ImGuiInputTextFlags_EnterReturnsTrue)) {
        const auto number = CueNumber::parse(state.number_edit);
        if (!number) {
            state.message = "renumber: " + in_quotes(state.number_edit) + " is not a cue number";
        } else if (auto index = session.renumber(selected, *number, now); !index) {
            state.message = "renumber: " + index.error().message;
        } else {
            state.selected = *index;
            return;
        }
    }
    const Cue& cue = session.list().cues[selected];
    CueDetails details = details_of(cue);
    bool edited = false;
    ImGui::SameLine();
    edited |= text_field("label", nullptr, details.label, kMaxNameBytes);
    timing_editor("cue", details.timing, edited);
    bool follows = details.follow_s.has_value();
    if (ImGui::Checkbox("follow after", &follows)) {
        details.follow_s = follows ? std::optional(details.timing.end_s()) : std::nullopt;
        edited = true;
    }
    if (details.follow_s) {
        ImGui::SameLine();
        ImGui::SetNextItemWidth(100);
        edited |= ImGui::InputDouble("##follow", &*details.follow_s, 0.5, 1.0, "%.1f s");
        *details.follow_s = std::max(0.0, *details.follow_s);
    }
    if (ImGui::TreeNode("group times")) {
        static const char* const groups[] = {"position", "colour", "beam", "intensity"};
        for (std::size_t g = 0; g < 4; ++g) {
            bool own = details.group_timing[g].has_value();
            ImGui::PushID(int(g));
            if (ImGui::Checkbox(groups[g], &own)) {
                details.group_timing[g] = own ? std::optional(details.timing) : std::nullopt;
                edited = true;
            }
            if (details.group_timing[g]) {
                ImGui::SameLine();
                timing_editor(groups[g], *details.group_timing[g], edited);
            }
            ImGui::PopID();
        }
        ImGui::TreePop();
    }
    if (edited) session.set_details(selected, std::move(details), now);
    const std::string number = cue.number.text();
    if (ImGui::Button("update with programmer")) {
        if (auto updated = show_session.update(selected, now); !updated)
            state.message = "update: " + updated.error().message;
        else state.message = "updated cue " + number;
    }
    ImGui::SameLine();
    if (ImGui::Button("delete")) {
        session.remove(selected, now);
        state.message = "deleted cue " + number;
        state.selected.reset();
    }
}

void cue_recovery_prompt(ShowSession& session, io::SessionFiles& files, CuePanelState& state, Stage::Time now) {
    const auto chosen =
        recovery_prompt("Recover cues?", "the cue list", files.cue_file(), state.recovery, state.message);
    if (!chosen) return;
    if (auto recovered = io::recover_session(session.cues(), *chosen, session.show().rig, now, session.show().presets))
        state.message = "recovered " + chosen->filename().string() + " (not saved yet)";
    else state.message = recovered.error().message;
}

}  // namespace

void cue_panel(ShowSession& session, io::SessionFiles& files, CuePanelState& state, const PlaybackState& output,
               double t, Stage::Time now, WindowLayout& layout) {
    const ImGuiIO& io = ImGui::GetIO();
    const CueList& list = session.cues().list();
    Stage& stage = session.stage();
    Playback& playback = session.playback();
    const bool selected = state.selected && *state.selected < list.cues.size();
    // Keys go to the stage only while no text field has focus: there they type.
    if (!io.WantTextInput) {
        // ImGui 1.86's IsKeyPressed takes the backend's key index (GetKeyIndex maps its named
        // keys there): ImGuiKey_Space itself is an index into io.KeyMap, no key's state.
        if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Space), false)) playback.go(t);
        if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Backspace), false)) playback.back(t);
        if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter), false) && selected)
            playback.go_to(list.cues[*state.selected].number, t);
        // ImGui 1.86 names only a few letter keys; its GLFW backend indexes the others by GLFW
        // key code, which for letters is the upper-case ASCII code. (The Show panel saves the
        // show on the same keys.)
        if (io.KeyCtrl && ImGui::IsKeyPressed('S', false)) save_cue_list(session, files, state);
    }

    layout.begin(Dock::bottom, "Cues");
    if (ImGui::Button("GO")) playback.go(t);
    ImGui::SameLine();
    if (ImGui::Button("BACK")) playback.back(t);
    ImGui::SameLine();
    if (ImGui::Button("GOTO") && selected) playback.go_to(list.cues[*state.selected].number, t);
    ImGui::SameLine();
    if (ImGui::Button("RELEASE")) playback.release(t);
    ImGui::SameLine();
    ImGui::TextDisabled("space, backspace, enter");
    if (output.follow_at_s) ImGui::Text("follow in %.1f s", *output.follow_at_s - t);

    ImGui::SetNextItemWidth(70);
    text_field("##record_number", next_cue_number(list).text().c_str(), state.record_number, kNumberBytes);
    ImGui::SameLine();
    if (ImGui::Button("record")) record(session, state, output, t, now);
    ImGui::SameLine();
    if (ImGui::Button("clear programmer")) stage.release(Source::programmer);
    ImGui::SameLine();
    bool tracking = list.mode == CueMode::tracking;
    if (ImGui::Checkbox("tracking", &tracking))
        session.cues().set_mode(tracking ? CueMode::tracking : CueMode::cue_only, now);
    ImGui::SameLine();
    bool move_in_black = list.move_in_black;
    if (ImGui::Checkbox("move in black", &move_in_black)) session.cues().set_move_in_black(move_in_black, now);
    effects_list(session, output, t);

    if (ImGui::BeginTable("cues", 5, ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY | ImGuiTableFlags_BordersInnerV,
                          ImVec2(0, 130))) {
        ImGui::TableSetupColumn("cue", ImGuiTableColumnFlags_WidthFixed, 55);
        ImGui::TableSetupColumn("label");
        ImGui::TableSetupColumn("fade", ImGuiTableColumnFlags_WidthFixed, 35);
        ImGui::TableSetupColumn("follow", ImGuiTableColumnFlags_WidthFixed, 45);
        ImGui::TableSetupColumn("progress", ImGuiTableColumnFlags_WidthFixed, 70);
        ImGui::TableHeadersRow();
        for (std::size_t i = 0; i < list.cues.size(); ++i) cue_row(list, state, i, output);
        ImGui::EndTable();
    }
    cue_editor(session, state, now);
    if (ImGui::Button("save")) save_cue_list(session, files, state);
    ImGui::SameLine();
    ImGui::TextDisabled("%s%s", files.cue_file().filename().string().c_str(),
                        session.cues().autosave().dirty() ? " (changed)" : "");
    if (!state.message.empty()) ImGui::TextWrapped("%s", state.message.c_str());
    ImGui::End();
    // Last of the frame's windows: ImGui 1.86 asserts on a window begun after an open modal
    // (ocornut/imgui#4920, fixed in 1.87).
    cue_recovery_prompt(session, files, state, now);
}

}  // namespace previs::app
