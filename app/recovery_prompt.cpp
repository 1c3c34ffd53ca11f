#include "recovery_prompt.hpp"

#include <imgui.h>

#include "previs/io/autosave.hpp"

namespace previs::app {

std::optional<std::filesystem::path> recovery_prompt(const char* title, const char* what,
                                                     const std::filesystem::path& file,
                                                     std::optional<std::filesystem::path>& autosave,
                                                     std::string& message) {
    if (!autosave) return std::nullopt;
    std::optional<std::filesystem::path> recover;
    bool decided = false;
    ImGui::OpenPopup(title);
    if (ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::Text("%s is newer than %s:\nthe last session's changes to %s were not saved.",
                    autosave->filename().string().c_str(), file.filename().string().c_str(), what);
        if (ImGui::Button("recover")) {
            recover = *autosave;
            decided = true;
        }
        ImGui::SameLine();
        if (ImGui::Button("discard")) {
            if (auto discarded = io::discard_autosave(file); !discarded) message = discarded.error().message;
            decided = true;
        }
        if (decided) {
            autosave.reset();
            ImGui::CloseCurrentPopup();
        }
        ImGui::EndPopup();
    }
    return recover;
}

}  // namespace previs::app
