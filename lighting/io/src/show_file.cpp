#include "previs/io/show_file.hpp"

#include <algorithm>
#include <cassert>
#include <cstdint>
#include <cstdlib>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "camera_fields.hpp"
#include "json_reader.hpp"
#include "look_fields.hpp"
#include "pool_fields.hpp"
#include "previs/core/aim.hpp"
#include "previs/core/dmx.hpp"
#include "previs/core/fixture_spot.hpp"
#include "previs/core/light_count.hpp"
#include "previs/core/rig_edit.hpp"
#include "previs/io/fixture_library.hpp"
#include "previs/io/fixture_type_file.hpp"
#include "previs/io/gobo_file.hpp"
#include "previs/io/mvr_file.hpp"
#include "previs/io/venue_file.hpp"

namespace previs::io {

std::filesystem::path default_gobo_dir() {
    if (const char* dir = std::getenv("PREVIS_DATA_DIR")) return std::filesystem::path(dir) / "gobos";
    return std::filesystem::path(PREVIS_DATA_DIR) / "gobos";
}

namespace {

// Loads a gobo image into show.gobos unless it is there already; its index either way.
// `where`, the JSON that named it, takes the blame for a missing or unreadable file.
Result<std::size_t> add_gobo(Show& show, const std::string& gobo, const std::filesystem::path& path,
                             const JsonNode& where) {
    if (auto found = show.find_gobo(gobo)) return *found;
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        return std::unexpected(where.error("unknown gobo " + in_quotes(gobo) + " (no file " + path_text(path) + ")"));
    auto image = load_gobo_image(path);
    if (!image) return std::unexpected(where.error(image.error().message));
    show.gobos.push_back({gobo, std::move(*image)});
    return show.gobos.size() - 1;
}

// ---------------------------------------------------------------------------------------------
// The rig section

Result<int> int_field(const JsonNode& node, const char* key, std::optional<int> fallback, int lo, int hi) {
    if (!node.has(key)) {
        if (fallback) return *fallback;
        return std::unexpected(node.error("missing field " + in_quotes(key)));
    }
    return node.child(key).as_int(lo, hi);
}

// The fixture type files, by the show's name for them, loaded in name order into rig.types.
struct TypeNames {
    std::map<std::string, std::size_t> index;
    std::vector<std::string> names;  // by index
    std::vector<std::string> files;  // by index, as the show names them

    std::string list() const {
        std::string out;
        for (const std::string& n : names) out += (out.empty() ? "" : ", ") + in_quotes(n);
        return out.empty() ? "none" : out;
    }
};

Result<TypeNames> read_fixture_types(const JsonNode& node, const std::filesystem::path& show_dir,
                                     const std::filesystem::path& gobo_dir, Rig& rig) {
    if (!node.value().is_object())
        return std::unexpected(node.error("expected an object, got " + describe(node.value())));
    TypeNames names;
    for (const auto& [key, _] : node.value().items()) {
        const JsonNode entry = node.child(key.c_str());
        if (auto name = check_name("a type name", key); !name) return std::unexpected(node.error(name.error().message));
        PREVIS_TRY(file, entry.as_string());
        const std::filesystem::path path = fixture_type_path(file, show_dir);
        std::error_code ec;
        if (file.empty() || !std::filesystem::exists(file_on_disk(path), ec))
            return std::unexpected(
                entry.error("unknown fixture type " + in_quotes(file) + " (no file " + path_text(path) + ")"));
        PREVIS_TRY(type, load_fixture_type(path, gobo_dir));
        names.index[key] = rig.types.size();
        names.names.push_back(key);
        names.files.push_back(file);
        rig.types.push_back(std::move(type));
    }
    return names;
}

Error lacks_wheel(const JsonNode& node, const std::string& wheel_name, const std::string& type_name) {
    return node.error("fixture type " + in_quotes(type_name) + " has no " + wheel_name);
}

// A wheel slot given by its name or its index (0 = open). `wheel` is null where the type lacks it.
Result<int> read_slot(const JsonNode& node, const Wheel* wheel, const std::string& wheel_name,
                      const std::string& type_name) {
    if (!wheel) return std::unexpected(lacks_wheel(node, wheel_name, type_name));
    return read_wheel_slot(node, *wheel, wheel_name);
}

// A wheel's fields (slot, rotation, spin...) are refused where the type lacks the wheel, rather than
// kept in a state that nothing shows and no saved look could write back.
Result<void> no_wheel_fields(const JsonNode& node, std::span<const char* const> keys, const Wheel* wheel,
                             const std::string& wheel_name, const std::string& type_name) {
    if (wheel) return {};
    for (const char* key : keys)
        if (node.has(key)) return std::unexpected(lacks_wheel(node.child(key), wheel_name, type_name));
    return {};
}

Result<ShutterMode> read_shutter(const JsonNode& node) {
    const nlohmann::json& v = node.value();
    for (const auto& [name, mode] : kShutterNames)
        if (v == name) return mode;
    return std::unexpected(node.error("expected \"open\", \"closed\" or \"strobe\", got " + describe(v)));
}

// The look: the fixture's home state with the given fields set, in FixtureState's units.
Result<FixtureState> read_look(const JsonNode& node, const Fixture& fixture, const FixtureType& type,
                               const std::string& type_name) {
    PREVIS_CHECK(node.expect_object({"pan",
                                     "tilt",
                                     "aim",
                                     "zoom",
                                     "dimmer",
                                     "color",
                                     "gobo1",
                                     "gobo1_rotation",
                                     "gobo1_spin_rpm",
                                     "gobo1_shake_hz",
                                     "gobo2",
                                     "gobo2_rotation",
                                     "gobo2_spin_rpm",
                                     "gobo2_shake_hz",
                                     "prism",
                                     "prism_rotation",
                                     "prism_spin_rpm",
                                     "iris",
                                     "focus",
                                     "frost",
                                     "shutter",
                                     "strobe_hz",
                                     "haze_output",
                                     "fan"}));
    const DmxMode* mode = type.find_mode(fixture.mode);
    assert(mode);  // validate_patch has checked it
    FixtureState s = home_state(type, *mode);

    const float half_pan = 0.5f * type.pan_range_deg, half_tilt = 0.5f * type.tilt_range_deg;
    PREVIS_TRY(pan, node.number("pan", s.pan_deg, Range::closed(-half_pan, half_pan)));
    PREVIS_TRY(tilt, node.number("tilt", s.tilt_deg, Range::closed(-half_tilt, half_tilt)));
    if (node.has("aim")) {
        if (node.has("pan") || node.has("tilt"))
            return std::unexpected(node.child("aim").error("give either \"aim\" or \"pan\" and \"tilt\", not both"));
        PREVIS_TRY(target, node.child("aim").as_vec3(kCoordinates));
        const auto aimed = aim_at(fixture, type, target, PanTilt{s.pan_deg, s.tilt_deg});
        if (!aimed)
            return std::unexpected(node.child("aim").error(describe(node.child("aim").value()) +
                                                           " is out of the fixture's pan and tilt range"));
        pan = aimed->pan_deg;
        tilt = aimed->tilt_deg;
    }
    s.pan_deg = pan;
    s.tilt_deg = tilt;
    PREVIS_TRY(zoom, node.number("zoom", s.zoom_deg, Range::closed(type.zoom_min_deg, type.zoom_max_deg)));
    PREVIS_TRY(dimmer, node.number("dimmer", s.dimmer, kLevels));
    PREVIS_TRY(iris, node.number("iris", s.iris, kLevels));
    PREVIS_TRY(focus, node.number("focus", s.focus, kLevels));
    PREVIS_TRY(frost, node.number("frost", s.frost, kLevels));
    s.zoom_deg = zoom;
    s.dimmer = dimmer;
    s.iris = iris;
    s.focus = focus;
    s.frost = frost;

    if (node.has("color")) {
        const JsonNode color = node.child("color");
        const Wheel* wheel = type.color_wheel ? &*type.color_wheel : nullptr;
        if (color.value().is_array()) {
            PREVIS_TRY(rgb, color.as_vec3(kLevels));
            s.color = rgb;
            s.color_slot = 0;
        } else if (color.value().is_object()) {
            // A wheel slot with CMY or CTO on top of it, as a saved look writes it.
            PREVIS_CHECK(color.expect_object({"wheel", "filter"}));
            for (const char* key : {"wheel", "filter"})
                if (!color.has(key)) return std::unexpected(color.error("missing field " + in_quotes(key)));
            PREVIS_TRY(slot, read_slot(color.child("wheel"), wheel, "colour wheel", type_name));
            PREVIS_TRY(filter, color.child("filter").as_vec3(kLevels));
            s.color_slot = slot;
            s.color = filter;
        } else {
            PREVIS_TRY(slot, read_slot(color, wheel, "colour wheel", type_name));
            s.color_slot = slot;
            s.color = wheel->slots[std::size_t(slot)].color;
        }
    }

    for (std::size_t w = 0; w < 2; ++w) {
        GoboState& g = s.gobos[w];
        const auto& keys = kGoboKeys[w];
        const Wheel* wheel = w < type.gobo_wheels.size() ? &type.gobo_wheels[w] : nullptr;
        PREVIS_CHECK(no_wheel_fields(node, keys, wheel, kGoboWheelNames[w], type_name));
        if (node.has(keys[0])) {
            PREVIS_TRY(slot, read_slot(node.child(keys[0]), wheel, kGoboWheelNames[w], type_name));
            g.slot = slot;
            g.shake_hz = 0.0f;
        }
        PREVIS_TRY(rotation, node.number(keys[1], g.rotation_deg, kAngles));
        PREVIS_TRY(spin, node.number(keys[2], g.spin_rpm, kSpins));
        PREVIS_TRY(shake, node.number(keys[3], g.shake_hz, kRates));
        g.rotation_deg = rotation;
        g.spin_rpm = spin;
        g.shake_hz = shake;
    }

    const Wheel* prism = type.prism_wheel ? &*type.prism_wheel : nullptr;
    PREVIS_CHECK(no_wheel_fields(node, kPrismKeys, prism, "prism wheel", type_name));
    if (node.has("prism")) {
        PREVIS_TRY(slot, read_slot(node.child("prism"), prism, "prism wheel", type_name));
        s.prism_slot = slot;
    }
    PREVIS_TRY(prism_rotation, node.number("prism_rotation", s.prism_rotation_deg, kAngles));
    PREVIS_TRY(prism_spin, node.number("prism_spin_rpm", s.prism_spin_rpm, kSpins));
    s.prism_rotation_deg = prism_rotation;
    s.prism_spin_rpm = prism_spin;

    if (node.has("strobe_hz")) {
        PREVIS_TRY(hz, node.number("strobe_hz", 0.0f, kRates));
        s.shutter = hz > 0.0f ? ShutterMode::strobe : ShutterMode::open;
        s.strobe_hz = hz;
    }
    if (node.has("shutter")) {
        PREVIS_TRY(shutter, read_shutter(node.child("shutter")));
        s.shutter = shutter;
    }

    // A hazer's output and fan, refused for a light as a wheel's fields are for a type without it.
    if (!(type.haze_percent > 0.0f))
        for (const char* key : kHazerKeys)
            if (node.has(key))
                return std::unexpected(
                    node.child(key).error("fixture type " + in_quotes(type_name) + " is not a hazer"));
    PREVIS_TRY(haze_output, node.number(kHazerKeys[0], s.haze_output, kLevels));
    PREVIS_TRY(fan, node.number(kHazerKeys[1], s.fan, kLevels));
    s.haze_output = haze_output;
    s.fan = fan;
    return s;
}

// The fixture's patch and place; its look is read once the whole patch is valid.
Result<Fixture> read_fixture(const JsonNode& node, const TypeNames& types, const Rig& rig) {
    PREVIS_CHECK(
        node.expect_object({"number", "name", "type", "mode", "universe", "address", "position", "mounting", "look"}));
    Fixture f;
    PREVIS_TRY(number, int_field(node, "number", std::nullopt, 1, kMaxFixtureNumber));
    PREVIS_TRY(name, node.non_empty_string("name", kMaxNameBytes));
    PREVIS_TRY(type_name, node.string("type", kMaxNameBytes));
    const auto type = types.index.find(type_name);
    if (type == types.index.end())
        return std::unexpected(node.child("type").error("unknown fixture type " + in_quotes(type_name) +
                                                        " (fixture_types: " + types.list() + ")"));
    f.number = number;
    f.name = name;
    f.type = type->second;
    f.mode = rig.types[f.type].modes.empty() ? "" : rig.types[f.type].modes.front().name;
    if (node.has("mode")) {
        PREVIS_TRY(mode, node.string("mode", kMaxNameBytes));
        f.mode = mode;
    }
    PREVIS_TRY(universe, int_field(node, "universe", 1, 1, kMaxUniverse));
    PREVIS_TRY(address, int_field(node, "address", std::nullopt, 1, kSlotsPerUniverse));
    PREVIS_TRY(position, node.vec3("position", f.position, kCoordinates));
    PREVIS_TRY(mounting, node.vec3("mounting", f.mounting_deg, kAngles));
    f.universe = universe;
    f.address = address;
    f.position = position;
    f.mounting_deg = mounting;
    return f;
}

// The haze in the venue before any hazer (docs/show-format.md, "Atmosphere").
Result<Atmosphere> read_atmosphere(const JsonNode& node) {
    PREVIS_CHECK(node.expect_object({"haze", "anisotropy", "scattering_albedo"}));
    Atmosphere air;
    PREVIS_TRY(haze, node.number("haze", air.haze_percent, Range::closed(0, kMaxHazePercent)));
    PREVIS_TRY(g, node.number("anisotropy", air.anisotropy, Range::closed(-kMaxAnisotropy, kMaxAnisotropy)));
    PREVIS_TRY(albedo, node.number("scattering_albedo", air.scattering_albedo, Range::closed(kMinScatteringAlbedo, 1)));
    air.haze_percent = haze;
    air.anisotropy = g;
    air.scattering_albedo = albedo;
    return air;
}

// What Art-Net and sACN drive (docs/show-format.md, "dmx_input").
Result<DmxInput> read_dmx_input(const JsonNode& node) {
    PREVIS_CHECK(node.expect_object({"artnet", "sacn"}));
    DmxInput input;
    if (node.has("artnet")) {
        const JsonNode routes = node.child("artnet");
        PREVIS_CHECK(routes.expect_array());
        for (std::size_t i = 0; i < routes.value().size(); ++i) {
            const JsonNode entry = routes.element(i);
            PREVIS_CHECK(entry.expect_object({"net", "sub_net", "universe", "previs_universe"}));
            PREVIS_TRY(net, int_field(entry, "net", 0, 0, 127));
            PREVIS_TRY(sub_net, int_field(entry, "sub_net", 0, 0, 15));
            PREVIS_TRY(universe, int_field(entry, "universe", std::nullopt, 0, 15));
            PREVIS_TRY(previs_universe, int_field(entry, "previs_universe", std::nullopt, 1, kMaxInputUniverse));
            input.artnet.push_back({net, sub_net, universe, previs_universe});
        }
    }
    if (node.has("sacn")) {
        const JsonNode universes = node.child("sacn");
        PREVIS_CHECK(universes.expect_array());
        for (std::size_t i = 0; i < universes.value().size(); ++i) {
            PREVIS_TRY(u, universes.element(i).as_int(1, kMaxInputUniverse));
            if (std::find(input.sacn.begin(), input.sacn.end(), u) != input.sacn.end())
                return std::unexpected(universes.element(i).error("universe " + std::to_string(u) + " given twice"));
            input.sacn.push_back(u);
        }
    }
    return input;
}

// The show's own cameras ("save camera"), after the venue's: one name is one camera across both
// (--camera and the stills choose by name), so a saved camera of a venue camera's name is refused.
Result<void> read_saved_cameras(const JsonNode& node, Show& show) {
    PREVIS_TRY(cameras, read_cameras(node));
    for (std::size_t i = 0; i < cameras.size(); ++i)
        if (show.find_camera(cameras[i].name))
            return std::unexpected(node.element(i).child("name").error(
                in_quotes(cameras[i].name) + " is a camera of the venue file " + in_quotes(show.venue_file) +
                " too; a saved camera needs a name of its own"));
    show.saved_cameras = std::move(cameras);
    return {};
}

// Reads "rig" into show.rig and show.fixture_states, and loads every gobo its types' wheels name.
Result<void> read_rig(const JsonNode& node, const std::filesystem::path& show_dir,
                      const std::filesystem::path& gobo_dir, Show& show) {
    PREVIS_CHECK(node.expect_object({"fixture_types", "fixtures"}));
    for (const char* key : {"fixture_types", "fixtures"})
        if (!node.has(key)) return std::unexpected(node.error("missing field " + in_quotes(key)));
    Rig rig;
    PREVIS_TRY(types, read_fixture_types(node.child("fixture_types"), show_dir, gobo_dir, rig));

    const JsonNode fixtures = node.child("fixtures");
    PREVIS_CHECK(fixtures.expect_array());
    // Each fixture makes at least one light: too many are refused before one is read.
    if (auto lights = check_light_count(fixtures.value().size()); !lights)
        return std::unexpected(fixtures.error(lights.error().message));
    std::unordered_map<std::string, std::size_t> by_name;  // name -> the first entry that has it
    for (std::size_t i = 0; i < fixtures.value().size(); ++i) {
        const JsonNode entry = fixtures.element(i);
        PREVIS_TRY(fixture, read_fixture(entry, types, rig));
        if (const auto [first, added] = by_name.try_emplace(fixture.name, i); !added)
            return std::unexpected(entry.child("name").error("name " + in_quotes(fixture.name) +
                                                             " is already used by rig.fixtures[" +
                                                             std::to_string(first->second) + "]"));
        rig.fixtures.push_back(std::move(fixture));
    }
    if (auto patch = validate_patch(rig); !patch) return std::unexpected(fixtures.error(patch.error().message));
    // Now that the types are known: a fixture of several cells is that many lights.
    if (auto lights = check_light_count(light_count(rig)); !lights)
        return std::unexpected(fixtures.error(lights.error().message));

    std::vector<FixtureState> states;
    for (std::size_t i = 0; i < rig.fixtures.size(); ++i) {
        const Fixture& f = rig.fixtures[i];
        const JsonNode entry = fixtures.element(i);
        if (entry.has("look")) {
            PREVIS_TRY(look, read_look(entry.child("look"), f, rig.types[f.type], types.names[f.type]));
            states.push_back(look);
        } else {
            states.push_back(home_state(rig.types[f.type], *rig.types[f.type].find_mode(f.mode)));
        }
    }

    // Every image a wheel can show, and "open" for the open slots, once each. (On failure the
    // whole show is dropped, so gobos added so far do no harm.)
    if (!rig.types.empty()) PREVIS_CHECK(add_gobo(show, "open", gobo_dir / "open.png", node));
    for (std::size_t t = 0; t < rig.types.size(); ++t) {
        const JsonNode where = node.child("fixture_types").child(types.names[t].c_str());
        for (const Wheel& wheel : rig.types[t].gobo_wheels)
            for (const WheelSlot& slot : wheel.slots)
                if (const Gobo* own = rig.types[t].find_gobo_image(slot.gobo)) {
                    if (!show.find_gobo(own->name)) show.gobos.push_back(*own);
                } else if (!slot.gobo.empty()) {
                    PREVIS_CHECK(add_gobo(show, slot.gobo, gobo_file(slot.gobo, gobo_dir), where));
                }
    }
    show.rig = std::move(rig);
    show.fixture_states = std::move(states);
    for (std::size_t t = 0; t < types.names.size(); ++t) show.type_refs.push_back({types.names[t], types.files[t]});
    return {};
}

}  // namespace

Result<Show> load_show(const std::filesystem::path& file, const std::filesystem::path& gobo_dir) {
    if (is_mvr_file(file)) return load_mvr_show(file, gobo_dir);
    PREVIS_TRY(json, parse_json_file(file));
    const JsonNode root(json, file.string(), "");
    // "spots" is known only to say where they went (docs/show-format.md, "From spots to fixtures").
    PREVIS_CHECK(root.expect_object({"venue", "exposure_ev100", "house_lux", "atmosphere", "spots", "rig", "cues",
                                     "dmx_input", "groups", "presets", "cameras"}));
    if (root.has("spots"))
        return std::unexpected(root.child("spots").error(
            "plain spots are gone: hang each as a fixture of type \"fixed_profile\" in rig.fixtures "
            "(see docs/show-format.md, \"From spots to fixtures\")"));
    Show show;
    PREVIS_TRY(venue_name, root.string("venue"));
    PREVIS_TRY(venue, load_venue(file.parent_path() / venue_name));
    show.venue = std::move(venue);
    show.venue_file = venue_name;
    PREVIS_TRY(ev, root.number("exposure_ev100", show.exposure_ev100, Range::closed(-10, 30)));
    PREVIS_TRY(house, root.number("house_lux", show.house_lux, Range::closed(0, 1e5f)));
    show.exposure_ev100 = ev;
    show.house_lux = house;
    if (root.has("atmosphere")) {
        PREVIS_TRY(air, read_atmosphere(root.child("atmosphere")));
        show.atmosphere = air;
    }

    if (root.has("rig")) PREVIS_CHECK(read_rig(root.child("rig"), file.parent_path(), gobo_dir, show));
    // Only the name: the cue file is read against the rig (io::load_cues), and need not exist
    // until the first save.
    if (root.has("cues")) {
        PREVIS_TRY(cues, root.non_empty_string("cues"));
        show.cues = file.parent_path() / cues;
    }
    if (root.has("dmx_input")) {
        PREVIS_TRY(dmx_input, read_dmx_input(root.child("dmx_input")));
        show.dmx_input = std::move(dmx_input);
    }
    if (root.has("groups")) {
        PREVIS_TRY(groups, read_groups(root.child("groups"), show.rig));
        show.groups = std::move(groups);
    }
    if (root.has("presets")) {
        PREVIS_TRY(presets, read_presets(root.child("presets"), show.rig, show.type_refs));
        show.presets = std::move(presets);
    }
    if (root.has("cameras")) PREVIS_CHECK(read_saved_cameras(root.child("cameras"), show));
    return show;
}

}  // namespace previs::io

namespace previs::io {

Result<void> add_gobo_library(Show& show, const std::filesystem::path& gobo_dir) {
    std::vector<std::filesystem::path> files;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(gobo_dir, ec))
        if (entry.path().extension() == ".png") files.push_back(entry.path());
    if (ec) return fail(gobo_dir.string() + ": cannot list gobos: " + ec.message());
    std::sort(files.begin(), files.end());
    std::vector<Gobo> added;
    for (const auto& file : files) {
        const std::string name = file.stem().string();
        if (std::any_of(show.gobos.begin(), show.gobos.end(), [&](const Gobo& g) { return g.name == name; })) continue;
        PREVIS_TRY(image, load_gobo_image(file));
        added.push_back({name, std::move(image)});
    }
    for (Gobo& g : added) show.gobos.push_back(std::move(g));
    return {};
}

}  // namespace previs::io
