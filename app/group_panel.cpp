#include "group_panel.hpp"

#include <imgui.h>

#include <algorithm>

#include "previs/core/text.hpp"
#include "text_field.hpp"

namespace previs::app {

namespace {

// The members of the open group, each with up and down buttons.
void members(ShowSession& session, const Group& group, GroupPanelState& state, Stage::Time now) {
    const Rig& rig = session.show().rig;
    for (std::size_t m = 0; m < group.members.size(); ++m) {
        ImGui::PushID(int(m));
        const CellRef member = group.members[m];
        const std::string text = member_text(rig, member) + "  " + rig.fixtures[member.fixture].name;
        std::optional<std::size_t> to;
        if (ImGui::ArrowButton("up", ImGuiDir_Up) && m > 0) to = m - 1;
        ImGui::SameLine();
        if (ImGui::ArrowButton("down", ImGuiDir_Down) && m + 1 < group.members.size()) to = m + 1;
        ImGui::SameLine();
        ImGui::TextUnformatted(text.c_str());
        ImGui::PopID();
        if (to) {
            if (auto moved = session.move_group_member(group.number, m, *to, now); !moved)
                state.message = moved.error().message;
            return;  // the group changed under the loop
        }
    }
}

}  // namespace

void group_panel(ShowSession& session, FixturePanelState& fixtures, GroupPanelState& state, Stage::Time now) {
    ImGui::SetNextItemWidth(100);
    ImGui::InputInt("group", &state.number);
    state.number = std::clamp(state.number, 1, kMaxGroupNumber);
    ImGui::SameLine();
    if (ImGui::Button("store selection")) {
        if (auto stored = session.store_group(state.number, fixtures.selection, now); !stored)
            state.message = "store group: " + stored.error().message;
        else {
            state.message = "stored group " + std::to_string(state.number);
            state.open = state.number;
            state.name = find_group(session.show().groups, state.number)->name;
        }
    }
    if (!state.message.empty()) ImGui::TextWrapped("%s", state.message.c_str());

    const std::vector<Group>& groups = session.show().groups;
    for (const Group& g : groups) {
        const std::string label = std::to_string(g.number) + (g.name.empty() ? "" : "  " + g.name) + "  (" +
                                  std::to_string(g.members.size()) + ")##" + std::to_string(g.number);
        if (ImGui::Selectable(label.c_str(), state.open == g.number)) {
            // Selecting a group selects its members, in its order.
            state.open = g.number;
            state.name = g.name;
            fixtures.selection = g.members;
        }
    }
    const Group* open = state.open ? find_group(groups, *state.open) : nullptr;
    if (!open) return;
    ImGui::Separator();
    if (text_field("name", nullptr, state.name, kMaxNameBytes, ImGuiInputTextFlags_EnterReturnsTrue))
        if (auto renamed = session.rename_group(open->number, state.name, now); !renamed)
            state.message = renamed.error().message;
    ImGui::SameLine();
    if (ImGui::Button("delete group")) {
        if (auto deleted = session.delete_group(open->number, now); !deleted) state.message = deleted.error().message;
        state.open.reset();
        return;
    }
    members(session, *open, state, now);
}

}  // namespace previs::app
