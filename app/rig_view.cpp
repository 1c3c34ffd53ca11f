#include "rig_view.hpp"
#include "previs/core/selection.hpp"

#include <imgui.h>

#include <array>
#include <cstdint>

#include "previs/core/transform.hpp"

namespace previs::app {

namespace {

const ImU32 kSelected = IM_COL32(255, 170, 40, 255);
const ImU32 kLabel = IM_COL32(235, 235, 235, 255);
const ImU32 kLabelBackground = IM_COL32(0, 0, 0, 150);

std::optional<ImVec2> to_screen(const glm::mat4& view_projection, const glm::vec3& p, const ViewRect& view) {
    const glm::vec4 clip = view_projection * glm::vec4(p, 1.0f);
    if (clip.w <= 1e-3f) return std::nullopt;  // behind the camera
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    return ImVec2(view.origin.x + (0.5f + 0.5f * ndc.x) * view.size.x,
                  view.origin.y + (0.5f - 0.5f * ndc.y) * view.size.y);
}

// The box around a fixture's body in its base's frame (as FixtureBodies draws it: the base half
// the height above the lens, the head reaching below it), a little larger so that it shows.
void outline(ImDrawList& draw, const glm::mat4& view_projection, const ViewRect& size, const Fixture& f,
             const FixtureType& type) {
    const glm::vec3 body = type.body_size;
    const float half = 0.55f * std::max(body.x, body.y);
    const glm::mat3 base = euler_rotation(f.mounting_deg);
    std::array<std::optional<ImVec2>, 8> corners;
    for (std::size_t c = 0; c < 8; ++c) {
        const glm::vec3 local{c & 1 ? half : -half, c & 2 ? half : -half, c & 4 ? 0.52f * body.z : -0.32f * body.z};
        corners[c] = to_screen(view_projection, f.position + base * local, size);
    }
    for (std::size_t a = 0; a < 8; ++a)
        for (std::size_t bit : {1u, 2u, 4u}) {
            const std::size_t b = a | bit;
            if (b != a && corners[a] && corners[b]) draw.AddLine(*corners[a], *corners[b], kSelected, 2.0f);
        }
}

void label(ImDrawList& draw, const ImVec2& at, const std::string& text, ImU32 color) {
    const ImVec2 size = ImGui::CalcTextSize(text.c_str());
    const ImVec2 from{at.x + 6.0f, at.y - 6.0f - size.y};
    draw.AddRectFilled(ImVec2(from.x - 2, from.y - 1), ImVec2(from.x + size.x + 2, from.y + size.y + 1),
                       kLabelBackground);
    draw.AddText(from, color, text.c_str());
}

}  // namespace

std::vector<std::size_t> selected_fixtures(const FixturePanelState& fixtures) {
    return fixtures_of(fixtures.selection);
}

void rig_panel(ShowSession& session, RigEditor& editor, const FixturePanelState& fixtures) {
    const History<ShowDocument>& history = session.history();
    ImGui::BeginDisabled(history.undo_steps() == 0);
    if (ImGui::Button("undo")) editor.undo = true;
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(history.redo_steps() == 0);
    if (ImGui::Button("redo")) editor.redo = true;
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::TextDisabled("ctrl+Z, ctrl+shift+Z (%zu, %zu)", history.undo_steps(), history.redo_steps());
    patch_sections(session.edit_show(), editor.patch, selected_fixtures(fixtures));
}

SessionChange edit_rig(ShowSession& session, RigEditor& editor, Stage::Time now) {
    const ImGuiIO& io = ImGui::GetIO();
    // ImGui 1.86's GLFW backend indexes letter keys by GLFW key code, the upper-case ASCII code.
    if (!io.WantTextInput && io.KeyCtrl && ImGui::IsKeyPressed('Z', false))
        (io.KeyShift ? editor.redo : editor.undo) = true;
    SessionChange change;
    if (editor.undo || editor.redo) {
        change = editor.undo ? session.undo(now) : session.redo(now);
        editor.undo = editor.redo = false;
        editor.patch.pending.reset();
        editor.patch.truss_start.reset();
        editor.patch.pending_looks.reset();
    } else if (editor.patch.pending) {
        change = session.apply(std::move(*editor.patch.pending), now);
        editor.patch.pending.reset();
    } else if (editor.patch.pending_looks) {
        session.set_looks(std::move(*editor.patch.pending_looks), now);
        editor.patch.pending_looks.reset();
    }
    if (!ImGui::IsAnyItemActive()) session.commit(now);
    return change;
}

bool rig_click(const Show& show, RigEditor& editor, const FixturePanelState& fixtures, const Ray& ray) {
    if (editor.patch.hang == HangMode::off) return false;
    if (const auto hit = raycast(show.venue, ray))
        hang_click(show, editor.patch, selected_fixtures(fixtures), hit->point);
    else editor.patch.message = "hang: the click met no surface of the venue";
    return true;
}

void rig_overlay(const Show& show, const RigEditor& editor, const FixturePanelState& fixtures, const Camera& camera,
                 const ViewRect& size) {
    const glm::mat4 view_projection =
        camera_projection(camera, size.size.x / size.size.y, show.venue.bounds()) * camera_view(camera);
    ImDrawList& draw = *ImGui::GetBackgroundDrawList();
    const std::vector<bool> flags = selected_flags(fixtures, show.rig.fixtures.size());
    for (std::size_t i = 0; i < show.rig.fixtures.size(); ++i) {
        const Fixture& f = show.rig.fixtures[i];
        const bool selected = flags[i];
        if (selected) outline(draw, view_projection, size, f, show.rig.types[f.type]);
        if (!editor.patch.labels) continue;
        if (const auto at = to_screen(view_projection, f.position, size))
            label(draw, *at, std::to_string(f.number), selected ? kSelected : kLabel);
    }
    if (editor.patch.truss_start)
        if (const auto at = to_screen(view_projection, *editor.patch.truss_start, size)) {
            draw.AddCircleFilled(*at, 5.0f, kSelected);
            label(draw, *at, "truss start", kSelected);
        }
}

}  // namespace previs::app
