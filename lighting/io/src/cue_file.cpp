// Reads and writes cue files (docs/cue-format.md): every value checked against the rig's fixture
// types on the way in, written back in the same format so that load -> save -> load is exact.
#include "previs/io/cue_file.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <charconv>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "attribute_values.hpp"
#include "cue_effects.hpp"
#include "cue_seconds.hpp"
#include "json_reader.hpp"
#include "json_writer.hpp"
#include "previs/io/atomic_file.hpp"
#include "previs/core/preset.hpp"

namespace previs::io {

namespace {

constexpr std::array<std::string_view, 4> kGroupNames{"position", "color", "beam", "intensity"};

// The attributes a fixture's entry may give: every parameter but Cells, which its cells' entries
// ("101.3") give.
std::string param_list() {
    std::string out;
    for (std::size_t i = 0; i < kParamCount; ++i)
        if (static_cast<Param>(i) != Param::Cells) out += (out.empty() ? "" : ", ") + std::string(param_name(Param(i)));
    return out;
}

// ---------------------------------------------------------------------------------------------
// Reading

// The fixture (or, in a show's preset, the fixture type) values are for, as messages name it.
struct Target {
    std::string owner;  // "fixture 101"
    const FixtureType& type;

    Error lacks(const JsonNode& node, std::string_view what) const {
        return node.error(owner + " has no " + std::string(what));
    }
    Error not_a_hazer(const JsonNode& node) const { return node.error(owner + " is not a hazer"); }
};
std::string fixture_owner(const Fixture& f) { return "fixture " + std::to_string(f.number); }

// A wheel as messages name it.
std::string_view wheel_name(TypeWheel w) {
    switch (w) {
        case TypeWheel::color: return "colour wheel";
        case TypeWheel::gobo1: return "first gobo wheel";
        case TypeWheel::gobo2: return "second gobo wheel";
        case TypeWheel::prism: return "prism wheel";
        case TypeWheel::none: break;  // every param with a slot or a rotation has a wheel
    }
    return "";
}

// A wheel slot by its index (0 = open) or its name. `wheel` is null where the type lacks it.
Result<int> read_slot(const JsonNode& node, const Wheel* wheel, std::string_view wheel_name, const Target& target) {
    if (!wheel) return std::unexpected(target.lacks(node, wheel_name));
    return read_wheel_slot(node, *wheel, wheel_name);
}

// An indexed angle with an optional spin: 45, or {"rotation": 45, "spin": 10}.
Result<std::pair<float, float>> read_rotation(const JsonNode& node) {
    if (node.value().is_number()) {
        PREVIS_TRY(rotation, node.as_number(kAngles));
        return std::pair{rotation, 0.0f};
    }
    if (!node.value().is_object())
        return std::unexpected(
            node.error("expected degrees or {\"rotation\": degrees, \"spin\": rpm}, got " + describe(node.value())));
    PREVIS_CHECK(node.expect_object({"rotation", "spin"}));
    PREVIS_TRY(rotation, node.number("rotation", 0.0f, kAngles));
    PREVIS_TRY(spin, node.number("spin", 0.0f, kSpins));
    return std::pair{rotation, spin};
}

Result<void> read_color(const JsonNode& node, const ParamTraits& t, const Target& target, FixtureState& s) {
    const nlohmann::json& v = node.value();
    if (v.is_array()) {
        PREVIS_TRY(rgb, node.as_vec3(kLevels));
        t.rgb(s) = rgb;
        t.slot(s) = 0;
        return {};
    }
    if (!v.is_object())
        return std::unexpected(node.error("expected [r, g, b] or {\"wheel\": slot}, got " + describe(v)));
    PREVIS_CHECK(node.expect_object({"wheel", "filter"}));
    if (!node.has("wheel")) return std::unexpected(node.error("missing field \"wheel\""));
    const Wheel* wheel = type_wheel(target.type, t.wheel);
    PREVIS_TRY(slot, read_slot(node.child("wheel"), wheel, wheel_name(t.wheel), target));
    t.slot(s) = slot;
    t.rgb(s) = wheel->slots[std::size_t(slot)].color;
    if (node.has("filter")) {
        PREVIS_TRY(filter, node.child("filter").as_vec3(kLevels));
        t.rgb(s) = filter;
    }
    return {};
}

// A slot; where the param has a shake rate, also {"slot": slot, "shake": Hz}.
Result<void> read_slot_param(const JsonNode& node, const ParamTraits& t, const Target& target, FixtureState& s) {
    const Wheel* wheel = type_wheel(target.type, t.wheel);
    if (!t.rate || !node.value().is_object()) {
        PREVIS_TRY(slot, read_slot(node, wheel, wheel_name(t.wheel), target));
        t.slot(s) = slot;
        if (t.rate) t.rate(s) = 0.0f;
        return {};
    }
    PREVIS_CHECK(node.expect_object({"slot", "shake"}));
    if (!node.has("slot")) return std::unexpected(node.error("missing field \"slot\""));
    PREVIS_TRY(slot, read_slot(node.child("slot"), wheel, wheel_name(t.wheel), target));
    float shake = 0.0f;
    if (node.has("shake")) {
        PREVIS_TRY(hz, node.child("shake").as_number(kRates));
        shake = hz;
    }
    t.slot(s) = slot;
    t.rate(s) = shake;
    return {};
}

Result<void> read_shutter(const JsonNode& node, const ParamTraits& t, FixtureState& s) {
    const nlohmann::json& v = node.value();
    if (v == "open" || v == "closed") {
        t.mode(s) = v == "open" ? ShutterMode::open : ShutterMode::closed;
        t.rate(s) = 0.0f;
        return {};
    }
    if (!v.is_object())
        return std::unexpected(node.error("expected \"open\", \"closed\" or {\"strobe\": Hz}, got " + describe(v)));
    PREVIS_CHECK(node.expect_object({"strobe"}));
    if (!node.has("strobe")) return std::unexpected(node.error("missing field \"strobe\""));
    const JsonNode strobe = node.child("strobe");
    PREVIS_TRY(hz, strobe.as_number(Range::above(0, 100)));
    t.mode(s) = ShutterMode::strobe;
    t.rate(s) = hz;
    return {};
}

// One attribute's value into `s`, in FixtureState's units, within the fixture type's ranges.
Result<void> read_param(Param p, const JsonNode& node, const Target& target, FixtureState& s) {
    const ParamTraits& t = param_traits(p);
    switch (t.blend) {
        case Blend::degrees:
        case Blend::level: {
            if (t.hazer_only && !(target.type.haze_percent > 0.0f)) return std::unexpected(target.not_a_hazer(node));
            const glm::vec2 range = t.range(target.type);
            PREVIS_TRY(value, node.as_number(Range::closed(range.x, range.y)));
            t.value(s) = value;
            return {};
        }
        case Blend::rgb: return read_color(node, t, target, s);
        case Blend::slot: return read_slot_param(node, t, target, s);
        case Blend::rotation: {
            if (!type_wheel(target.type, t.wheel)) return std::unexpected(target.lacks(node, wheel_name(t.wheel)));
            PREVIS_TRY(rotation, read_rotation(node));
            t.value(s) = rotation.first;
            t.rate(s) = rotation.second;
            return {};
        }
        case Blend::shutter: return read_shutter(node, t, s);
        case Blend::cells: break;  // read_cue_fixtures refuses it: cells have entries of their own
    }
    return {};
}

// A fixture's "presets": {"position": 3, ...}, each a preset of the show.
Result<PresetRefs> read_preset_refs(const JsonNode& node, std::span<const Preset> presets) {
    if (!node.value().is_object())
        return std::unexpected(
            node.error("expected an object of features and preset numbers, got " + describe(node.value())));
    PresetRefs refs;
    for (const auto& [key, _] : node.value().items()) {
        const JsonNode ref = node.child(key.c_str());
        const auto feature = parse_feature(key);
        if (!feature)
            return std::unexpected(
                ref.error("unknown feature; expected one of intensity, position, color, beam, focus"));
        PREVIS_TRY(number, ref.as_int(1, kMaxPresetNumber));
        if (!find_preset(presets, *feature, number))
            return std::unexpected(ref.error("no " + preset_text(*feature, number) + " in the show"));
        refs[*feature] = number;
    }
    return refs;
}

Result<CueFixture> read_cue_fixture(const JsonNode& node, std::size_t index, const Rig& rig,
                                    std::span<const Preset> presets) {
    if (!node.value().is_object())
        return std::unexpected(node.error("expected an object, got " + describe(node.value())));
    const Fixture& fixture = rig.fixtures[index];
    const Target target{fixture_owner(fixture), rig.types[fixture.type]};
    CueFixture entry;
    entry.fixture = index;
    if (node.has("presets")) {
        PREVIS_TRY(refs, read_preset_refs(node.child("presets"), presets));
        entry.presets = refs;
    }
    for (const auto& [key, _] : node.value().items()) {
        if (key == "presets") continue;
        const JsonNode value = node.child(key.c_str());
        const auto param = parse_param(key);
        if (!param || *param == Param::Cells)
            return std::unexpected(value.error("unknown attribute; expected one of " + param_list() + " or presets"));
        if (const auto feature = feature_of(*param); feature && entry.presets[*feature])
            return std::unexpected(value.error("given with " + preset_text(*feature, *entry.presets[*feature]) +
                                               " (a feature comes from a preset or from values)"));
        PREVIS_CHECK(read_param(*param, value, target, entry.values));
        entry.params |= param_bit(*param);
    }
    resolve_presets(entry, rig, presets);
    return entry;
}

// Keys are fixture numbers as written ("101"): a leading zero or sign would let two keys name one
// fixture.
std::optional<int> fixture_number(std::string_view key) {
    if (key.empty() || key.size() > 9 || key[0] == '0') return std::nullopt;
    int number = 0;
    const auto [end, ec] = std::from_chars(key.data(), key.data() + key.size(), number);
    if (ec != std::errc() || end != key.data() + key.size()) return std::nullopt;
    return number;
}

// A key "101" names the fixture, "101.3" its third cell (from 1).
struct FixtureKey {
    int number = 0;
    std::optional<int> cell;
};
std::optional<FixtureKey> fixture_key(const std::string& key) {
    const std::size_t dot = key.find('.');
    const auto number = fixture_number(std::string_view(key).substr(0, dot));
    if (!number) return std::nullopt;
    if (dot == std::string::npos) return FixtureKey{*number, std::nullopt};
    const auto cell = fixture_number(std::string_view(key).substr(dot + 1));
    if (!cell) return std::nullopt;
    return FixtureKey{*number, *cell};
}

// A cell's entry, {"Dimmer": level, "Color": [r, g, b]}, into cell `k` (from 0) of `entry`. The
// cells it does not name take `carried` (what the list's last cue naming a cell of the fixture
// gave them, in tracking) or stay dark.
Result<void> read_cue_cell(const JsonNode& node, const Target& target, int cell, const std::vector<CellState>& carried,
                           CueFixture& entry) {
    const std::size_t cells = target.type.cells.size();
    if (cells == 0) return std::unexpected(target.lacks(node, "cells"));
    if (cell < 1 || std::size_t(cell) > cells)
        return std::unexpected(node.error(target.owner + " has no cell " + std::to_string(cell) + " (cells 1-" +
                                          std::to_string(cells) + ")"));
    if (!node.value().is_object())
        return std::unexpected(node.error("expected an object, got " + describe(node.value())));
    PREVIS_CHECK(node.expect_object({"Dimmer", "Color"}));
    if (!entry.params.test(std::size_t(Param::Cells))) {
        entry.values.cells = carried.size() == cells ? carried : std::vector<CellState>(cells, CellState{0.0f});
        entry.params |= param_bit(Param::Cells);
    }
    CellState& state = entry.values.cells[std::size_t(cell - 1)];
    if (node.has("Dimmer")) {
        PREVIS_TRY(dimmer, node.child("Dimmer").as_number(kLevels));
        state.dimmer = dimmer;
    }
    if (node.has("Color")) {
        PREVIS_TRY(color, node.child("Color").as_vec3(kLevels));
        state.color = color;
    }
    return {};
}

// What the list's cues so far gave each fixture's cells (tracking carries them on).
using TrackedCells = std::map<std::size_t, std::vector<CellState>>;

Result<std::vector<CueFixture>> read_cue_fixtures(const JsonNode& node, const Rig& rig, std::span<const Preset> presets,
                                                  TrackedCells& tracked) {
    if (!node.value().is_object())
        return std::unexpected(node.error("expected an object of fixture numbers, got " + describe(node.value())));
    std::map<std::size_t, CueFixture> by_fixture;  // rig order; a fixture's and its cells' entries in one
    for (const auto& [key, _] : node.value().items()) {
        const JsonNode entry = node.child(key.c_str());
        const auto named = fixture_key(key);
        if (!named) return std::unexpected(entry.error(in_quotes(key) + " is not a fixture number"));
        const auto found = std::find_if(rig.fixtures.begin(), rig.fixtures.end(),
                                        [&](const Fixture& f) { return f.number == named->number; });
        if (found == rig.fixtures.end())
            return std::unexpected(entry.error("no fixture " + std::to_string(named->number) + " in the rig"));
        const auto index = std::size_t(found - rig.fixtures.begin());
        CueFixture& merged = by_fixture[index];
        merged.fixture = index;
        if (named->cell) {
            const Target target{fixture_owner(*found), rig.types[found->type]};
            PREVIS_CHECK(read_cue_cell(entry, target, *named->cell, tracked[index], merged));
            continue;
        }
        PREVIS_TRY(fixture, read_cue_fixture(entry, index, rig, presets));
        merged.params |= fixture.params;
        merged.presets = fixture.presets;
        for (std::size_t p = 0; p < kParamCount; ++p)
            if (fixture.params.test(p)) copy_param(Param(p), fixture.values, merged.values);
    }
    std::vector<CueFixture> fixtures;
    for (auto& [index, entry] : by_fixture) {
        if (entry.params.test(std::size_t(Param::Cells))) tracked[index] = entry.values.cells;
        fixtures.push_back(std::move(entry));
    }
    return fixtures;
}

Result<CueNumber> read_cue_number(const JsonNode& node) {
    const nlohmann::json& v = node.value();
    std::optional<CueNumber> number;
    // A JSON number is taken as written: nlohmann prints the shortest text that reads back the same.
    if (v.is_string()) number = CueNumber::parse(v.get<std::string>());
    else if (v.is_number()) number = CueNumber::parse(v.dump());
    if (!number)
        return std::unexpected(
            node.error(describe(v) + " is not a cue number (such as 1, 1.5 or 12.125: at most three decimals)"));
    return *number;
}

Result<Timing> read_timing(const JsonNode& node, Timing fallback) {
    Timing t = fallback;
    if (node.has("fade")) {
        PREVIS_TRY(fade, seconds(node.child("fade")));
        t.fade_s = fade;
    }
    if (node.has("delay")) {
        PREVIS_TRY(delay, seconds(node.child("delay")));
        t.delay_s = delay;
    }
    return t;
}

Result<Cue> read_cue(const JsonNode& node, const Rig& rig, std::span<const Preset> presets, TrackedCells& tracked) {
    PREVIS_CHECK(node.expect_object(
        {"number", "label", "fade", "delay", "follow", "times", "fixtures", "effects", "stop_effects"}));
    Cue cue;
    if (!node.has("number")) return std::unexpected(node.error("missing field \"number\""));
    PREVIS_TRY(number, read_cue_number(node.child("number")));
    cue.number = number;
    if (node.has("label")) {
        PREVIS_TRY(label, node.string("label", kMaxNameBytes));
        cue.label = label;
    }
    PREVIS_TRY(timing, read_timing(node, cue.timing));
    cue.timing = timing;
    if (node.has("follow")) {
        PREVIS_TRY(follow, seconds(node.child("follow")));
        cue.follow_s = follow;
    }
    if (node.has("times")) {
        const JsonNode times = node.child("times");
        if (!times.value().is_object())
            return std::unexpected(times.error("expected an object, got " + describe(times.value())));
        for (const auto& [key, _] : times.value().items()) {
            const JsonNode group = times.child(key.c_str());
            const auto known = std::find(kGroupNames.begin(), kGroupNames.end(), key);
            if (known == kGroupNames.end())
                return std::unexpected(group.error("unknown group; expected one of position, color, beam, intensity"));
            PREVIS_CHECK(group.expect_object({"fade", "delay"}));
            // A group time gives what differs; the rest is the cue's.
            PREVIS_TRY(group_timing, read_timing(group, cue.timing));
            cue.group_timing[std::size_t(known - kGroupNames.begin())] = group_timing;
        }
    }
    if (node.has("fixtures")) {
        PREVIS_TRY(fixtures, read_cue_fixtures(node.child("fixtures"), rig, presets, tracked));
        cue.fixtures = std::move(fixtures);
    }
    PREVIS_CHECK(read_cue_effects(node, rig, presets, cue));
    return cue;
}

// ---------------------------------------------------------------------------------------------
// Writing

Ordered rotation_json(float rotation_deg, float spin_rpm) {
    if (spin_rpm == 0.0f) return number(rotation_deg);
    return Ordered{{"rotation", number(rotation_deg)}, {"spin", number(spin_rpm)}};
}

Ordered param_json(Param p, const FixtureState& s, const FixtureType& type) {
    const ParamTraits& t = param_traits(p);
    switch (t.blend) {
        case Blend::degrees:
        case Blend::level: return number(t.value(s));
        case Blend::rgb: {
            const int slot = t.slot(s);
            if (slot == 0) return vec3_json(t.rgb(s));
            Ordered color{{"wheel", slot}};
            // The slot's own colour is implied; CMY or CTO on top of it is written out.
            const Wheel* wheel = type_wheel(type, t.wheel);
            const bool plain =
                wheel && std::size_t(slot) < wheel->slots.size() && wheel->slots[std::size_t(slot)].color == t.rgb(s);
            if (!plain) color["filter"] = vec3_json(t.rgb(s));
            return color;
        }
        case Blend::slot:
            if (!t.rate || t.rate(s) == 0.0f) return t.slot(s);
            return Ordered{{"slot", t.slot(s)}, {"shake", number(t.rate(s))}};
        case Blend::rotation: return rotation_json(t.value(s), t.rate(s));
        case Blend::shutter:
            switch (t.mode(s)) {
                case ShutterMode::open: return "open";
                case ShutterMode::closed: return "closed";
                case ShutterMode::strobe: return Ordered{{"strobe", number(t.rate(s))}};
            }
            break;
        case Blend::cells: break;  // written as the cells' own entries (cell_json)
    }
    return nullptr;
}

Ordered cell_json(const CellState& cell) {
    return Ordered{{"Dimmer", number(cell.dimmer)}, {"Color", vec3_json(cell.color)}};
}

Ordered timing_json(const Timing& t) { return Ordered{{"fade", number(t.fade_s)}, {"delay", number(t.delay_s)}}; }

}  // namespace

Result<void> read_attribute(Param p, const JsonNode& node, std::string owner, const FixtureType& type,
                            FixtureState& s) {
    return read_param(p, node, Target{std::move(owner), type}, s);
}

Ordered attribute_json(Param p, const FixtureState& s, const FixtureType& type) { return param_json(p, s, type); }

Result<CueList> load_cues(const std::filesystem::path& file, const Rig& rig, std::span<const Preset> presets) {
    PREVIS_TRY(json, parse_json_file(file));
    const JsonNode root(json, file.string(), "");
    if (!json.is_object()) return std::unexpected(root.error("expected an object, got " + describe(json)));
    // The version first: a newer file's new fields are not typos.
    if (!root.has("version")) return std::unexpected(root.error("missing field \"version\""));
    const JsonNode version = root.child("version");
    if (!version.value().is_number_integer())
        return std::unexpected(version.error("expected a whole number, got " + describe(version.value())));
    if (version.value() != kCueFileVersion)
        return std::unexpected(version.error(version.value().dump() +
                                             " is not a supported version (this previs reads " +
                                             std::to_string(kCueFileVersion) + ")"));
    PREVIS_CHECK(root.expect_object({"version", "mode", "move_in_black", "back_fade", "cues"}));

    CueList list;
    if (root.has("mode")) {
        PREVIS_TRY(mode, root.string("mode"));
        if (mode == "tracking") list.mode = CueMode::tracking;
        else if (mode == "cue_only") list.mode = CueMode::cue_only;
        else
            return std::unexpected(
                root.child("mode").error("unknown mode " + in_quotes(mode) + " (tracking or cue_only)"));
    }
    if (root.has("move_in_black")) {
        const JsonNode node = root.child("move_in_black");
        if (!node.value().is_boolean())
            return std::unexpected(node.error("expected true or false, got " + describe(node.value())));
        list.move_in_black = node.value().get<bool>();
    }
    if (root.has("back_fade")) {
        PREVIS_TRY(back_fade, seconds(root.child("back_fade")));
        list.back_fade_s = back_fade;
    }

    if (!root.has("cues")) return std::unexpected(root.error("missing field \"cues\""));
    const JsonNode cues = root.child("cues");
    PREVIS_CHECK(cues.expect_array());
    TrackedCells tracked;
    for (std::size_t i = 0; i < cues.value().size(); ++i) {
        const JsonNode node = cues.element(i);
        // Cue-only: a cue is its own values, nothing carried from the one before.
        if (list.mode == CueMode::cue_only) tracked.clear();
        PREVIS_TRY(cue, read_cue(node, rig, presets, tracked));
        if (!list.cues.empty() && !(list.cues.back().number < cue.number)) {
            const std::string previous = "cues[" + std::to_string(i - 1) + "]";
            const std::string what = list.cues.back().number == cue.number
                                         ? "duplicate cue number " + cue.number.text() + " (as " + previous + ")"
                                         : cue.number.text() + " is lower than " + previous + "'s " +
                                               list.cues.back().number.text() +
                                               " (cue numbers must be strictly ascending)";
            return std::unexpected(node.child("number").error(what));
        }
        list.cues.push_back(std::move(cue));
    }
    return list;
}

std::string cues_to_json(const CueList& list, const Rig& rig) {
    std::string out = "{\n";
    out += "  \"version\": " + std::to_string(kCueFileVersion) + ",\n";
    out += std::string("  \"mode\": ") + (list.mode == CueMode::tracking ? "\"tracking\"" : "\"cue_only\"") + ",\n";
    out += std::string("  \"move_in_black\": ") + (list.move_in_black ? "true" : "false") + ",\n";
    out += "  \"back_fade\": " + compact(number(list.back_fade_s)) + ",\n";
    out += "  \"cues\": [";
    // One cue takes a line for its number and times and one line per fixture: diffs stay readable.
    for (std::size_t i = 0; i < list.cues.size(); ++i) {
        const Cue& cue = list.cues[i];
        Ordered head{{"number", cue.number.text()},
                     {"label", cue.label},
                     {"fade", number(cue.timing.fade_s)},
                     {"delay", number(cue.timing.delay_s)}};
        if (cue.follow_s) head["follow"] = number(*cue.follow_s);
        std::string head_text = compact(head);
        head_text = head_text.substr(1, head_text.size() - 2);  // without its braces
        out += std::string(i ? "," : "") + "\n    {" + head_text;
        Ordered times = Ordered::object();
        for (std::size_t g = 0; g < cue.group_timing.size(); ++g)
            if (cue.group_timing[g]) times[std::string(kGroupNames[g])] = timing_json(*cue.group_timing[g]);
        if (!times.empty()) out += ",\n     \"times\": " + compact(times);
        out += ",\n     \"fixtures\": {";
        for (std::size_t f = 0; f < cue.fixtures.size(); ++f) {
            const CueFixture& entry = cue.fixtures[f];
            assert(entry.fixture < rig.fixtures.size());
            const Fixture& fixture = rig.fixtures[entry.fixture];
            Ordered values = Ordered::object();
            // A feature from a preset is its reference alone: the preset gives the values.
            ParamSet by_value = entry.params;
            Ordered refs = Ordered::object();
            for (const Feature feature : kFeatures)
                if (entry.presets[feature]) {
                    refs[std::string(feature_name(feature))] = *entry.presets[feature];
                    by_value &= ~feature_params(feature);
                }
            if (!refs.empty()) values["presets"] = refs;
            for (std::size_t p = 0; p < kParamCount; ++p)
                if (by_value.test(p) && Param(p) != Param::Cells) {
                    const Param param = static_cast<Param>(p);
                    values[std::string(param_name(param))] = param_json(param, entry.values, rig.types[fixture.type]);
                }
            const std::string key = std::to_string(fixture.number);
            std::vector<std::pair<std::string, Ordered>> lines;
            if (!values.empty() || !entry.params.test(std::size_t(Param::Cells))) lines.emplace_back(key, values);
            if (entry.params.test(std::size_t(Param::Cells)))
                for (std::size_t k = 0; k < entry.values.cells.size(); ++k)
                    lines.emplace_back(key + "." + std::to_string(k + 1), cell_json(entry.values.cells[k]));
            for (std::size_t l = 0; l < lines.size(); ++l) {
                out += std::string(f || l ? "," : "") + "\n       \"" + lines[l].first + "\": ";
                out += compact(lines[l].second);
            }
        }
        out += cue.fixtures.empty() ? "}" : "\n     }";
        out += cue_effects_json(cue, rig);
        out += "}";
    }
    out += list.cues.empty() ? "]\n}\n" : "\n  ]\n}\n";
    return out;
}

Result<void> save_cues(const std::filesystem::path& file, const CueList& list, const Rig& rig) {
    return write_file_atomic(file, cues_to_json(list, rig));
}

Result<void> autosave_cues(const std::filesystem::path& file, const CueList& list, const Rig& rig) {
    return write_file_atomic(autosave_path(file), cues_to_json(list, rig));
}

Result<void> recover_session(CueSession& session, const std::filesystem::path& recovery, const Rig& rig,
                             CueSession::Time now, std::span<const Preset> presets) {
    auto list = load_cues(recovery, rig, presets);
    if (!list) return std::unexpected(list.error());
    session.replace(std::move(*list), now);
    return {};
}

}  // namespace previs::io
