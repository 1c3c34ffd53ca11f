#include "show_panel.hpp"
#include "previs/core/text.hpp"
#include "text_field.hpp"

#include <imgui.h>

#include "previs/io/mvr_file.hpp"
#include "previs/io/show_file.hpp"
#include "previs/io/show_save_as.hpp"
#include "recovery_prompt.hpp"

namespace previs::app {

bool save_show_file(ShowSession& session, io::SessionFiles& files, ShowPanelState& state) {
    if (auto saved = session.save_show(files); !saved) {
        state.message = saved.error().message;
        return false;
    }
    state.message = "saved " + files.show_file().filename().string();
    return true;
}

bool save_show_as_file(ShowSession& session, io::SessionFiles& files, ShowPanelState& state, const std::string& file) {
    const std::filesystem::path target = files.show_file().parent_path() / file;
    const auto cue_file = io::save_show_as(session.show(), files.show_file(), session.cues().list(), target);
    if (!cue_file) {
        state.message = cue_file.error().message;
        return false;
    }
    // The show is there now: the session goes on in its files. Both are written; saving them
    // through the session again (the same bytes) marks it saved.
    session.edit_show().cues = *cue_file;
    files = io::SessionFiles(target, *cue_file);
    if (auto show = session.save_show(files); !show) {
        state.message = show.error().message;
        return false;
    }
    if (auto cues = session.save_cues(files); !cues) {
        state.message = cues.error().message;
        return false;
    }
    state.message = "saved as " + target.filename().string() + " and " + cue_file->filename().string() + " in " +
                    target.parent_path().string();
    return true;
}

bool import_mvr_file(const Show& show, const io::SessionFiles& files, ShowPanelState& state, const std::string& file) {
    Show next = show;
    std::vector<std::string> notes;
    const std::filesystem::path dir = files.show_file().parent_path();
    if (auto imported = io::import_mvr(next, dir / file, dir, io::default_gobo_dir(), &notes); !imported) {
        state.message = imported.error().message;
        return false;
    }
    state.message = "imported " + std::to_string(next.rig.fixtures.size() - show.rig.fixtures.size()) +
                    " fixtures and " + std::to_string(next.venue.objects.size() - show.venue.objects.size()) +
                    " venue objects from " + file;
    for (const std::string& note : notes) state.message += "; " + note;
    state.imported = io::with_absolute_names(std::move(next), files.show_file());  // as the session's names
    return true;
}

bool export_mvr_file(const Show& show, const io::SessionFiles& files, ShowPanelState& state, const std::string& file) {
    if (!io::is_mvr_file(file)) {
        state.message = "export: " + in_quotes(file) + " is not named .mvr";
        return false;
    }
    const std::filesystem::path dir = files.show_file().parent_path();
    auto saved = io::save_mvr(dir / file, show, dir);
    state.message = saved ? "exported " + file : saved.error().message;
    return bool(saved);
}

ShowPanelState open_show_panel(const std::filesystem::path& opened, const io::SessionFiles& files) {
    ShowPanelState state;
    state.recovery = io::newer_autosave(files.show_file());
    if (files.show_file() != opened)
        state.message = "opened " + opened.filename().string() + "; saves as " + files.show_file().filename().string();
    return state;
}

void show_panel(ShowSession& session, io::SessionFiles& files, ShowPanelState& state, const Atmosphere& frame_air,
                ShowSession::Time now) {
    const ImGuiIO& io = ImGui::GetIO();
    // ImGui 1.86 indexes letter keys by their GLFW key code, the upper-case ASCII code.
    if (!io.WantTextInput && io.KeyCtrl && ImGui::IsKeyPressed('S', false)) save_show_file(session, files, state);

    if (ImGui::Button("save show")) save_show_file(session, files, state);
    ImGui::SameLine();
    ImGui::TextDisabled("%s%s", files.show_file().filename().string().c_str(),
                        session.show_clock().dirty() ? " (changed)" : "");
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 10.0f);
    text_field("##mvr", "scene.mvr", state.mvr, kPathBytes);
    ImGui::SameLine();
    ImGui::BeginDisabled(state.mvr.empty());
    if (ImGui::Button("import MVR")) import_mvr_file(session.show(), files, state, state.mvr);
    ImGui::SameLine();
    if (ImGui::Button("export MVR")) export_mvr_file(session.show(), files, state, state.mvr);
    ImGui::EndDisabled();
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 10.0f);
    text_field("##save_as", "elsewhere/show.json", state.save_as, kPathBytes);
    ImGui::SameLine();
    ImGui::BeginDisabled(state.save_as.empty());
    if (ImGui::Button("save as")) save_show_as_file(session, files, state, state.save_as);
    ImGui::EndDisabled();
    if (!state.message.empty()) ImGui::TextWrapped("%s", state.message.c_str());
    ImGui::Separator();
    if (exposure_section(session.edit_show(), state.exposure)) session.show_changed(now);
    ImGui::Separator();
    if (haze_section(session.edit_show(), state.haze, frame_air)) session.show_changed(now);
}

std::optional<Show> show_recovery_prompt(ShowPanelState& state, const io::SessionFiles& files,
                                         const AcceptShow& accept) {
    const auto chosen = recovery_prompt("Recover show?", "the show", files.show_file(), state.recovery, state.message);
    if (!chosen) return std::nullopt;
    auto show = io::load_show(*chosen);
    if (show)
        if (auto library = io::add_gobo_library(*show); !library) show = std::unexpected(library.error());
    if (show) show = io::with_absolute_names(std::move(*show), files.show_file());  // as the session's names
    if (show)
        if (auto accepted = accept(*show); !accepted) show = std::unexpected(accepted.error());
    if (!show) {
        state.message = show.error().message;
        return std::nullopt;
    }
    state.message = "recovered " + chosen->filename().string() + " (not saved yet)";
    return std::move(*show);
}

}  // namespace previs::app
