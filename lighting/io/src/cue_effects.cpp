#include "cue_effects.hpp"

#include <algorithm>
#include <optional>

#include "cue_seconds.hpp"
#include "json_writer.hpp"

namespace previs::io {

namespace {

constexpr Range kEffectSizes = Range::closed(-kMaxEffectSize, kMaxEffectSize);
constexpr std::size_t kMaxMembers = 100000;

// A number held as double (rate, phase, spread: Timing's exactness), in [lo, hi] or (0, hi].
Result<double> read_double(const JsonNode& node, double lo, double hi, bool open_lo = false) {
    const nlohmann::json& v = node.value();
    if (!v.is_number()) return std::unexpected(node.error("expected a number, got " + describe(v)));
    const double d = v.get<double>();
    if (!(open_lo ? d > lo : d >= lo) || !(d <= hi))
        return std::unexpected(node.error(format_number(d) + " is out of range " + (open_lo ? "(" : "[") +
                                          format_number(lo) + ", " + format_number(hi) + "]"));
    return d;
}

template <typename E>
Result<E> read_name(const JsonNode& node, std::optional<E> (*parse)(std::string_view), const char* expected) {
    PREVIS_TRY(text, node.as_string(kMaxNameBytes));
    const auto value = parse(text);
    if (!value) return std::unexpected(node.error("unknown " + in_quotes(text) + "; expected one of " + expected));
    return *value;
}

// A member: a fixture number (101) or a cell of one ("301.2").
Result<CellRef> read_member(const JsonNode& node, const Rig& rig) {
    const nlohmann::json& v = node.value();
    std::string text;
    if (v.is_number_integer()) text = v.dump();
    else if (v.is_string()) text = v.get<std::string>();
    else return std::unexpected(node.error("expected a fixture number such as 101 or \"301.2\", got " + describe(v)));
    auto cells = select_cells(rig, text);
    if (!cells) return std::unexpected(node.error(cells.error().message));
    if (cells->size() != 1 || text.find_first_of(",-") != std::string::npos)
        return std::unexpected(node.error(describe(v) + " is not one fixture or cell"));
    return cells->front();
}

Result<void> read_steps(const JsonNode& node, Effect& e) {
    PREVIS_CHECK(node.expect_array());
    const std::size_t n = node.value().size();
    if (n == 0 || n > kMaxEffectSteps)
        return std::unexpected(
            node.error(std::to_string(n) + " steps; expected 1 to " + std::to_string(kMaxEffectSteps)));
    for (std::size_t i = 0; i < n; ++i) {
        const JsonNode step = node.element(i);
        if (e.param == Param::Color) {
            PREVIS_TRY(colour, step.as_vec3(kLevels));
            e.colours.push_back(colour);
        } else {
            PREVIS_TRY(value, step.as_number(kEffectSizes));
            e.steps.push_back(value);
        }
    }
    return {};
}

Result<Effect> read_effect(const JsonNode& node, const Rig& rig, std::span<const Preset> presets) {
    PREVIS_CHECK(
        node.expect_object({"number", "name",  "shape",     "param",   "waveform",      "rate",   "size",   "height",
                            "duty",   "steps", "space",     "around",  "around_preset", "phase",  "spread", "blocks",
                            "groups", "wings", "direction", "fade_in", "fade_out",      "members"}));
    Effect e;
    if (!node.has("number")) return std::unexpected(node.error("missing field \"number\""));
    PREVIS_TRY(number, node.child("number").as_int(1, kMaxEffectNumber));
    e.number = number;
    if (node.has("name")) {
        PREVIS_TRY(name, node.string("name", kMaxNameBytes));
        e.name = name;
    }
    if (node.has("shape") == node.has("param"))
        return std::unexpected(
            node.error("give \"shape\" (circle, figure8, line) or \"param\" (a waveform's attribute)"));
    if (node.has("shape")) {
        PREVIS_TRY(shape, read_name<Shape>(node.child("shape"), parse_shape, "circle, figure8, line"));
        if (shape == Shape::none)
            return std::unexpected(
                node.child("shape").error("unknown \"none\"; expected one of circle, figure8, line"));
        e.shape = shape;
        if (node.has("waveform") || node.has("steps") || node.has("duty"))
            return std::unexpected(node.error("a shape takes no \"waveform\", \"steps\" or \"duty\""));
    } else {
        const JsonNode param = node.child("param");
        PREVIS_TRY(name, param.as_string(kMaxNameBytes));
        const auto p = parse_param(name);
        if (!p || !steps_param(*p))
            return std::unexpected(param.error("unknown attribute " + in_quotes(name) +
                                               " for an effect (a level, an angle, a wheel slot or Color)"));
        e.param = *p;
        if (node.has("waveform")) {
            PREVIS_TRY(waveform, read_name<Waveform>(node.child("waveform"), parse_waveform,
                                                     "sine, triangle, square, ramp_up, ramp_down, steps"));
            e.waveform = waveform;
        }
        if (e.waveform != Waveform::steps && !waves_param(e.param))
            return std::unexpected(param.error(in_quotes(name) + " takes only \"waveform\": \"steps\""));
        if ((e.waveform == Waveform::steps) != node.has("steps"))
            return std::unexpected(node.error(e.waveform == Waveform::steps
                                                  ? "steps need \"steps\": [...]"
                                                  : "\"steps\" need \"waveform\": \"steps\""));
        if (node.has("steps")) PREVIS_CHECK(read_steps(node.child("steps"), e));
        if (node.has("duty")) {
            PREVIS_TRY(duty, node.child("duty").as_number(kLevels));
            e.duty = duty;
        }
        if (node.has("space") || node.has("around") || node.has("around_preset") || node.has("height"))
            return std::unexpected(
                node.error("a waveform takes no \"space\", \"around\", \"around_preset\" or \"height\""));
    }
    if (node.has("rate")) {
        PREVIS_TRY(rate, read_double(node.child("rate"), 0.0, kMaxEffectRateHz, true));
        e.rate_hz = rate;
    }
    PREVIS_TRY(size, node.number("size", e.size, kEffectSizes));
    e.size = size;
    if (node.has("height")) {
        PREVIS_TRY(height, node.child("height").as_number(kEffectSizes));
        e.height = height;
    }
    if (node.has("space")) {
        PREVIS_TRY(space, node.string("space"));
        if (space == "metres") e.space = ShapeSpace::metres;
        else if (space != "degrees")
            return std::unexpected(
                node.child("space").error("unknown " + in_quotes(space) + "; expected degrees or metres"));
    }
    if (node.has("around")) {
        if (e.space != ShapeSpace::metres) return std::unexpected(node.error("\"around\" needs \"space\": \"metres\""));
        PREVIS_TRY(around, node.child("around").as_vec3(kCoordinates));
        e.around = around;
    }
    if (node.has("around_preset")) {
        const JsonNode ref = node.child("around_preset");
        PREVIS_TRY(preset, ref.as_int(1, kMaxPresetNumber));
        if (!find_preset(presets, Feature::position, preset))
            return std::unexpected(ref.error("no " + preset_text(Feature::position, preset) + " in the show"));
        e.around_preset = preset;
    }
    if (node.has("phase")) {
        PREVIS_TRY(phase, read_double(node.child("phase"), -kMaxEffectPhaseDeg, kMaxEffectPhaseDeg));
        e.phase_deg = phase;
    }
    if (node.has("spread")) {
        PREVIS_TRY(spread, read_double(node.child("spread"), -kMaxEffectPhaseDeg, kMaxEffectPhaseDeg));
        e.spread_deg = spread;
    }
    if (node.has("blocks")) {
        PREVIS_TRY(blocks, node.child("blocks").as_int(1, kMaxEffectDivisions));
        e.blocks = blocks;
    }
    if (node.has("groups")) {
        PREVIS_TRY(groups, node.child("groups").as_int(0, kMaxEffectDivisions));
        e.groups = groups;
    }
    if (node.has("wings")) {
        PREVIS_TRY(wings, node.child("wings").as_int(1, kMaxEffectDivisions));
        e.wings = wings;
    }
    if (node.has("direction")) {
        PREVIS_TRY(direction,
                   read_name<Direction>(node.child("direction"), parse_direction, "forward, reverse, bounce"));
        e.direction = direction;
    }
    if (node.has("fade_in")) {
        PREVIS_TRY(fade_in, seconds(node.child("fade_in")));
        e.fade_in_s = fade_in;
    }
    if (node.has("fade_out")) {
        PREVIS_TRY(fade_out, seconds(node.child("fade_out")));
        e.fade_out_s = fade_out;
    }
    if (!node.has("members")) return std::unexpected(node.error("missing field \"members\""));
    const JsonNode members = node.child("members");
    PREVIS_CHECK(members.expect_array());
    if (members.value().empty() || members.value().size() > kMaxMembers)
        return std::unexpected(members.error("expected 1 to " + std::to_string(kMaxMembers) + " members"));
    for (std::size_t i = 0; i < members.value().size(); ++i) {
        PREVIS_TRY(member, read_member(members.element(i), rig));
        if (std::ranges::find(e.members, member) != e.members.end())
            return std::unexpected(
                members.element(i).error(describe(members.element(i).value()) + " is a member twice"));
        e.members.push_back(member);
    }
    return e;
}

Ordered member_json(const CellRef& m, const Rig& rig) {
    const int number = rig.fixtures[m.fixture].number;
    if (!m.cell) return number;
    return std::to_string(number) + "." + std::to_string(*m.cell + 1);
}

Ordered effect_json(const Effect& e, const Rig& rig) {
    Ordered j{{"number", e.number}};
    if (!e.name.empty()) j["name"] = e.name;
    if (e.shape != Shape::none) {
        j["shape"] = std::string(shape_name(e.shape));
    } else {
        j["param"] = std::string(param_name(e.param));
        j["waveform"] = std::string(waveform_name(e.waveform));
        if (e.waveform == Waveform::steps) {
            Ordered steps = Ordered::array();
            if (e.param == Param::Color)
                for (const glm::vec3& c : e.colours) steps.push_back(vec3_json(c));
            else
                for (const float v : e.steps) steps.push_back(number(v));
            j["steps"] = steps;
        }
        if (e.waveform == Waveform::square) j["duty"] = number(e.duty);
    }
    j["rate"] = number(e.rate_hz);
    j["size"] = number(e.size);
    if (e.height) j["height"] = number(*e.height);
    if (e.space == ShapeSpace::metres) {
        j["space"] = "metres";
        j["around"] = vec3_json(e.around);
    }
    if (e.around_preset) j["around_preset"] = *e.around_preset;
    if (e.phase_deg != 0.0) j["phase"] = number(e.phase_deg);
    if (e.spread_deg != 0.0) j["spread"] = number(e.spread_deg);
    if (e.blocks != 1) j["blocks"] = e.blocks;
    if (e.groups != 0) j["groups"] = e.groups;
    if (e.wings != 1) j["wings"] = e.wings;
    if (e.direction != Direction::forward) j["direction"] = std::string(direction_name(e.direction));
    if (e.fade_in_s != 0.0) j["fade_in"] = number(e.fade_in_s);
    if (e.fade_out_s != 0.0) j["fade_out"] = number(e.fade_out_s);
    Ordered members = Ordered::array();
    for (const CellRef& m : e.members) members.push_back(member_json(m, rig));
    j["members"] = members;
    return j;
}

}  // namespace

Result<void> read_cue_effects(const JsonNode& node, const Rig& rig, std::span<const Preset> presets, Cue& cue) {
    if (node.has("effects")) {
        const JsonNode effects = node.child("effects");
        PREVIS_CHECK(effects.expect_array());
        for (std::size_t i = 0; i < effects.value().size(); ++i) {
            PREVIS_TRY(effect, read_effect(effects.element(i), rig, presets));
            const bool twice =
                std::ranges::any_of(cue.effects, [&](const Effect& e) { return e.number == effect.number; });
            if (twice)
                return std::unexpected(effects.element(i).child("number").error(
                    "effect " + std::to_string(effect.number) + " is started twice by this cue"));
            cue.effects.push_back(std::move(effect));
        }
    }
    if (node.has("stop_effects")) {
        const JsonNode stops = node.child("stop_effects");
        PREVIS_CHECK(stops.expect_array());
        for (std::size_t i = 0; i < stops.value().size(); ++i) {
            PREVIS_TRY(number, stops.element(i).as_int(1, kMaxEffectNumber));
            cue.stop_effects.push_back(number);
        }
    }
    return {};
}

std::string cue_effects_json(const Cue& cue, const Rig& rig) {
    std::string out;
    if (!cue.effects.empty()) {
        out += ",\n     \"effects\": [";
        for (std::size_t i = 0; i < cue.effects.size(); ++i)
            out += std::string(i ? "," : "") + "\n       " + compact(effect_json(cue.effects[i], rig));
        out += "\n     ]";
    }
    if (!cue.stop_effects.empty()) {
        Ordered stops = Ordered::array();
        for (const int n : cue.stop_effects) stops.push_back(n);
        out += ",\n     \"stop_effects\": " + compact(stops);
    }
    return out;
}

}  // namespace previs::io
