#include "fixture_panel.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <charconv>
#include <sstream>

#include "previs/core/aim.hpp"
#include "previs/render/image_texture.hpp"

namespace previs::app {

namespace {

// Applies `edit` to the state of every selected fixture.
template <class Edit>
void for_selected(Show& show, const FixturePanelState& state, Edit edit) {
    for (std::size_t i = 0; i < show.fixture_states.size(); ++i)
        if (state.selected[i]) edit(show.fixture_states[i], show.rig.types[show.rig.fixtures[i].type]);
}

// A slider on the first selected fixture's value that sets it on the whole selection.
template <class Field>
void attribute_slider(Show& show, FixturePanelState& state, std::size_t first, const char* label, Field field,
                      float lo, float hi, const char* format) {
    float value = field(show.fixture_states[first]);
    if (ImGui::SliderFloat(label, &value, lo, hi, format))
        for_selected(show, state, [&](FixtureState& s, const FixtureType&) { field(s) = value; });
}

ImTextureID texture_id(const gl::Texture& t) { return reinterpret_cast<ImTextureID>(std::uintptr_t(t.id())); }

// Thumbnails of a gobo wheel's slots; a click puts that slot in every selected fixture.
void gobo_picker(Show& show, FixturePanelState& state, std::size_t first, int wheel) {
    const FixtureType& type = show.rig.types[show.rig.fixtures[first].type];
    if (wheel >= int(type.gobo_wheels.size())) return;
    const Wheel& w = type.gobo_wheels[std::size_t(wheel)];
    ImGui::Text("gobo wheel %d", wheel + 1);
    const int current = show.fixture_states[first].gobos[std::size_t(wheel)].slot;
    for (std::size_t slot = 0; slot < w.slots.size(); ++slot) {
        const std::string name = w.slots[slot].gobo.empty() ? "open" : w.slots[slot].gobo;
        const auto gobo = show.find_gobo(name);
        ImGui::PushID(wheel * 100 + int(slot));
        const ImVec4 frame = int(slot) == current ? ImVec4(1, 0.7f, 0.2f, 1) : ImVec4(0, 0, 0, 0);
        bool clicked = false;
        if (gobo && *gobo < state.thumbnails.size()) {
            clicked = ImGui::ImageButton(texture_id(state.thumbnails[*gobo]), ImVec2(36, 36), ImVec2(0, 0),
                                         ImVec2(1, 1), 2, frame);
        } else {
            clicked = ImGui::Button(name.c_str(), ImVec2(40, 40));
        }
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%zu: %s", slot, w.slots[slot].name.c_str());
        if (clicked)
            for_selected(show, state, [&](FixtureState& s, const FixtureType& t) {
                if (wheel < int(t.gobo_wheels.size()) && slot < t.gobo_wheels[std::size_t(wheel)].slots.size())
                    s.gobos[std::size_t(wheel)].slot = int(slot);
            });
        ImGui::PopID();
        if ((slot + 1) % 6 != 0 && slot + 1 < w.slots.size()) ImGui::SameLine();
    }
}

void wheel_combo(Show& show, FixturePanelState& state, std::size_t first, const char* label,
                 const std::optional<Wheel>& wheel, int FixtureState::*slot_field) {
    if (!wheel) return;
    const int current = show.fixture_states[first].*slot_field;
    const char* preview = current < int(wheel->slots.size()) ? wheel->slots[std::size_t(current)].name.c_str() : "?";
    if (ImGui::BeginCombo(label, preview)) {
        for (std::size_t slot = 0; slot < wheel->slots.size(); ++slot)
            if (ImGui::Selectable(wheel->slots[slot].name.c_str(), int(slot) == current))
                for_selected(show, state, [&](FixtureState& s, const FixtureType&) { s.*slot_field = int(slot); });
        ImGui::EndCombo();
    }
}

void attribute_controls(Show& show, FixturePanelState& state, std::size_t first) {
    const FixtureType& type = show.rig.types[show.rig.fixtures[first].type];
    attribute_slider(show, state, first, "pan", [](FixtureState& s) -> float& { return s.pan_deg; },
                     -0.5f * type.pan_range_deg, 0.5f * type.pan_range_deg, "%.1f deg");
    attribute_slider(show, state, first, "tilt", [](FixtureState& s) -> float& { return s.tilt_deg; },
                     -0.5f * type.tilt_range_deg, 0.5f * type.tilt_range_deg, "%.1f deg");
    attribute_slider(show, state, first, "zoom", [](FixtureState& s) -> float& { return s.zoom_deg; },
                     type.zoom_min_deg, std::max(type.zoom_max_deg, type.zoom_min_deg + 0.1f), "%.1f deg");
    attribute_slider(show, state, first, "dimmer", [](FixtureState& s) -> float& { return s.dimmer; }, 0, 1, "%.2f");
    glm::vec3 color = show.fixture_states[first].color;
    if (ImGui::ColorEdit3("colour", &color.x, ImGuiColorEditFlags_Float))
        for_selected(show, state, [&](FixtureState& s, const FixtureType&) { s.color = color; });
    wheel_combo(show, state, first, "colour wheel", type.color_wheel, &FixtureState::color_slot);
    gobo_picker(show, state, first, 0);
    attribute_slider(show, state, first, "gobo 1 rotation",
                     [](FixtureState& s) -> float& { return s.gobos[0].rotation_deg; }, -180, 180, "%.0f deg");
    attribute_slider(show, state, first, "gobo 1 spin",
                     [](FixtureState& s) -> float& { return s.gobos[0].spin_rpm; }, -60, 60, "%.1f rpm");
    gobo_picker(show, state, first, 1);
    wheel_combo(show, state, first, "prism", type.prism_wheel, &FixtureState::prism_slot);
    attribute_slider(show, state, first, "prism rotation",
                     [](FixtureState& s) -> float& { return s.prism_rotation_deg; }, -180, 180, "%.0f deg");
    attribute_slider(show, state, first, "focus", [](FixtureState& s) -> float& { return s.focus; }, 0, 1, "%.2f");
    attribute_slider(show, state, first, "iris", [](FixtureState& s) -> float& { return s.iris; }, 0.05f, 1, "%.2f");
    attribute_slider(show, state, first, "frost", [](FixtureState& s) -> float& { return s.frost; }, 0, 1, "%.2f");
    float strobe = show.fixture_states[first].shutter == ShutterMode::strobe ? show.fixture_states[first].strobe_hz : 0.0f;
    if (ImGui::SliderFloat("strobe", &strobe, 0, 25, strobe > 0 ? "%.1f Hz" : "off"))
        for_selected(show, state, [&](FixtureState& s, const FixtureType&) {
            s.shutter = strobe > 0 ? ShutterMode::strobe : ShutterMode::open;
            s.strobe_hz = strobe;
        });
}

}  // namespace

std::optional<std::vector<int>> parse_fixture_numbers(const std::string& text) {
    std::vector<int> numbers;
    std::stringstream in(text);
    std::string part;
    while (std::getline(in, part, ',')) {
        part.erase(0, part.find_first_not_of(' '));
        part.erase(part.find_last_not_of(' ') + 1);
        if (part.empty()) continue;
        int lo = 0, hi = 0;
        const auto dash = part.find('-', 1);
        const auto parse = [](std::string_view s, int& v) {
            const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
            return ec == std::errc() && end == s.data() + s.size();
        };
        if (dash == std::string::npos) {
            if (!parse(part, lo)) return std::nullopt;
            hi = lo;
        } else if (!parse(std::string_view(part).substr(0, dash), lo) ||
                   !parse(std::string_view(part).substr(dash + 1), hi) || hi < lo || hi - lo > 10000) {
            return std::nullopt;
        }
        for (int n = lo; n <= hi; ++n) numbers.push_back(n);
    }
    return numbers;
}

bool select_fixtures(const Show& show, FixturePanelState& state, const std::string& text) {
    const auto numbers = parse_fixture_numbers(text);
    if (!numbers) return false;
    for (std::size_t i = 0; i < show.rig.fixtures.size(); ++i)
        state.selected[i] = std::find(numbers->begin(), numbers->end(), show.rig.fixtures[i].number) != numbers->end();
    return true;
}

void prepare_fixture_panel(FixturePanelState& state, const Show& show) {
    state.selected.assign(show.rig.fixtures.size(), false);
    state.thumbnails.clear();
    for (const Gobo& g : show.gobos) state.thumbnails.push_back(gl::upload_display_texture(g.image));
}

void fixture_panel(Show& show, FixturePanelState& state) {
    if (show.rig.fixtures.empty()) return;
    ImGui::SetNextWindowPos(ImVec2(ImGui::GetIO().DisplaySize.x - 350, 10), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(340, 700), ImGuiCond_FirstUseEver);
    ImGui::Begin("Fixtures");
    ImGui::SetNextItemWidth(150);
    if (ImGui::InputTextWithHint("##numbers", "101-104, 201", &state.select_numbers,
                                 ImGuiInputTextFlags_EnterReturnsTrue)) {
        select_fixtures(show, state, state.select_numbers);
    }
    ImGui::SameLine();
    if (ImGui::Button("all")) std::fill(state.selected.begin(), state.selected.end(), true);
    ImGui::SameLine();
    if (ImGui::Button("none")) std::fill(state.selected.begin(), state.selected.end(), false);
    ImGui::Checkbox("aim at next click", &state.aiming);
    ImGui::SameLine();
    ImGui::Checkbox("instant", &state.instant_moves);

    if (ImGui::BeginListBox("##fixtures", ImVec2(-1, 160))) {
        for (std::size_t i = 0; i < show.rig.fixtures.size(); ++i) {
            const Fixture& f = show.rig.fixtures[i];
            const std::string label = std::to_string(f.number) + "  " + f.name + "  (" +
                                      show.rig.types[f.type].name.substr(0, 24) + ")";
            if (ImGui::Selectable(label.c_str(), state.selected[i])) {
                if (!ImGui::GetIO().KeyCtrl) std::fill(state.selected.begin(), state.selected.end(), false);
                state.selected[i] = !state.selected[i] || !ImGui::GetIO().KeyCtrl;
            }
        }
        ImGui::EndListBox();
    }
    const auto first = std::find(state.selected.begin(), state.selected.end(), true);
    if (first != state.selected.end()) attribute_controls(show, state, std::size_t(first - state.selected.begin()));
    else ImGui::TextDisabled("select fixtures (ctrl adds) or click one in the view");
    ImGui::End();
}

bool fixture_click(Show& show, FixturePanelState& state, const Ray& ray, bool add) {
    if (state.aiming) {
        const auto hit = raycast(show.venue, ray);
        if (!hit) return false;
        for (std::size_t i = 0; i < show.rig.fixtures.size(); ++i) {
            if (!state.selected[i]) continue;
            FixtureState& s = show.fixture_states[i];
            const Fixture& f = show.rig.fixtures[i];
            if (const auto pt = aim_at(f, show.rig.types[f.type], hit->point, {s.pan_deg, s.tilt_deg})) {
                s.pan_deg = pt->pan_deg;
                s.tilt_deg = pt->tilt_deg;
            }
        }
        state.aiming = false;
        return true;
    }
    std::optional<std::size_t> nearest;
    float nearest_distance = 0.0f;
    for (std::size_t i = 0; i < show.rig.fixtures.size(); ++i) {
        const Fixture& f = show.rig.fixtures[i];
        const float radius = 0.5f * show.rig.types[f.type].body_size.z;
        if (const auto t = ray_sphere(ray, f.position, radius); t && (!nearest || *t < nearest_distance)) {
            nearest = i;
            nearest_distance = *t;
        }
    }
    if (!nearest) return false;
    if (!add) std::fill(state.selected.begin(), state.selected.end(), false);
    state.selected[*nearest] = !add || !state.selected[*nearest];
    return true;
}

}  // namespace previs::app
