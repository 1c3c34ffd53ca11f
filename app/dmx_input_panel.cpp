#include "dmx_input_panel.hpp"

#include <imgui.h>

#include <chrono>

namespace previs::app {

void dmx_input_section(const control::NetInput* input) {
    if (!input) {
        ImGui::TextUnformatted("Art-Net, sACN: off (--artnet, --sacn)");
        return;
    }
    ImGui::TextWrapped("listening for %s", input->description().c_str());
    const auto sources = input->sources();
    const auto now = std::chrono::steady_clock::now();
    if (sources.empty()) ImGui::TextUnformatted("no sources");
    // Five narrow columns: the panel is the width of the Network section's text.
    if (!sources.empty() &&
        ImGui::BeginTable("dmx sources", 5, ImGuiTableFlags_SizingStretchProp | ImGuiTableFlags_RowBg)) {
        for (const char* heading : {"source", "univ.", "prio.", "pkt/s", "last"}) ImGui::TableSetupColumn(heading);
        ImGui::TableHeadersRow();
        for (const control::SourceInfo& s : sources) {
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            // Art-Net sources are named after the protocol already.
            if (s.protocol == control::Protocol::sacn) ImGui::Text("%s (sACN)", s.name.c_str());
            else ImGui::TextUnformatted(s.name.c_str());
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", s.address.c_str());
            ImGui::TableNextColumn();
            ImGui::Text("%d", s.universe);
            ImGui::TableNextColumn();
            ImGui::Text("%d", s.priority);
            ImGui::TableNextColumn();
            ImGui::Text("%.0f", s.packets_per_s);
            ImGui::TableNextColumn();
            ImGui::Text("%.1f s", std::chrono::duration<double>(now - s.last).count());
        }
        ImGui::EndTable();
    }
    const control::ReceiverStats stats = input->stats();
    using count = unsigned long long;
    ImGui::TextWrapped("%llu packets applied; ArtPoll answered %llu, ArtSync %llu; timed out %llu, terminated %llu",
                       count(stats.applied), count(stats.polls), count(stats.syncs), count(stats.timed_out),
                       count(stats.terminated));
    ImGui::TextWrapped(
        "poll replies dropped %llu (rate limit); targeted polls for other nodes %llu; sources that made room for a "
        "newcomer %llu",
        count(stats.poll_replies_dropped), count(stats.polls_for_others), count(stats.sources_evicted));
    ImGui::TextWrapped(
        "refused: malformed %llu, not listened for %llu, out of sequence %llu, too many sources %llu; "
        "ignored: preview %llu, other start codes %llu, sync and discovery %llu, other interfaces %llu",
        count(stats.malformed), count(stats.not_mapped), count(stats.out_of_sequence), count(stats.sources_refused),
        count(stats.preview), count(stats.other_start_code), count(stats.extended), count(input->other_interface()));
    if (!stats.last_refusal.empty()) ImGui::TextWrapped("last refused: %s", stats.last_refusal.c_str());
}

}  // namespace previs::app
