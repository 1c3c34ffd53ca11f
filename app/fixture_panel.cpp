#include "fixture_panel.hpp"
#include "previs/core/text.hpp"
#include "text_field.hpp"

#include <imgui.h>

#include <algorithm>
#include <array>

#include "previs/core/command_line.hpp"
#include "previs/core/command_run.hpp"
#include "previs/core/selection.hpp"
#include "previs/core/view_pick.hpp"
#include "previs/render/image_texture.hpp"

namespace previs::app {

namespace {

// The selection's programmer at this frame: controls show the first selected fixture's state
// as the stage resolves it, and an edit goes into the programmer of every selected fixture.
struct Editing {
    const Show& show;
    Stage& stage;
    Stage::Time now;
    const FixturePanelState& state;
    std::size_t first;
    FixtureState shown;  // the first selected fixture's state

    const FixtureType& type_of(std::size_t i) const { return show.rig.types[show.rig.fixtures[i].type]; }

    // Applies `edit` to each selected fixture's state and records `param` in its programmer.
    template <class Edit>
    void apply(Param param, Edit edit) const {
        for (const std::size_t i : fixtures_of(state.selection)) {
            FixtureState s = stage.resolve(i, now);
            edit(s, type_of(i));
            stage.set(Source::programmer, i, param_bit(param), s, now);
        }
    }
};

// A slider on the first selected fixture's value that sets it on the whole selection.
template <class Field>
void attribute_slider(const Editing& e, Param param, const char* label, Field field, float lo, float hi,
                      const char* format) {
    FixtureState shown = e.shown;
    float value = field(shown);
    if (ImGui::SliderFloat(label, &value, lo, hi, format))
        e.apply(param, [&](FixtureState& s, const FixtureType&) { field(s) = value; });
}

ImTextureID texture_id(const gl::Texture& t) { return reinterpret_cast<ImTextureID>(std::uintptr_t(t.id())); }

// Thumbnails of a gobo wheel's slots; a click puts that slot in every selected fixture.
void gobo_picker(const Editing& e, int wheel) {
    const FixtureType& type = e.type_of(e.first);
    if (wheel >= int(type.gobo_wheels.size())) return;
    const Wheel& w = type.gobo_wheels[std::size_t(wheel)];
    ImGui::Text("gobo wheel %d", wheel + 1);
    const int current = e.shown.gobos[std::size_t(wheel)].slot;
    for (std::size_t slot = 0; slot < w.slots.size(); ++slot) {
        const std::string name = w.slots[slot].gobo.empty() ? "open" : w.slots[slot].gobo;
        const auto gobo = e.show.find_gobo(name);
        ImGui::PushID(wheel * 100 + int(slot));
        const ImVec4 frame = int(slot) == current ? ImVec4(1, 0.7f, 0.2f, 1) : ImVec4(0, 0, 0, 0);
        bool clicked = false;
        if (gobo && *gobo < e.state.thumbnails.size()) {
            clicked = ImGui::ImageButton(texture_id(e.state.thumbnails[*gobo]), ImVec2(36, 36), ImVec2(0, 0),
                                         ImVec2(1, 1), 2, frame);
        } else {
            clicked = ImGui::Button(name.c_str(), ImVec2(40, 40));
        }
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%zu: %s", slot, w.slots[slot].name.c_str());
        if (clicked)
            e.apply(wheel == 0 ? Param::Gobo1 : Param::Gobo2, [&](FixtureState& s, const FixtureType& t) {
                if (wheel < int(t.gobo_wheels.size()) && slot < t.gobo_wheels[std::size_t(wheel)].slots.size())
                    s.gobos[std::size_t(wheel)].slot = int(slot);
            });
        ImGui::PopID();
        if ((slot + 1) % 6 != 0 && slot + 1 < w.slots.size()) ImGui::SameLine();
    }
}

// A wheel's slots in a combo; picking one sets it, through `set`, on every selected fixture whose
// type has that slot.
template <class Set>
void wheel_combo(const Editing& e, const char* label, std::optional<Wheel> FixtureType::*wheel_of, int current,
                 Param param, Set set) {
    const std::optional<Wheel>& wheel = e.type_of(e.first).*wheel_of;
    if (!wheel) return;
    const char* preview = current < int(wheel->slots.size()) ? wheel->slots[std::size_t(current)].name.c_str() : "?";
    if (!ImGui::BeginCombo(label, preview)) return;
    for (std::size_t slot = 0; slot < wheel->slots.size(); ++slot)
        if (ImGui::Selectable(wheel->slots[slot].name.c_str(), int(slot) == current))
            e.apply(param, [&](FixtureState& s, const FixtureType& t) {
                if ((t.*wheel_of) && slot < (t.*wheel_of)->slots.size()) set(s, *(t.*wheel_of), slot);
            });
    ImGui::EndCombo();
}

// Which source each of the first selected fixture's parameters shows, e.g.
// "network: Pan Tilt Dimmer / programmer: Gobo1".
void source_line(const Editing& e) {
    std::string line;
    for (const std::optional<Source> source : {std::optional{Source::programmer}, std::optional{Source::network},
                                               std::optional{Source::playback}, std::optional<Source>{}}) {
        std::string params;
        for (std::size_t p = 0; p < kParamCount; ++p)
            if (e.stage.controller(e.first, Param(p), e.now) == source)
                params += " " + std::string(param_name(Param(p)));
        if (params.empty()) continue;
        if (!line.empty()) line += "\n";
        line += std::string(source ? source_name(*source) : "show") + ":" + params;
    }
    // A box of fixed height (a line per source; more scrolls), so the controls below stay where
    // they are as parameters move from source to source.
    const float height = 4.0f * ImGui::GetTextLineHeightWithSpacing() + ImGui::GetStyle().WindowPadding.y;
    if (ImGui::BeginChild("sources", ImVec2(-1, height))) ImGui::TextWrapped("%s", line.c_str());
    ImGui::EndChild();
}

// Whether a DMX mode of the type drives `param` (a strobe needs a shutter channel to flash).
bool drives(const FixtureType& type, Param param) {
    return std::ranges::any_of(type.modes, [&](const DmxMode& m) { return mode_params(m).test(std::size_t(param)); });
}

// The controls of a light's beam: no zoom for a fixed beam; gobo and prism rotation, focus, iris,
// frost and strobe only where a DMX mode of the type has the channel (a PAR has none of them, a
// beam light's gobo wheel may not turn).
void beam_controls(const Editing& e, const FixtureType& type) {
    if (type.zoom_max_deg > type.zoom_min_deg)
        attribute_slider(
            e, Param::Zoom, "zoom", [](FixtureState& s) -> float& { return s.zoom_deg; }, type.zoom_min_deg,
            type.zoom_max_deg, "%.1f deg");
    attribute_slider(
        e, Param::Dimmer, "dimmer", [](FixtureState& s) -> float& { return s.dimmer; }, 0, 1, "%.2f");
    glm::vec3 color = e.shown.color;
    if (ImGui::ColorEdit3("colour", &color.x, ImGuiColorEditFlags_Float))
        e.apply(Param::Color, [&](FixtureState& s, const FixtureType&) {
            s.color = color;
            s.color_slot = 0;  // a mixed colour, not a wheel slot
        });
    // A colour wheel slot's filter becomes the beam's colour.
    wheel_combo(e, "colour wheel", &FixtureType::color_wheel, e.shown.color_slot, Param::Color,
                [](FixtureState& s, const Wheel& w, std::size_t slot) {
                    s.color_slot = int(slot);
                    s.color = w.slots[slot].color;
                });
    gobo_picker(e, 0);
    if (!type.gobo_wheels.empty() && drives(type, Param::Gobo1Pos)) {
        attribute_slider(
            e, Param::Gobo1Pos, "gobo 1 rotation", [](FixtureState& s) -> float& { return s.gobos[0].rotation_deg; },
            -180, 180, "%.0f deg");
        attribute_slider(
            e, Param::Gobo1Pos, "gobo 1 spin", [](FixtureState& s) -> float& { return s.gobos[0].spin_rpm; }, -60, 60,
            "%.1f rpm");
    }
    gobo_picker(e, 1);
    wheel_combo(e, "prism", &FixtureType::prism_wheel, e.shown.prism_slot, Param::Prism1,
                [](FixtureState& s, const Wheel&, std::size_t slot) { s.prism_slot = int(slot); });
    if (type.prism_wheel && drives(type, Param::Prism1Pos))
        attribute_slider(
            e, Param::Prism1Pos, "prism rotation", [](FixtureState& s) -> float& { return s.prism_rotation_deg; }, -180,
            180, "%.0f deg");
    if (drives(type, Param::Focus1))
        attribute_slider(
            e, Param::Focus1, "focus", [](FixtureState& s) -> float& { return s.focus; }, 0, 1, "%.2f");
    if (drives(type, Param::Iris))
        attribute_slider(
            e, Param::Iris, "iris", [](FixtureState& s) -> float& { return s.iris; }, 0.05f, 1, "%.2f");
    if (drives(type, Param::Frost1))
        attribute_slider(
            e, Param::Frost1, "frost", [](FixtureState& s) -> float& { return s.frost; }, 0, 1, "%.2f");
    float strobe = e.shown.shutter == ShutterMode::strobe ? e.shown.strobe_hz : 0.0f;
    if (drives(type, Param::Shutter1) && ImGui::SliderFloat("strobe", &strobe, 0, 25, strobe > 0 ? "%.1f Hz" : "off"))
        e.apply(Param::Shutter1, [&](FixtureState& s, const FixtureType&) {
            s.shutter = strobe > 0 ? ShutterMode::strobe : ShutterMode::open;
            s.strobe_hz = strobe;
        });
}

// The controls of what the first selected fixture's type has: pan and tilt where the yoke turns,
// the beam's where it throws light (a hazer throws none), a hazer's output and fan where a mode
// drives them.
void attribute_controls(const Editing& e) {
    const FixtureType& type = e.type_of(e.first);
    source_line(e);
    if (type.pan_range_deg > 0.0f)
        attribute_slider(
            e, Param::Pan, "pan", [](FixtureState& s) -> float& { return s.pan_deg; }, -0.5f * type.pan_range_deg,
            0.5f * type.pan_range_deg, "%.1f deg");
    if (type.tilt_range_deg > 0.0f)
        attribute_slider(
            e, Param::Tilt, "tilt", [](FixtureState& s) -> float& { return s.tilt_deg; }, -0.5f * type.tilt_range_deg,
            0.5f * type.tilt_range_deg, "%.1f deg");
    if (type.luminous_flux_lm > 0.0f) beam_controls(e, type);
    if (drives(type, Param::Haze1))
        attribute_slider(
            e, Param::Haze1, "haze", [](FixtureState& s) -> float& { return s.haze_output; }, 0, 1, "%.2f");
    if (drives(type, Param::Fan1))
        attribute_slider(
            e, Param::Fan1, "fan", [](FixtureState& s) -> float& { return s.fan; }, 0, 1, "%.2f");
}

// A short tag of the sources a fixture shows: "prog", "net", "cue", joined by "+"; "" = the show's look.
std::string source_tag(const Stage& stage, std::size_t fixture, Stage::Time now) {
    std::array<bool, kSourceCount> any{};
    for (std::size_t p = 0; p < kParamCount; ++p)
        if (const auto s = stage.controller(fixture, Param(p), now)) any[std::size_t(*s)] = true;
    static const char* const tags[kSourceCount] = {"cue", "net", "prog"};
    std::string tag;
    for (std::size_t s = kSourceCount; s-- > 0;)
        if (any[s]) tag += (tag.empty() ? "" : "+") + std::string(tags[s]);
    return tag;
}

// Fan: a parameter from a first to a last value over the selection in its order (as the command
// line's "fan"), in one row.
void fan_controls(const Show& show, Stage& stage, Stage::Time now, FixturePanelState& state) {
    static constexpr Param kFanned[] = {Param::Pan, Param::Tilt, Param::Zoom, Param::Dimmer};
    const auto at = std::ranges::find(kFanned, state.fan.param);
    int which = at == std::end(kFanned) ? 0 : int(at - std::begin(kFanned));
    ImGui::SetNextItemWidth(60);
    if (ImGui::Combo("##fan_param", &which, "pan\0tilt\0zoom\0dimmer\0")) state.fan.param = kFanned[which];
    ImGui::SameLine();
    ImGui::SetNextItemWidth(100);
    float values[2] = {state.fan.from, state.fan.to};
    if (ImGui::InputFloat2("##fan_values", values, "%.1f")) state.fan.from = values[0], state.fan.to = values[1];
    ImGui::SameLine();
    ImGui::SetNextItemWidth(75);
    int shape = int(state.fan.shape);
    if (ImGui::Combo("##fan_shape", &shape, "linear\0centre\0mirror\0")) state.fan.shape = FanShape(shape);
    ImGui::SameLine();
    if (ImGui::Button("fan")) {
        FanCommand fan = state.fan;
        if (fan.param == Param::Dimmer) fan.from /= 100.0f, fan.to /= 100.0f;  // typed in percent
        const auto done = program(show, stage, state.selection, fan, now);
        state.programmer_message = done ? *done : done.error().message;
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("from the first selected to the last (dimmer in percent)");
    if (!state.programmer_message.empty()) ImGui::TextWrapped("%s", state.programmer_message.c_str());
}

// A click on fixture i: it alone becomes the selection, or with `add` (ctrl) it joins the end of
// the selection or leaves it.
void toggle(FixturePanelState& state, std::size_t i, bool add) {
    const CellRef whole{i, std::nullopt};
    if (!add) {
        state.selection = {whole};
        return;
    }
    const auto had = std::erase_if(state.selection, [&](const CellRef& c) { return c.fixture == i; });
    if (had == 0) state.selection.push_back(whole);
}

}  // namespace

Result<std::size_t> select_fixtures(const Show& show, FixturePanelState& state, std::string_view text) {
    auto chosen = typed_selection(show.rig, text, state.selection);
    if (!chosen) return std::unexpected(chosen.error());
    state.selection = std::move(*chosen);
    return state.selection.size();
}

std::vector<bool> selected_flags(const FixturePanelState& state, std::size_t fixtures) {
    std::vector<bool> flags(fixtures, false);
    for (const CellRef& c : state.selection)
        if (c.fixture < fixtures) flags[c.fixture] = true;
    return flags;
}

void prepare_fixture_panel(FixturePanelState& state, const Show& show) {
    state.selection.clear();
    state.thumbnails.clear();
    for (const Gobo& g : show.gobos) state.thumbnails.push_back(gl::upload_display_texture(g.image));
}

void fixture_panel(const Show& show, Stage& stage, Stage::Time now, FixturePanelState& state) {
    if (show.rig.fixtures.empty()) {
        ImGui::TextWrapped("The rig is empty: add fixtures in Patch.");
        return;
    }
    ImGui::SetNextItemWidth(150);
    if (text_field("##numbers", "101 thru 104, 201", state.select_numbers, kMaxCommandBytes,
                   ImGuiInputTextFlags_EnterReturnsTrue)) {
        const auto selected = select_fixtures(show, state, state.select_numbers);
        state.select_refusal = selected ? std::string() : selected.error().message;
    }
    ImGui::SameLine();
    if (ImGui::Button("all")) {
        state.selection.clear();
        for (std::size_t i = 0; i < show.rig.fixtures.size(); ++i) state.selection.push_back({i, std::nullopt});
    }
    ImGui::SameLine();
    if (ImGui::Button("none")) state.selection.clear();
    if (!state.select_refusal.empty())
        ImGui::TextColored({1.0f, 0.43f, 0.35f, 1.0f}, "%s", state.select_refusal.c_str());
    if (ImGui::Checkbox("aim at next click", &state.aiming)) state.aim_first.reset();
    ImGui::SameLine();
    ImGui::SetNextItemWidth(110);
    int shape = int(state.aim_shape);
    if (ImGui::Combo("##aim_shape", &shape, "at one point\0along a line\0over an area\0")) {
        state.aim_shape = AimShape(shape);
        state.aim_first.reset();
    }
    if (state.aiming && state.aim_first) {
        ImGui::SameLine();
        ImGui::TextDisabled("click the other end");
    }
    ImGui::SameLine();
    ImGui::Checkbox("instant", &state.instant_moves);
    fan_controls(show, stage, now, state);
    // The programmer sits on top of the network and playback until it is cleared.
    if (ImGui::Button("clear selected"))
        for (const std::size_t i : fixtures_of(state.selection)) stage.release(Source::programmer, i);
    ImGui::SameLine();
    if (ImGui::Button("clear programmer")) stage.release(Source::programmer);

    if (ImGui::BeginListBox("##fixtures", ImVec2(-1, 160))) {
        const std::vector<bool> selected = selected_flags(state, show.rig.fixtures.size());
        for (std::size_t i = 0; i < show.rig.fixtures.size(); ++i) {
            const Fixture& f = show.rig.fixtures[i];
            const std::string tag = source_tag(stage, i, now);
            const std::string label = std::to_string(f.number) + "  " + f.name + (tag.empty() ? "" : "  [" + tag + "]");
            const bool clicked = ImGui::Selectable(label.c_str(), selected[i]);
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", show.rig.types[f.type].name.c_str());
            if (clicked) toggle(state, i, ImGui::GetIO().KeyCtrl);
        }
        ImGui::EndListBox();
    }
    if (!state.selection.empty()) {
        const std::size_t i = state.selection.front().fixture;
        attribute_controls(Editing{show, stage, now, state, i, stage.resolve(i, now)});
    } else {
        ImGui::TextDisabled("select fixtures (ctrl adds) or click one in the view");
    }
}

bool fixture_click(const Show& show, Stage& stage, Stage::Time now, FixturePanelState& state, const Ray& ray,
                   bool add) {
    if (state.aiming) {
        const auto hit = raycast(show.venue, ray);
        if (!hit) return false;
        if (state.aim_shape == AimShape::point) {
            aim_programmer(show, stage, fixtures_of(state.selection), hit->point, now);
        } else if (!state.aim_first) {
            state.aim_first = hit->point;  // the line's or the area's other end comes next
            return true;
        } else {
            const AimCommand aim{state.aim_shape, *state.aim_first, hit->point};
            const auto done = program(show, stage, state.selection, aim, now);
            state.programmer_message = done ? *done : done.error().message;
            state.aim_first.reset();
        }
        state.aiming = false;
        return true;
    }
    const std::optional<std::size_t> picked = pick_fixture(show.rig, ray);
    if (!picked) return false;
    toggle(state, *picked, add);
    return true;
}

}  // namespace previs::app
