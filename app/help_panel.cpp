#include "help_panel.hpp"

#include <imgui.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <string>

#include "previs/core/command_line.hpp"

namespace previs::app {

namespace {

struct Binding {
    const char* what;
    const char* does;
};

// The window's keys (those the panels read: cue_panel, show_panel, rig_view, command_line_panel,
// window_app), and what the mouse does in the view (window_app's handle_mouse).
constexpr Binding kKeys[] = {
    {"space", "go: the next cue (no text field in focus)"},
    {"backspace", "back: the previous cue"},
    {"enter", "go to the cue selected in the list"},
    {"ctrl+S", "save the show and its cue list"},
    {"ctrl+Z / ctrl+shift+Z", "undo / redo"},
    {"ctrl+L", "type in the command line"},
    {"ctrl+Q", "close the window (unsaved changes go to the autosave)"},
    {"F1", "this help"},
};
constexpr Binding kMouse[] = {
    {"left drag", "orbit the camera"},
    {"right or middle drag", "pan"},
    {"wheel", "zoom"},
    {"click",
     "select a fixture (ctrl+click adds at the end); with \"aim\", aim the selection there (a line or an "
     "area: two clicks)"},
    {"alt+click", "read the light meter there"},
};

template <std::size_t N>
void bindings(const char* id, const Binding (&list)[N]) {
    if (!ImGui::BeginTable(id, 2, ImGuiTableFlags_SizingFixedFit)) return;
    for (const Binding& b : list) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(b.what);
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(b.does);
    }
    ImGui::EndTable();
}

}  // namespace

void help_button(HelpState& state) {
    if (ImGui::SmallButton("?") || ImGui::IsKeyPressed(GLFW_KEY_F1, false)) state.open = !state.open;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("keys, mouse and commands (F1)");
}

void help_window(HelpState& state) {
    if (!state.open) return;
    ImGui::SetNextWindowSize(ImVec2(560, 0), ImGuiCond_FirstUseEver);
    if (ImGui::Begin("Help", &state.open, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::TextUnformatted("Keys");
        bindings("keys", kKeys);
        ImGui::Separator();
        ImGui::TextUnformatted("Mouse in the view");
        bindings("mouse", kMouse);
        ImGui::Separator();
        ImGui::TextUnformatted("Command line (ctrl+L; also --command LINE)");
        ImGui::TextWrapped(
            "A line may begin with a selection, in the order it is typed: 101 thru 108, 101 + 103 - 105, 301.2, "
            "group 2; + or - first adds to or takes from the selection. Then what to do with it: "
            "101 thru 104 at 50, 101 thru 104 fan pan -30 30.");
        if (ImGui::BeginTable("verbs", 2, ImGuiTableFlags_SizingFixedFit)) {
            for (const CommandVerb& v : command_verbs()) {
                ImGui::TableNextRow();
                ImGui::TableNextColumn();
                const std::string usage = std::string(v.name) + (v.usage.empty() ? "" : " ") + std::string(v.usage);
                ImGui::TextUnformatted(usage.c_str());
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(v.does.data(), v.does.data() + v.does.size());
            }
            ImGui::EndTable();
        }
    }
    ImGui::End();
}

}  // namespace previs::app
