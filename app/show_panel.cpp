#include "show_panel.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <iostream>

#include "previs/io/mvr_file.hpp"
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

bool import_mvr_file(const Show& show, ShowPanelState& state, const std::string& file) {
    Show next = show;
    std::vector<std::string> notes;
    const std::filesystem::path dir = state.file.parent_path();
    if (auto imported = io::import_mvr(next, dir / file, dir, io::default_gobo_dir(), &notes); !imported) {
        state.message = imported.error().message;
        return false;
    }
    state.message = "imported " + std::to_string(next.rig.fixtures.size() - show.rig.fixtures.size()) + " fixtures and " +
                    std::to_string(next.venue.objects.size() - show.venue.objects.size()) + " venue objects from " + file;
    for (const std::string& note : notes) state.message += "; " + note;
    state.imported = std::move(next);
    return true;
}

bool export_mvr_file(const Show& show, ShowPanelState& state, const std::string& file) {
    if (!io::is_mvr_file(file)) {
        state.message = "export: \"" + file + "\" is not named .mvr";
        return false;
    }
    auto saved = io::save_mvr(state.file.parent_path() / file, show, state.file.parent_path());
    state.message = saved ? "exported " + file : saved.error().message;
    return bool(saved);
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

// The show file a show opened from `mvr` saves to: the first of SCENE.json, SCENE 2.json... free.
std::filesystem::path show_file_beside(const std::filesystem::path& mvr) {
    const std::string stem = mvr.stem().string();
    std::filesystem::path file = mvr.parent_path() / (stem + ".json");
    std::error_code ec;
    for (int n = 2; std::filesystem::exists(file, ec); ++n) file = mvr.parent_path() / (stem + " " + std::to_string(n) + ".json");
    return file;
}

}  // namespace

ShowPanelState open_show_panel(const std::filesystem::path& file) {
    ShowPanelState state;
    state.file = io::is_mvr_file(file) ? show_file_beside(file) : file;
    state.recovery = io::newer_autosave(state.file);
    if (state.file != file) state.message = "opened " + file.filename().string() + "; saves as " + state.file.filename().string();
    return state;
}

void show_panel(Show& show, ShowPanelState& state, const Atmosphere& frame_air, AutosaveClock::Time now) {
    const ImGuiIO& io = ImGui::GetIO();
    // ImGui 1.86 indexes letter keys by their GLFW key code, the upper-case ASCII code.
    if (!io.WantTextInput && io.KeyCtrl && ImGui::IsKeyPressed('S', false)) save_show_file(show, state);

    if (ImGui::Button("save show")) save_show_file(show, state);
    ImGui::SameLine();
    ImGui::TextDisabled("%s%s", state.file.filename().string().c_str(), state.changes.dirty() ? " (changed)" : "");
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 10.0f);
    ImGui::InputTextWithHint("##mvr", "scene.mvr", &state.mvr);
    ImGui::SameLine();
    ImGui::BeginDisabled(state.mvr.empty());
    if (ImGui::Button("import MVR")) import_mvr_file(show, state, state.mvr);
    ImGui::SameLine();
    if (ImGui::Button("export MVR")) export_mvr_file(show, state, state.mvr);
    ImGui::EndDisabled();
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
