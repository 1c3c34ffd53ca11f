// Writes show files (docs/show-format.md) so that load_show gives back the same show: every
// fixture's look as the physical values of its FixtureState, nothing left to the home state.
#include <algorithm>
#include <cassert>
#include <string>
#include <vector>

#include "camera_fields.hpp"
#include "json_writer.hpp"
#include "look_fields.hpp"
#include "pool_fields.hpp"
#include "previs/io/atomic_file.hpp"
#include "previs/io/fixture_library.hpp"
#include "previs/io/show_file.hpp"

namespace previs::io {

namespace {

// A slot by its name where reading the name gives this slot back (the first of that name),
// else by its index.
Ordered slot_json(const Wheel& wheel, int slot) {
    assert(slot >= 0 && std::size_t(slot) < wheel.slots.size());
    const std::string& name = wheel.slots[std::size_t(slot)].name;
    const auto first =
        std::find_if(wheel.slots.begin(), wheel.slots.end(), [&](const WheelSlot& s) { return s.name == name; });
    if (!name.empty() && first - wheel.slots.begin() == slot) return name;
    return slot;
}

// [r, g, b] without a wheel slot; the slot alone where its colour is all there is; else the slot
// with the filter that CMY or CTO make of it.
Ordered color_json(const FixtureState& s, const FixtureType& type) {
    if (s.color_slot == 0 || !type.color_wheel) return vec3_json(s.color);
    const Wheel& wheel = *type.color_wheel;
    if (wheel.slots[std::size_t(s.color_slot)].color == s.color) return slot_json(wheel, s.color_slot);
    return Ordered{{"wheel", slot_json(wheel, s.color_slot)}, {"filter", vec3_json(s.color)}};
}

// Every field the reader takes for this type: the wheels' only where the type has them and a
// hazer's output and fan only for a hazer (it refuses them elsewhere), a shake only when shaking
// and the shutter only where strobe_hz does not imply it.
Ordered look_json(const FixtureState& s, const FixtureType& type) {
    Ordered look{{"pan", number(s.pan_deg)},
                 {"tilt", number(s.tilt_deg)},
                 {"zoom", number(s.zoom_deg)},
                 {"dimmer", number(s.dimmer)},
                 {"color", color_json(s, type)}};
    for (std::size_t w = 0; w < type.gobo_wheels.size() && w < kGoboKeys.size(); ++w) {
        const GoboState& g = s.gobos[w];
        const auto& keys = kGoboKeys[w];
        look[keys[0]] = slot_json(type.gobo_wheels[w], g.slot);
        look[keys[1]] = number(g.rotation_deg);
        look[keys[2]] = number(g.spin_rpm);
        if (g.shake_hz != 0.0f) look[keys[3]] = number(g.shake_hz);
    }
    if (type.prism_wheel) {
        look[kPrismKeys[0]] = slot_json(*type.prism_wheel, s.prism_slot);
        look[kPrismKeys[1]] = number(s.prism_rotation_deg);
        look[kPrismKeys[2]] = number(s.prism_spin_rpm);
    }
    look["iris"] = number(s.iris);
    look["focus"] = number(s.focus);
    look["frost"] = number(s.frost);
    if (s.shutter != (s.strobe_hz > 0.0f ? ShutterMode::strobe : ShutterMode::open))
        for (const auto& [name, mode] : kShutterNames)
            if (mode == s.shutter) look["shutter"] = name;
    look["strobe_hz"] = number(s.strobe_hz);
    if (type.haze_percent > 0.0f) {
        look[kHazerKeys[0]] = number(s.haze_output);
        look[kHazerKeys[1]] = number(s.fan);
    }
    return look;
}

// One line for the patch and place, one for the look.
std::string fixture_json(const Fixture& f, const FixtureState& state, const Rig& rig,
                         const std::vector<TypeRef>& type_refs) {
    const Ordered patch{{"number", f.number},
                        {"name", f.name},
                        {"type", type_refs[f.type].name},
                        {"mode", f.mode},
                        {"universe", f.universe},
                        {"address", f.address},
                        {"position", vec3_json(f.position)},
                        {"mounting", vec3_json(f.mounting_deg)}};
    std::string text = compact(patch);
    text.pop_back();  // the closing brace: the look follows
    return text + ",\n       \"look\": " + compact(look_json(state, rig.types[f.type])) + "}";
}

}  // namespace

std::string show_to_json(const Show& show, const std::filesystem::path& file) {
    assert(show.type_refs.size() == show.rig.types.size());
    assert(show.fixture_states.size() == show.rig.fixtures.size());
    std::string out = "{\n";
    // An absolute venue or type file is named from the show's folder, so that the show can be
    // taken elsewhere with what it names (portable_type_name).
    const std::filesystem::path venue(show.venue_file);
    out += "  \"venue\": " +
           compact(venue.is_absolute() ? relative_to(venue, file.parent_path()).generic_string() : show.venue_file) +
           ",\n";
    out += "  \"exposure_ev100\": " + compact(number(show.exposure_ev100)) + ",\n";
    out += "  \"house_lux\": " + compact(number(show.house_lux)) + ",\n";
    const Ordered atmosphere{{"haze", number(show.atmosphere.haze_percent)},
                             {"anisotropy", number(show.atmosphere.anisotropy)},
                             {"scattering_albedo", number(show.atmosphere.scattering_albedo)}};
    out += "  \"atmosphere\": " + compact(atmosphere) + ",\n";
    if (!show.cues.empty())
        out += "  \"cues\": " + compact(relative_to(show.cues, file.parent_path()).generic_string()) + ",\n";
    if (show.dmx_input != DmxInput{}) {
        Ordered artnet = Ordered::array();
        for (const ArtNetRoute& r : show.dmx_input.artnet)
            artnet.push_back(Ordered{{"net", r.net},
                                     {"sub_net", r.sub_net},
                                     {"universe", r.universe},
                                     {"previs_universe", r.previs_universe}});
        Ordered input = Ordered::object();
        if (!show.dmx_input.artnet.empty()) input["artnet"] = artnet;
        if (!show.dmx_input.sacn.empty()) input["sacn"] = show.dmx_input.sacn;
        out += "  \"dmx_input\": " + compact(input) + ",\n";
    }
    // Types in name order, as load_show keeps them.
    std::vector<TypeRef> types = show.type_refs;
    std::sort(types.begin(), types.end(), [](const TypeRef& a, const TypeRef& b) { return a.name < b.name; });
    Ordered type_files = Ordered::object();
    for (const TypeRef& t : types) type_files[t.name] = portable_type_name(t.file, file.parent_path());
    out += "  \"rig\": {\n    \"fixture_types\": " + compact(type_files) + ",\n    \"fixtures\": [";
    for (std::size_t i = 0; i < show.rig.fixtures.size(); ++i)
        out += std::string(i ? "," : "") + "\n      " +
               fixture_json(show.rig.fixtures[i], show.fixture_states[i], show.rig, show.type_refs);
    out += show.rig.fixtures.empty() ? "]\n  }" : "\n    ]\n  }";
    out += groups_json(show.groups, show.rig) + presets_json(show.presets, show.rig, show.type_refs);
    // The saved cameras, one a line, as a venue file lists its cameras; none: no field.
    if (!show.saved_cameras.empty()) {
        out += ",\n  \"cameras\": [";
        for (std::size_t i = 0; i < show.saved_cameras.size(); ++i)
            out += std::string(i ? "," : "") + "\n    " + compact(camera_json(show.saved_cameras[i]));
        out += "\n  ]";
    }
    return out + "\n}\n";
}

Result<void> save_show(const std::filesystem::path& file, const Show& show) {
    return write_file_atomic(file, show_to_json(show, file));
}

Result<void> autosave_show(const std::filesystem::path& file, const Show& show) {
    return save_show(autosave_path(file), show);
}

}  // namespace previs::io
