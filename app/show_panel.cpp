#include "show_panel.hpp"

#include <imgui.h>

#include <iostream>

#include "previs/io/show_file.hpp"
#include "recovery_prompt.hpp"

namespace previs::app {

bool save_show_file(const Show& show, ShowPanelState& state) {
    if (auto saved = io::save_show(state.file, show); !saved) {
        state.message = saved.error().message;
        return false;
    }
    state.changes.saved();
    state.message = "saved " + state.file.filename().string();
    if (auto discarded = io::discard_autosave(state.file); !discarded) {
        state.message = discarded.error().message;
        return false;
    }
    return true;
}

namespace {

void autosave(const Show& show, ShowPanelState& state, AutosaveClock::Time now) {
    if (!state.changes.due(now)) return;
    if (auto saved = io::autosave_show(state.file, show); !saved) {
        state.message = saved.error().message;
        state.changes.autosave_failed(now);  // again later, not every frame
        return;
    }
    state.changes.autosaved();
}

}  // namespace

ShowPanelState open_show_panel(const std::filesystem::path& file) {
    ShowPanelState state;
    state.file = file;
    state.recovery = io::newer_autosave(file);
    return state;
}

void show_panel(Show& show, ShowPanelState& state, const Atmosphere& frame_air, AutosaveClock::Time now) {
    const ImGuiIO& io = ImGui::GetIO();
    // ImGui 1.86 indexes letter keys by their GLFW key code, the upper-case ASCII code.
    if (!io.WantTextInput && io.KeyCtrl && ImGui::IsKeyPressed('S', false)) save_show_file(show, state);

    if (ImGui::Button("save show")) save_show_file(show, state);
    ImGui::SameLine();
    ImGui::TextDisabled("%s%s", state.file.filename().string().c_str(), state.changes.dirty() ? " (changed)" : "");
    if (!state.message.empty()) ImGui::TextWrapped("%s", state.message.c_str());
    ImGui::Separator();
    if (exposure_section(show, state.exposure)) state.changes.changed(now);
    ImGui::Separator();
    if (haze_section(show, state.haze, frame_air)) state.changes.changed(now);
    autosave(show, state, now);
}

std::optional<Show> show_recovery_prompt(ShowPanelState& state, AutosaveClock::Time now,
                                         const AcceptShow& accept) {
    const auto chosen = recovery_prompt("Recover show?", "the show", state.file, state.recovery, state.message);
    if (!chosen) return std::nullopt;
    auto show = io::load_show(*chosen);
    if (show)
        if (auto library = io::add_gobo_library(*show); !library) show = std::unexpected(library.error());
    if (show)
        if (auto accepted = accept(*show); !accepted) show = std::unexpected(accepted.error());
    if (!show) {
        state.message = show.error().message;
        return std::nullopt;
    }
    state.message = "recovered " + chosen->filename().string() + " (not saved yet)";
    state.changes.changed(now);
    state.changes.autosaved();  // it is the autosave
    return std::move(*show);
}

void close_show_panel(const Show& show, ShowPanelState& state) {
    if (!state.changes.pending()) return;
    if (auto saved = io::autosave_show(state.file, show); !saved) std::cerr << "previs: " << saved.error().message << "\n";
}

}  // namespace previs::app
