#include "previs/core/dmx.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>

namespace previs {

namespace {

// Linear in the raw value across the range; a one-value range gives `from`.
float interpolate(const DmxRange& r, std::uint32_t value) {
    if (r.dmx_to == r.dmx_from) return r.from;
    const double t = double(value - r.dmx_from) / double(r.dmx_to - r.dmx_from);
    return float(double(r.from) + (double(r.to) - double(r.from)) * t);
}

const DmxRange* find_range(const DmxChannel& channel, std::uint32_t value) {
    for (const DmxRange& r : channel.ranges) {
        assert(r.dmx_from <= r.dmx_to);
        if (value >= r.dmx_from && value <= r.dmx_to) return &r;
    }
    return nullptr;
}

float apply_curve(DimmerCurve curve, float x) {
    x = std::clamp(x, 0.0f, 1.0f);
    switch (curve) {
        case DimmerCurve::linear: return x;
        case DimmerCurve::square: return x * x;
        case DimmerCurve::s_curve: return x * x * (3.0f - 2.0f * x);
    }
    return x;
}

float unit(float x) { return std::clamp(x, 0.0f, 1.0f); }

// The colour parts that only exist as inputs to FixtureState::color.
struct ColorParts {
    bool any = false;       // the mode has a colour channel: `color` is recomposed
    bool additive = false;  // the mode has a ColorAdd channel
    glm::vec3 cmy{0.0f};
    glm::vec3 rgb{0.0f};  // with ColorAdd channels, a missing or unset emitter is dark
    float white = 0.0f;   // a white emitter (ColorAdd_W): adds to each of R, G and B
    float cto = 0.0f;
};

bool is_gobo_wheel(Attribute a) { return a == Attribute::Gobo1 || a == Attribute::Gobo2; }

void apply(const FixtureType& type, Attribute attribute, const DmxRange& r, std::uint32_t value, FixtureState& s,
           ColorParts& color) {
    const float v = interpolate(r, value);
    const bool lin = r.kind == RangeKind::linear;
    switch (attribute) {
        case Attribute::Pan:
            if (lin) s.pan_deg = v;
            break;
        case Attribute::Tilt:
            if (lin) s.tilt_deg = v;
            break;
        case Attribute::Zoom:
            if (lin) s.zoom_deg = v;
            break;
        case Attribute::Dimmer:
            if (lin) s.dimmer = apply_curve(type.dimmer_curve, v);
            break;
        case Attribute::Focus1:
            if (lin) s.focus = v;
            break;
        case Attribute::Iris:
            if (lin) s.iris = v;
            break;
        case Attribute::Frost1:
            if (lin) s.frost = v;
            break;

        case Attribute::Gobo1:
        case Attribute::Gobo2: {
            GoboState& g = s.gobos[attribute == Attribute::Gobo1 ? 0 : 1];
            if (r.kind == RangeKind::slot) {
                g.slot = r.slot;
                g.shake_hz = 0.0f;
            } else if (r.kind == RangeKind::shake) {
                g.slot = r.slot;
                g.shake_hz = v;
            } else if (r.kind == RangeKind::spin) {
                // Wheel spin: shown as the gobo turning; it overrides the rotate channel.
                g.spin_rpm = v;
                g.shake_hz = 0.0f;
            }
            break;
        }
        case Attribute::Gobo1PosRotate:
        case Attribute::Gobo2PosRotate: {
            GoboState& g = s.gobos[attribute == Attribute::Gobo1PosRotate ? 0 : 1];
            if (lin) {
                g.rotation_deg = v;
                g.spin_rpm = 0.0f;
            } else if (r.kind == RangeKind::spin) {
                g.spin_rpm = v;
            }
            break;
        }

        case Attribute::Prism1:
            if (r.kind == RangeKind::slot) s.prism_slot = r.slot;
            break;
        case Attribute::Prism1PosRotate:
            if (lin) {
                s.prism_rotation_deg = v;
                s.prism_spin_rpm = 0.0f;
            } else if (r.kind == RangeKind::spin) {
                s.prism_spin_rpm = v;
            }
            break;

        case Attribute::Color1:
            if (r.kind == RangeKind::slot) s.color_slot = r.slot;
            break;
        case Attribute::ColorSub_C:
            if (lin) color.cmy.x = unit(v);
            break;
        case Attribute::ColorSub_M:
            if (lin) color.cmy.y = unit(v);
            break;
        case Attribute::ColorSub_Y:
            if (lin) color.cmy.z = unit(v);
            break;
        case Attribute::ColorAdd_R:
            if (lin) color.rgb.x = unit(v);
            break;
        case Attribute::ColorAdd_G:
            if (lin) color.rgb.y = unit(v);
            break;
        case Attribute::ColorAdd_B:
            if (lin) color.rgb.z = unit(v);
            break;
        case Attribute::ColorAdd_W:
            if (lin) color.white = unit(v);
            break;
        case Attribute::CTO:
            if (lin) color.cto = unit(v);
            break;

        case Attribute::Shutter1:
            if (r.kind == RangeKind::open) {
                s.shutter = ShutterMode::open;
                s.strobe_hz = 0.0f;
            } else if (r.kind == RangeKind::closed) {
                s.shutter = ShutterMode::closed;
                s.strobe_hz = 0.0f;
            } else if (r.kind == RangeKind::strobe) {
                s.shutter = ShutterMode::strobe;
                s.strobe_hz = v;
            }
            break;

        case Attribute::Haze1:
            if (lin) s.haze_output = unit(v);
            break;
        case Attribute::Fan1:
            if (lin) s.fan = unit(v);
            break;
    }
}

void note_color_channel(Attribute a, ColorParts& color) {
    switch (a) {
        case Attribute::ColorAdd_R:
        case Attribute::ColorAdd_G:
        case Attribute::ColorAdd_B:
        case Attribute::ColorAdd_W: color.additive = true; [[fallthrough]];
        case Attribute::Color1:
        case Attribute::ColorSub_C:
        case Attribute::ColorSub_M:
        case Attribute::ColorSub_Y:
        case Attribute::CTO: color.any = true; break;
        default: break;
    }
}

// Encoding

void put(const DmxChannel& c, std::uint32_t value, std::span<std::uint8_t> footprint) {
    value = std::min(value, c.max_value());
    assert(c.coarse >= 0 && std::size_t(c.coarse) < footprint.size());
    if (!c.fine) {
        footprint[std::size_t(c.coarse)] = std::uint8_t(value);
        return;
    }
    assert(*c.fine >= 0 && std::size_t(*c.fine) < footprint.size());
    footprint[std::size_t(c.coarse)] = std::uint8_t(value >> 8);
    footprint[std::size_t(*c.fine)] = std::uint8_t(value & 0xFFu);
}

// The raw value of `r` that interpolate() turns into the physical value nearest `v`.
std::uint32_t invert(const DmxRange& r, float v) {
    if (r.dmx_to == r.dmx_from || r.from == r.to) return r.dmx_from;
    const double t = std::clamp((double(v) - double(r.from)) / (double(r.to) - double(r.from)), 0.0, 1.0);
    return r.dmx_from + std::uint32_t(std::lround(t * double(r.dmx_to - r.dmx_from)));
}

bool contains(const DmxRange& r, double v) { return v >= std::min(r.from, r.to) && v <= std::max(r.from, r.to); }

// The raw value for physical value `v` among the channel's ranges of `kind` (and of wheel slot
// `slot`, if given): the first range that contains it, else the nearest end of any. `periodic`:
// an angle, which may be found 360 degrees away. nullopt where the channel has no such range.
std::optional<std::uint32_t> value_for(const DmxChannel& c, RangeKind kind, float v, std::optional<int> slot = {},
                                       bool periodic = false) {
    const auto wanted = [&](const DmxRange& r) { return r.kind == kind && (!slot || r.slot == *slot); };
    for (const DmxRange& r : c.ranges) {
        if (!wanted(r)) continue;
        double x = v;
        if (periodic) x += 360.0 * std::ceil((std::min(r.from, r.to) - x) / 360.0);
        if (contains(r, x)) return invert(r, float(x));
    }
    std::optional<std::uint32_t> best;
    float best_distance = std::numeric_limits<float>::infinity();
    for (const DmxRange& r : c.ranges) {
        if (!wanted(r)) continue;
        for (const auto& [physical, raw] : {std::pair{r.from, r.dmx_from}, std::pair{r.to, r.dmx_to}}) {
            if (const float d = std::abs(physical - v); d < best_distance) {
                best_distance = d;
                best = raw;
            }
        }
    }
    return best;
}

// The raw value that selects `kind` (a wheel slot `slot`, the shutter open or closed): the
// channel's default where it does, since that is the value the fixture's maker put forward,
// else the middle of the first range that does, away from the edges a console may round over.
std::optional<std::uint32_t> select(const DmxChannel& c, RangeKind kind, int slot = 0) {
    const auto wanted = [&](const DmxRange& r) {
        return r.kind == kind && (kind != RangeKind::slot || r.slot == slot);
    };
    for (const DmxRange& r : c.ranges)
        if (wanted(r) && c.default_value >= r.dmx_from && c.default_value <= r.dmx_to) return c.default_value;
    for (const DmxRange& r : c.ranges)
        if (wanted(r)) return r.dmx_from + (r.dmx_to - r.dmx_from) / 2;
    return std::nullopt;
}

bool has_kind(const DmxChannel& c, RangeKind kind) {
    return std::any_of(c.ranges.begin(), c.ranges.end(), [&](const DmxRange& r) { return r.kind == kind; });
}

const DmxChannel* find_channel(const DmxMode& mode, Attribute a) {
    for (const DmxChannel& c : mode.channels)
        if (c.attribute == a) return &c;
    return nullptr;
}

// The level before the curve that apply_curve() turns into `y`.
float invert_curve(DimmerCurve curve, float y) {
    y = std::clamp(y, 0.0f, 1.0f);
    switch (curve) {
        case DimmerCurve::linear: return y;
        case DimmerCurve::square: return std::sqrt(y);
        // The inverse of smoothstep 3x^2 - 2x^3 on 0..1, in closed form.
        case DimmerCurve::s_curve: return 0.5f - std::sin(std::asin(1.0f - 2.0f * y) / 3.0f);
    }
    return y;
}

// A rotate channel (indexed or spinning) from an angle and a speed: a spin range while it spins.
std::optional<std::uint32_t> rotate_value(const DmxChannel& c, float rotation_deg, float spin_rpm) {
    if (spin_rpm != 0.0f && has_kind(c, RangeKind::spin)) return value_for(c, RangeKind::spin, spin_rpm);
    if (has_kind(c, RangeKind::linear)) return value_for(c, RangeKind::linear, rotation_deg, {}, true);
    return value_for(c, RangeKind::spin, 0.0f);  // only spin ranges: the nearest to standing still
}

// A gobo wheel channel. `with_spin`: the wheel carries the gobo's spin, having no rotate channel
// that can spin; a spinning wheel shows no particular slot, so the spin wins over the slot.
std::optional<std::uint32_t> wheel_value(const DmxChannel& c, const GoboState& g, bool slot_wanted, bool with_spin,
                                         std::uint32_t current) {
    if (with_spin && g.spin_rpm != 0.0f) return value_for(c, RangeKind::spin, g.spin_rpm);
    if (!slot_wanted) {
        // Only the spin is asked for and it is 0: stop the wheel where it spins, else leave it.
        const DmxRange* r = find_range(c, current);
        if (!r || r->kind != RangeKind::spin) return std::nullopt;
    }
    if (g.shake_hz != 0.0f && has_kind(c, RangeKind::shake)) {
        if (auto v = value_for(c, RangeKind::shake, g.shake_hz, g.slot)) return v;
    }
    return select(c, RangeKind::slot, g.slot);
}

}  // namespace

glm::vec3 cto_filter(float amount) {
    const glm::vec3 full_cto{1.0f, 0.63f, 0.32f};  // about 3200 K from daylight, linear RGB
    return glm::mix(glm::vec3(1.0f), full_cto, std::clamp(amount, 0.0f, 1.0f));
}

std::uint32_t channel_value(const DmxChannel& channel, std::span<const std::uint8_t> footprint) {
    assert(channel.coarse >= 0 && std::size_t(channel.coarse) < footprint.size());
    const std::uint32_t coarse = footprint[std::size_t(channel.coarse)];
    if (!channel.fine) return coarse;
    assert(*channel.fine >= 0 && std::size_t(*channel.fine) < footprint.size());
    return coarse * 256u + footprint[std::size_t(*channel.fine)];
}

namespace {

// The filter that a mode's colour channels make: wheel slot x (1 - CMY) x RGB x CTO.
glm::vec3 composed_color(const FixtureType& type, int color_slot, const ColorParts& color) {
    glm::vec3 wheel{1.0f};
    if (type.color_wheel && color_slot >= 0 && std::size_t(color_slot) < type.color_wheel->slots.size())
        wheel = type.color_wheel->slots[std::size_t(color_slot)].color;
    // White light adds to every primary; full white is the type's output whichever
    // emitters make it, so the sum stays a filter of at most 1.
    const glm::vec3 rgb = color.additive ? glm::min(color.rgb + color.white, glm::vec3(1.0f)) : glm::vec3(1.0f);
    return wheel * (glm::vec3(1.0f) - color.cmy) * rgb * cto_filter(color.cto);
}

bool valid_cell(const FixtureType& type, const DmxChannel& c) {
    assert(!c.cell || (*c.cell >= 0 && std::size_t(*c.cell) < type.cells.size()));
    return c.cell && *c.cell >= 0 && std::size_t(*c.cell) < type.cells.size();
}

// Each cell's channels decoded as a small fixture of their own, at full and white where it has
// no dimmer or colour channel: only its level and colour are kept.
std::vector<CellState> decode_cells(const FixtureType& type, const DmxMode& mode,
                                    std::span<const std::uint8_t> footprint) {
    FixtureState full;
    full.dimmer = 1.0f;
    std::vector<FixtureState> states(type.cells.size(), full);
    std::vector<ColorParts> colors(type.cells.size());
    for (const DmxChannel& c : mode.channels)
        if (valid_cell(type, c)) note_color_channel(c.attribute, colors[std::size_t(*c.cell)]);
    for (const DmxChannel& c : mode.channels) {
        if (!valid_cell(type, c)) continue;
        const auto k = std::size_t(*c.cell);
        const std::uint32_t value = channel_value(c, footprint);
        if (const DmxRange* r = find_range(c, value)) apply(type, c.attribute, *r, value, states[k], colors[k]);
    }
    std::vector<CellState> cells(type.cells.size());
    for (std::size_t k = 0; k < cells.size(); ++k) {
        cells[k].dimmer = states[k].dimmer;
        if (colors[k].any) cells[k].color = composed_color(type, states[k].color_slot, colors[k]);
    }
    return cells;
}

}  // namespace

FixtureState decode(const FixtureType& type, const DmxMode& mode, std::span<const std::uint8_t> footprint,
                    const FixtureState& defaults) {
    FixtureState s = defaults;
    ColorParts color;
    bool per_cell = false;
    for (const DmxChannel& c : mode.channels) {
        per_cell = per_cell || c.cell.has_value();
        if (!c.cell) note_color_channel(c.attribute, color);
    }
    // Gobo wheel channels last, so that a wheel spin wins over the rotate channel's index
    // whatever order the mode lists them in.
    for (const bool wheels : {false, true}) {
        for (const DmxChannel& c : mode.channels) {
            if (c.cell || is_gobo_wheel(c.attribute) != wheels) continue;
            const std::uint32_t value = channel_value(c, footprint);
            if (const DmxRange* r = find_range(c, value)) apply(type, c.attribute, *r, value, s, color);
        }
    }
    if (color.any) s.color = composed_color(type, s.color_slot, color);
    if (per_cell) s.cells = decode_cells(type, mode, footprint);
    return s;
}

namespace {

// The levels a mode's colour channels (of the whole fixture, or of one cell) take to make
// `color` through the colour wheel's slot `color_slot`.
struct ColorLevels {
    glm::vec3 cmy{0.0f};
    glm::vec3 primaries{0.0f};
    float white = 0.0f;
};

ColorLevels color_levels(const FixtureType& type, const DmxMode& mode, std::optional<int> cell, const glm::vec3& color,
                         int color_slot) {
    // The filter CMY or the emitters must make, given what the colour wheel's slot lets through.
    bool additive = false, white_emitter = false;
    for (const DmxChannel& c : mode.channels) {
        if (c.cell != cell) continue;
        ColorParts parts;
        note_color_channel(c.attribute, parts);
        additive = additive || parts.additive;
        white_emitter = white_emitter || c.attribute == Attribute::ColorAdd_W;
    }
    glm::vec3 wheel{1.0f};
    if (type.color_wheel && color_slot >= 0 && std::size_t(color_slot) < type.color_wheel->slots.size())
        wheel = type.color_wheel->slots[std::size_t(color_slot)].color;
    glm::vec3 filter{1.0f};
    for (int i = 0; i < 3; ++i)
        if (wheel[i] > 1e-6f) filter[i] = unit(color[i] / wheel[i]);
    ColorLevels out;
    out.cmy = additive ? glm::vec3(0.0f) : glm::vec3(1.0f) - filter;
    // A white emitter gives what the three primaries share; they give the rest.
    out.white = white_emitter ? std::min({filter.x, filter.y, filter.z}) : 0.0f;
    out.primaries = filter - out.white;
    return out;
}

// The level a mixing channel of attribute `a` takes; nullopt for the other attributes.
std::optional<float> mixing_level(Attribute a, const ColorLevels& l) {
    switch (a) {
        case Attribute::ColorSub_C: return l.cmy.x;
        case Attribute::ColorSub_M: return l.cmy.y;
        case Attribute::ColorSub_Y: return l.cmy.z;
        case Attribute::ColorAdd_R: return l.primaries.x;
        case Attribute::ColorAdd_G: return l.primaries.y;
        case Attribute::ColorAdd_B: return l.primaries.z;
        case Attribute::ColorAdd_W: return l.white;
        case Attribute::CTO: return 0.0f;
        default: return std::nullopt;
    }
}

// A cell's channel: its dimmer and its colour's mixing channels (a cell has no wheel of its own).
std::optional<std::uint32_t> cell_value(const FixtureType& type, const DmxMode& mode, const DmxChannel& c,
                                        const FixtureState& state) {
    const auto k = std::size_t(*c.cell);
    const CellState cell = k < state.cells.size() ? state.cells[k] : CellState{};
    if (c.attribute == Attribute::Dimmer)
        return value_for(c, RangeKind::linear, invert_curve(type.dimmer_curve, cell.dimmer));
    if (const auto level = mixing_level(c.attribute, color_levels(type, mode, c.cell, cell.color, 0)))
        return value_for(c, RangeKind::linear, *level);
    return std::nullopt;
}

}  // namespace

void encode(const FixtureType& type, const DmxMode& mode, const FixtureState& state, ParamSet params,
            std::span<std::uint8_t> footprint) {
    const auto wants = [&](Param p) { return (params & param_bit(p)).any(); };
    const ColorLevels levels = color_levels(type, mode, std::nullopt, state.color, state.color_slot);

    for (const DmxChannel& c : mode.channels) {
        if (c.cell) {
            if (wants(Param::Cells) && valid_cell(type, c))
                if (const auto v = cell_value(type, mode, c, state)) put(c, *v, footprint);
            continue;
        }
        std::optional<std::uint32_t> v;
        const auto linear_if = [&](Param p, float value) {
            if (wants(p)) v = value_for(c, RangeKind::linear, value);
        };
        switch (c.attribute) {
            case Attribute::Pan: linear_if(Param::Pan, state.pan_deg); break;
            case Attribute::Tilt: linear_if(Param::Tilt, state.tilt_deg); break;
            case Attribute::Zoom: linear_if(Param::Zoom, state.zoom_deg); break;
            case Attribute::Focus1: linear_if(Param::Focus1, state.focus); break;
            case Attribute::Iris: linear_if(Param::Iris, state.iris); break;
            case Attribute::Frost1: linear_if(Param::Frost1, state.frost); break;
            case Attribute::Dimmer: linear_if(Param::Dimmer, invert_curve(type.dimmer_curve, state.dimmer)); break;

            case Attribute::Gobo1:
            case Attribute::Gobo2: {
                const bool first = c.attribute == Attribute::Gobo1;
                const Param slot_param = first ? Param::Gobo1 : Param::Gobo2;
                const Param pos_param = first ? Param::Gobo1Pos : Param::Gobo2Pos;
                const DmxChannel* rotate =
                    find_channel(mode, first ? Attribute::Gobo1PosRotate : Attribute::Gobo2PosRotate);
                const bool with_spin =
                    has_kind(c, RangeKind::spin) && !(rotate && has_kind(*rotate, RangeKind::spin)) && wants(pos_param);
                if (wants(slot_param) || with_spin)
                    v = wheel_value(c, state.gobos[first ? 0 : 1], wants(slot_param), with_spin,
                                    channel_value(c, footprint));
                break;
            }
            case Attribute::Gobo1PosRotate:
            case Attribute::Gobo2PosRotate: {
                const bool first = c.attribute == Attribute::Gobo1PosRotate;
                const GoboState& g = state.gobos[first ? 0 : 1];
                if (wants(first ? Param::Gobo1Pos : Param::Gobo2Pos)) v = rotate_value(c, g.rotation_deg, g.spin_rpm);
                break;
            }
            case Attribute::Prism1:
                if (wants(Param::Prism1)) v = select(c, RangeKind::slot, state.prism_slot);
                break;
            case Attribute::Prism1PosRotate:
                if (wants(Param::Prism1Pos)) v = rotate_value(c, state.prism_rotation_deg, state.prism_spin_rpm);
                break;

            case Attribute::Color1:
                if (wants(Param::Color)) v = select(c, RangeKind::slot, state.color_slot);
                break;
            case Attribute::ColorSub_C:
            case Attribute::ColorSub_M:
            case Attribute::ColorSub_Y:
            case Attribute::ColorAdd_R:
            case Attribute::ColorAdd_G:
            case Attribute::ColorAdd_B:
            case Attribute::ColorAdd_W:
            case Attribute::CTO: linear_if(Param::Color, *mixing_level(c.attribute, levels)); break;

            case Attribute::Shutter1:
                if (!wants(Param::Shutter1)) break;
                if (state.shutter == ShutterMode::strobe) v = value_for(c, RangeKind::strobe, state.strobe_hz);
                if (!v) v = select(c, state.shutter == ShutterMode::closed ? RangeKind::closed : RangeKind::open);
                break;

            case Attribute::Haze1: linear_if(Param::Haze1, state.haze_output); break;
            case Attribute::Fan1: linear_if(Param::Fan1, state.fan); break;
        }
        if (v) put(c, *v, footprint);
    }
}

}  // namespace previs
