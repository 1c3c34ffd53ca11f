#include "patch_panel.hpp"
#include "previs/core/text.hpp"
#include "text_field.hpp"

#include <imgui.h>

#include <algorithm>
#include <charconv>
#include <tuple>

#include "previs/core/manual_focus.hpp"
#include "previs/io/fixture_type_file.hpp"

namespace previs::app {

namespace {

const ImVec4 kConflict{1.0f, 0.4f, 0.35f, 1.0f};
constexpr std::size_t kPreviewLines = 8;  // fixtures a preview lists before "... and N more"

std::optional<std::size_t> type_in_show(const Show& show, const std::string& file) {
    for (std::size_t t = 0; t < show.type_refs.size(); ++t)
        if (show.type_refs[t].file == file) return t;
    return std::nullopt;
}

// The types to pick from that match the search: the show's own, then the built-in ones and the
// library's it lacks.
std::vector<io::KnownType> known_types(const Show& show, const PatchPanelState& state) {
    std::vector<io::KnownType> known;
    for (std::size_t t = 0; t < show.type_refs.size(); ++t) {
        io::KnownType own{show.type_refs[t].file, show.rig.types[t].manufacturer, show.rig.types[t].name};
        if (io::matches(own, state.search)) known.push_back(std::move(own));
    }
    for (const auto* list : {&state.builtin, &state.library})
        for (const io::KnownType& k : *list)
            if (io::matches(k, state.search) && !type_in_show(show, k.file)) known.push_back(k);
    return known;
}

void pick(const Show& show, PatchPanelState& state, const std::string& file) {
    state.picked = file;
    state.picked_type.reset();
    state.mode = 0;
    state.edit_type = -1;
    state.edit_mode = -1;
    if (type_in_show(show, file)) return;
    auto type = io::load_fixture_type(io::fixture_type_path(file, state.show_dir));
    if (!type) {
        state.message = type.error().message;
        state.picked.clear();
        return;
    }
    state.picked_type = std::move(*type);
}

// The picked type as the show's rig will have it: its index and the type.
struct Picked {
    std::size_t index;
    const FixtureType* type;
};
std::optional<Picked> picked(const Show& show, const PatchPanelState& state) {
    if (state.picked.empty()) return std::nullopt;
    if (const auto t = type_in_show(show, state.picked)) return Picked{*t, &show.rig.types[*t]};
    if (!state.picked_type) return std::nullopt;
    return Picked{show.rig.types.size(), &*state.picked_type};  // where io::add_fixture_type will put it
}

// The rig edits are planned on: the show's, with the picked type appended while the show lacks it.
Rig planning_rig(const Show& show, const PatchPanelState& state) {
    Rig rig = show.rig;
    if (!state.picked.empty() && !type_in_show(show, state.picked) && state.picked_type)
        rig.types.push_back(*state.picked_type);
    return rig;
}

// Puts the picked type into the show if it lacks it, for an edit that uses it.
bool load_picked(Show& show, PatchPanelState& state) {
    if (type_in_show(show, state.picked)) return true;
    if (auto added = io::add_fixture_type(show, state.picked, state.show_dir); !added) {
        state.message = added.error().message;
        return false;
    }
    state.picked_type.reset();
    return true;
}

// A typed whole number: empty is none.
Result<std::optional<int>> typed_int(const std::string& text, const char* field) {
    if (text.empty()) return std::nullopt;
    int value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc{} || end != text.data() + text.size())
        return fail(std::string(field) + ": " + in_quotes(text) + " is not a whole number");
    return value;
}

std::string patch_text(const Fixture& f) {
    return std::to_string(f.number) + " " + f.name + "  " + std::to_string(f.universe) + "." +
           std::to_string(f.address);
}

// The fixtures a plan adds or changes, or its conflict in red.
void preview(const Result<RigEdit>& plan, const Rig& rig) {
    if (!plan) {
        ImGui::PushStyleColor(ImGuiCol_Text, kConflict);
        ImGui::TextWrapped("%s", plan.error().message.c_str());
        ImGui::PopStyleColor();
        return;
    }
    std::size_t shown = 0, more = 0;
    for (std::size_t i = 0; i < plan->fixtures.size(); ++i) {
        const auto was = plan->previous[i];
        if (was && rig.fixtures[*was] == plan->fixtures[i]) continue;
        if (shown++ < kPreviewLines)
            ImGui::BulletText("%s%s", patch_text(plan->fixtures[i]).c_str(), was ? "" : "  (new)");
        else ++more;
    }
    if (more > 0) ImGui::TextDisabled("... and %zu more", more);
    if (shown == 0) ImGui::TextDisabled("no change");
}

void mode_combo(const char* label, const FixtureType& type, int& mode, bool unchanged_choice) {
    const char* current =
        mode >= 0 && std::size_t(mode) < type.modes.size() ? type.modes[std::size_t(mode)].name.c_str() : "(unchanged)";
    if (!ImGui::BeginCombo(label, current)) return;
    if (unchanged_choice && ImGui::Selectable("(unchanged)", mode < 0)) mode = -1;
    for (std::size_t m = 0; m < type.modes.size(); ++m) {
        const std::string text = type.modes[m].name + " (" + std::to_string(type.modes[m].footprint) + " slots)";
        if (ImGui::Selectable(text.c_str(), int(m) == mode)) mode = int(m);
    }
    ImGui::EndCombo();
}

void type_list(const Show& show, PatchPanelState& state) {
    ImGui::SetNextItemWidth(-1);
    text_field("##search", "search manufacturer, name", state.search, kMaxNameBytes);
    if (!ImGui::BeginListBox("##types", ImVec2(-1, 90))) return;
    // QLC+'s library is some 1,400 types: only the visible rows are laid out.
    const std::vector<io::KnownType> known = known_types(show, state);
    ImGuiListClipper clipper;
    clipper.Begin(int(known.size()));
    while (clipper.Step())
        for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) {
            const io::KnownType& k = known[std::size_t(i)];
            const std::string label = k.name + "  -  " + k.manufacturer + "##" + k.file;
            if (ImGui::Selectable(label.c_str(), k.file == state.picked)) pick(show, state, k.file);
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", k.file.c_str());
        }
    ImGui::EndListBox();
}

// What an imported type's file held that the model could not (FixtureType::import_losses).
void import_losses(const FixtureType& type) {
    if (type.import_losses.empty()) return;
    ImGui::TextDisabled("not taken from the file:");
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    for (const std::string& line : type.import_losses) {
        ImGui::Bullet();
        ImGui::TextWrapped("%s", line.c_str());
    }
    ImGui::PopStyleColor();
}

void add_section(Show& show, PatchPanelState& state) {
    type_list(show, state);
    const auto type = picked(show, state);
    if (!type) {
        ImGui::TextDisabled("pick a type");
        return;
    }
    state.mode = std::clamp(state.mode, 0, std::max(int(type->type->modes.size()) - 1, 0));
    import_losses(*type->type);
    mode_combo("mode", *type->type, state.mode, false);
    ImGui::SetNextItemWidth(90);
    ImGui::InputInt("count", &state.count);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(90);
    ImGui::InputInt("universe", &state.universe);
    ImGui::SetNextItemWidth(90);
    text_field("first number", "next", state.first_number, kNumberBytes);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(60);
    text_field("address", "free", state.first_address, kNumberBytes);

    const Rig rig = planning_rig(show, state);
    const auto request = [&]() -> Result<AddFixtures> {
        auto number = typed_int(state.first_number, "first number");
        if (!number) return std::unexpected(number.error());
        auto address = typed_int(state.first_address, "address");
        if (!address) return std::unexpected(address.error());
        const Aabb bounds = show.venue.bounds();
        const glm::vec3 centre = bounds.empty() ? glm::vec3(0.0f) : bounds.center();
        const std::size_t mode = std::size_t(state.mode);
        return AddFixtures{.type = type->index,
                           .mode = mode < type->type->modes.size() ? type->type->modes[mode].name : "",
                           .count = state.count,
                           .first_number = *number,
                           .universe = state.universe,
                           .first_address = *address,
                           .position = {centre.x, centre.y, state.trim_m},
                           .spacing_m = state.spacing_m};
    }();
    const Result<RigEdit> plan = request ? plan_add(rig, *request) : std::unexpected(request.error());
    preview(plan, rig);
    ImGui::BeginDisabled(!plan);
    if (ImGui::Button("add") && load_picked(show, state)) {
        if (auto edit = plan_add(show.rig, *request)) {
            state.pending = std::move(*edit);
            state.message.clear();
        } else {
            state.message = edit.error().message;
        }
    }
    ImGui::EndDisabled();
}

// What the selection's typed fields ask for.
Result<PatchChange> typed_change(const PatchPanelState& state, const FixtureType& mode_type) {
    PatchChange change;
    if (state.edit_type >= 0) change.type = std::size_t(state.edit_type);
    if (state.edit_mode >= 0) change.mode = mode_type.modes[std::size_t(state.edit_mode)].name;
    for (const auto& [text, field, out] : {std::tuple{&state.edit_universe, "universe", &change.universe},
                                           std::tuple{&state.edit_address, "address", &change.address},
                                           std::tuple{&state.edit_number, "number", &change.number}}) {
        auto value = typed_int(*text, field);
        if (!value) return std::unexpected(value.error());
        *out = *value;
    }
    if (!state.edit_name.empty()) change.name = state.edit_name;
    return change;
}

void selection_section(Show& show, PatchPanelState& state, const std::vector<std::size_t>& selection) {
    if (selection.empty()) {
        ImGui::TextDisabled("select fixtures (Fixtures panel, or click them)");
        return;
    }
    const Fixture& first = show.rig.fixtures[selection.front()];
    ImGui::Text("%zu selected, first %d %s", selection.size(), first.number, first.name.c_str());

    // The type: the show's, or the picked one the show lacks (at index rig.types.size()).
    const Rig rig = planning_rig(show, state);
    if (state.edit_type >= int(rig.types.size())) state.edit_type = -1;
    const char* current = state.edit_type < 0 ? "(unchanged)" : rig.types[std::size_t(state.edit_type)].name.c_str();
    if (ImGui::BeginCombo("type", current)) {
        if (ImGui::Selectable("(unchanged)", state.edit_type < 0)) state.edit_type = -1;
        for (std::size_t t = 0; t < rig.types.size(); ++t)
            if (ImGui::Selectable((rig.types[t].name + "##" + std::to_string(t)).c_str(), int(t) == state.edit_type)) {
                state.edit_type = int(t);
                state.edit_mode = -1;
            }
        ImGui::EndCombo();
    }
    const FixtureType& mode_type = rig.types[state.edit_type < 0 ? first.type : std::size_t(state.edit_type)];
    if (state.edit_mode >= int(mode_type.modes.size())) state.edit_mode = -1;
    mode_combo("mode##edit", mode_type, state.edit_mode, true);
    ImGui::SetNextItemWidth(70);
    text_field("universe##edit", std::to_string(first.universe).c_str(), state.edit_universe, kNumberBytes);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(70);
    text_field("address##edit", std::to_string(first.address).c_str(), state.edit_address, kNumberBytes);
    ImGui::SetNextItemWidth(70);
    text_field("number##edit", std::to_string(first.number).c_str(), state.edit_number, kNumberBytes);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(110);
    text_field("name##edit", first.name.c_str(), state.edit_name, kMaxNameBytes);

    const Result<PatchChange> change = typed_change(state, mode_type);
    const Result<RigEdit> plan = change ? plan_patch(rig, selection, *change) : std::unexpected(change.error());
    const bool typed = state.edit_type >= 0 || state.edit_mode >= 0 || !state.edit_universe.empty() ||
                       !state.edit_address.empty() || !state.edit_number.empty() || !state.edit_name.empty();
    if (typed) preview(plan, rig);
    ImGui::BeginDisabled(!typed || !plan);
    const bool uses_picked = state.edit_type >= int(show.rig.types.size());
    if (ImGui::Button("apply") && (!uses_picked || load_picked(show, state))) {
        if (auto edit = plan_patch(show.rig, selection, *change)) {
            state.pending = std::move(*edit);
            state.message.clear();
            state.edit_type = state.edit_mode = -1;
            state.edit_universe.clear();
            state.edit_address.clear();
            state.edit_number.clear();
            state.edit_name.clear();
        } else {
            state.message = edit.error().message;
        }
    }
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (ImGui::Button(("delete " + std::to_string(selection.size())).c_str())) {
        state.pending = plan_delete(show.rig, selection);
        state.message.clear();
    }
}

// A typed edit of the selection: pending, or the conflict as the message.
void plan_or_refuse(PatchPanelState& state, const Result<RigEdit>& plan, const char* what) {
    if (plan) {
        state.pending = *plan;
        state.message.clear();
    } else {
        state.message = std::string(what) + ": " + plan.error().message;
    }
}

// The picked type in place of the selection's, in its mode of the same channel count, patch and
// mount point kept (plan_swap_type): how a stub GDTF gives way to the manufacturer's file.
void swap_row(Show& show, PatchPanelState& state, const std::vector<std::size_t>& selection) {
    const auto type = picked(show, state);
    if (selection.empty() || !type) return;
    const Result<RigEdit> plan = plan_swap_type(planning_rig(show, state), selection, type->index);
    ImGui::BeginDisabled(!plan);
    if (ImGui::Button(("swap to " + short_name(*type->type)).c_str()) && load_picked(show, state))
        plan_or_refuse(state, plan_swap_type(show.rig, selection, type->index), "swap");
    ImGui::EndDisabled();
    if (!plan && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
        ImGui::SetTooltip("%s", plan.error().message.c_str());
}

void hang_section(const Show& show, PatchPanelState& state, const std::vector<std::size_t>& selection) {
    const HangMode before = state.hang;
    for (const auto& [mode, label] : {std::pair{HangMode::off, "off"}, std::pair{HangMode::truss, "on a truss"},
                                      std::pair{HangMode::point, "at a point"}}) {
        if (ImGui::RadioButton(label, state.hang == mode)) state.hang = mode;
        ImGui::SameLine();
    }
    ImGui::NewLine();
    if (state.hang != before) state.truss_start.reset();
    if (state.hang == HangMode::truss)
        ImGui::TextDisabled(state.truss_start ? "click the truss's other end" : "click one end of the truss");
    if (state.hang == HangMode::point) ImGui::TextDisabled("click the point to hang over");
    ImGui::SetNextItemWidth(80);
    ImGui::InputFloat("trim height", &state.trim_m, 0.5f, 1.0f, "%.2f m");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(80);
    ImGui::InputFloat("spacing", &state.spacing_m, 0.1f, 0.5f, "%.2f m");
    ImGui::Checkbox("fixture numbers in the view", &state.labels);
    if (selection.empty()) return;

    const Fixture& first = show.rig.fixtures[selection.front()];
    // Typed values: the first selected fixture's; Enter moves (or turns) the whole selection.
    glm::vec3 position = first.position;
    if (ImGui::InputFloat3("position", &position.x, "%.2f", ImGuiInputTextFlags_EnterReturnsTrue))
        plan_or_refuse(state, plan_move(show.rig, selection, position - first.position), "move");
    glm::vec3 mounting = first.mounting_deg;
    if (ImGui::InputFloat3("mounting", &mounting.x, "%.1f", ImGuiInputTextFlags_EnterReturnsTrue))
        plan_or_refuse(state, plan_mount(show.rig, selection, mounting), "mount");
    for (const auto& [preset, label] : {std::pair{Mounting::hung, "hung"}, std::pair{Mounting::standing, "standing"},
                                        std::pair{Mounting::on_its_side, "on its side"}}) {
        if (ImGui::Button(label)) plan_or_refuse(state, plan_mount(show.rig, selection, mounting_deg(preset)), "mount");
        ImGui::SameLine();
    }
    ImGui::NewLine();
}

// The selection's manual focus (plan_focus): pan and tilt typed for the lights focused by hand,
// Enter sets the look of every selected one; shown when the first selected is one.
void focus_section(const Show& show, PatchPanelState& state, const std::vector<std::size_t>& selection) {
    if (selection.empty()) return;
    const Fixture& first = show.rig.fixtures[selection.front()];
    const FixtureType& type = show.rig.types[first.type];
    const DmxMode* mode = type.find_mode(first.mode);
    if (!mode || !focused_by_hand(type, *mode)) return;
    ImGui::TextDisabled("focused by hand: pan and tilt are the look's, no channel drives them");
    const FixtureState& look = show.fixture_states[selection.front()];
    // The first's look: ImGui keeps what is being typed, Enter (or a step) gives it to the selection.
    for (const auto& [label, shown, range, pan] :
         {std::tuple{"focus pan", look.pan_deg, type.pan_range_deg, true},
          std::tuple{"focus tilt", look.tilt_deg, type.tilt_range_deg, false}}) {
        if (range <= 0.0f) continue;
        float typed = shown;
        ImGui::SetNextItemWidth(120);
        if (!ImGui::InputFloat(label, &typed, 1.0f, 10.0f, "%.1f deg", ImGuiInputTextFlags_EnterReturnsTrue)) continue;
        const ManualFocus focus = pan ? ManualFocus{typed, std::nullopt} : ManualFocus{std::nullopt, typed};
        if (auto looks = plan_focus(show, selection, focus)) {
            state.pending_looks = std::move(*looks);
            state.message.clear();
        } else {
            state.message = looks.error().message;
        }
    }
}

}  // namespace

Result<void> prepare_patch_panel(PatchPanelState& state, const std::filesystem::path& show_file,
                                 const std::filesystem::path& fixture_dir) {
    state.show_dir = show_file.parent_path();
    auto builtin = io::builtin_fixture_types();
    if (!builtin) return std::unexpected(builtin.error());
    state.builtin = std::move(*builtin);
    state.library = io::qlcplus_fixture_types();
    if (const std::filesystem::path own = io::user_fixture_dir(fixture_dir); !own.empty()) {
        std::vector<io::KnownType> mine = io::library_fixture_types(own);
        state.library.insert(state.library.begin(), mine.begin(), mine.end());
    }
    return {};
}

void patch_sections(Show& show, PatchPanelState& state, const std::vector<std::size_t>& selection) {
    if (ImGui::CollapsingHeader("Add fixtures", ImGuiTreeNodeFlags_DefaultOpen)) add_section(show, state);
    if (ImGui::CollapsingHeader("Patch the selection", ImGuiTreeNodeFlags_DefaultOpen)) {
        selection_section(show, state, selection);
        swap_row(show, state, selection);
    }
    if (ImGui::CollapsingHeader("Hang", ImGuiTreeNodeFlags_DefaultOpen)) {
        hang_section(show, state, selection);
        focus_section(show, state, selection);
    }
    if (!state.message.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, kConflict);
        ImGui::TextWrapped("%s", state.message.c_str());
        ImGui::PopStyleColor();
    }
}

void hang_click(const Show& show, PatchPanelState& state, const std::vector<std::size_t>& selection,
                const glm::vec3& point) {
    if (selection.empty()) {
        state.message = "hang: select the fixtures to hang first";
        return;
    }
    if (state.hang == HangMode::truss && !state.truss_start) {
        state.truss_start = point;
        return;
    }
    const Result<RigEdit> plan =
        state.hang == HangMode::truss
            ? plan_hang(show.rig, selection, *state.truss_start, point)
            : plan_place(show.rig, selection, point + glm::vec3(0, 0, state.trim_m), state.spacing_m);
    state.truss_start.reset();
    plan_or_refuse(state, plan, "hang");
    if (plan) state.hang = HangMode::off;
}

}  // namespace previs::app
