#include "camera_presets_panel.hpp"

#include <imgui.h>

#include "previs/core/text.hpp"
#include "text_field.hpp"

namespace previs::app {

Result<std::string> save_view_camera(ShowSession& session, const std::string& name, const Camera& view,
                                     Stage::Time now) {
    Camera camera = view;
    camera.name = name;
    session.commit(now);  // what was being done before is an undo step of its own
    if (auto saved = session.save_camera(std::move(camera), now); !saved) return std::unexpected(saved.error());
    session.commit(now);
    return "saved camera " + in_quotes(name);
}

void camera_presets(ShowSession& session, CameraPresetsState& state, OrbitCamera& orbit, Stage::Time now) {
    const Show& show = session.show();
    const std::size_t venue_count = show.venue.cameras.size();
    std::optional<std::string> deleted;
    for (std::size_t i = 0; i < show.camera_count(); ++i) {
        const Camera& c = show.camera(i);
        ImGui::PushID(int(i));
        if (ImGui::Button(c.name.empty() ? "(unnamed)" : c.name.c_str())) orbit = OrbitCamera::from(c);
        if (i >= venue_count) {  // saved with the show: it may go
            ImGui::SameLine(0.0f, 1.0f);
            if (ImGui::SmallButton("x")) deleted = c.name;
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("delete the saved camera %s", c.name.c_str());
        }
        ImGui::PopID();
        ImGui::SameLine();
    }
    ImGui::NewLine();
    if (deleted) {
        session.commit(now);
        if (auto done = session.delete_saved_camera(*deleted, now); !done) state.message = done.error().message;
        else state.message = "deleted camera " + in_quotes(*deleted);
        session.commit(now);
    }
    ImGui::SetNextItemWidth(140);
    const bool entered =
        text_field("##camera name", "name", state.name, kMaxNameBytes, ImGuiInputTextFlags_EnterReturnsTrue);
    ImGui::SameLine();
    if (ImGui::Button("save view as camera") || entered) {
        auto saved = save_view_camera(session, state.name, orbit.camera(), now);
        state.message = saved ? *saved : saved.error().message;
        if (saved) state.name.clear();
    }
    if (!state.message.empty()) ImGui::TextWrapped("%s", state.message.c_str());
}

}  // namespace previs::app
