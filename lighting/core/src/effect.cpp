#include "previs/core/effect.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>

#include "previs/core/aim.hpp"
#include "previs/core/preset.hpp"
#include "previs/core/rig_edit.hpp"  // fixtures_after

namespace previs {

namespace {

constexpr std::array<std::string_view, 6> kWaveforms{"sine", "triangle", "square", "ramp_up", "ramp_down", "steps"};
constexpr std::array<std::string_view, 4> kShapes{"none", "circle", "figure8", "line"};
constexpr std::array<std::string_view, 3> kDirections{"forward", "reverse", "bounce"};

template <typename E, std::size_t N>
std::optional<E> parse_name(const std::array<std::string_view, N>& names, std::string_view name) {
    for (std::size_t i = 0; i < N; ++i)
        if (names[i] == name) return static_cast<E>(i);
    return std::nullopt;
}

std::size_t ceil_div(std::size_t a, std::size_t b) { return (a + b - 1) / b; }

double fraction(double c) { return c - std::floor(c); }

// The step of `k` that cycles c is on. A boundary within 1e-9 of a period counts as reached: a
// rate such as 1/3 Hz is not exact in binary, and a step due at t = 0.5 s must not come late.
std::size_t step_index(double c, std::size_t k) {
    const double n = double(k);
    const double at = std::floor(c * n + 1e-9);
    return std::min(k - 1, static_cast<std::size_t>(at - n * std::floor(at / n)));
}

// The phase member `i` of `n` is at, in periods, at the clock.
double member_cycles(const RunningEffect& r, std::size_t i, std::size_t n, EffectClock clock) {
    const Effect& e = r.effect;
    const double elapsed = clock.at_phase ? *clock.at_phase : e.rate_hz * (clock.t - r.start_s);
    double c = elapsed + (e.phase_deg - member_offset_deg(e, i, n)) / 360.0;
    switch (e.direction) {
        case Direction::forward: break;
        case Direction::reverse: c = -c; break;
        case Direction::bounce: {
            const double x = c / 2.0 - std::floor(c / 2.0);  // over two periods
            c = x < 0.5 ? 2.0 * x : 2.0 - 2.0 * x;
            break;
        }
    }
    return c;
}

// The colour wheel slot past the open one nearest `wanted` in hue and saturation (both scaled to
// a brightest part of 1: a deep filter is still the colour asked for).
int nearest_slot(const Wheel& wheel, glm::vec3 wanted) {
    const auto normalised = [](glm::vec3 c) {
        const float m = std::max({c.x, c.y, c.z});
        return m > 0.0f ? c / m : c;
    };
    int best = 0;
    float best_distance = std::numeric_limits<float>::infinity();
    for (std::size_t i = 1; i < wheel.slots.size(); ++i) {
        const glm::vec3 d = normalised(wheel.slots[i].color) - normalised(wanted);
        if (const float distance = glm::dot(d, d); distance < best_distance) {
            best_distance = distance;
            best = static_cast<int>(i);
        }
    }
    return best;
}

// A wheel step `value` on a wheel of `slots` slots (the open one included): past the end it wraps
// round the slots past the open one.
int wheel_step(float value, std::size_t slots) {
    const long v = std::lround(value);
    if (v <= 0 || slots <= 1) return 0;
    const long past_open = static_cast<long>(slots) - 1;
    return static_cast<int>(1 + (v - 1) % past_open);
}

float clamp_to(Param p, const FixtureType& type, float v) {
    if (const auto range = param_traits(p).range) {
        const glm::vec2 r = range(type);
        return std::clamp(v, std::min(r.x, r.y), std::max(r.x, r.y));
    }
    return v;
}

// The effect's own value of `p` for one member (a waveform or steps), written into `out`, which
// holds the underlying value.
void waveform_into(const Effect& e, Param p, const FixtureType& type, double c, FixtureState& out) {
    const ParamTraits& t = param_traits(p);
    if (e.waveform == Waveform::steps) {
        const std::size_t k = p == Param::Color ? e.colours.size() : e.steps.size();
        if (k == 0) return;
        const std::size_t step = step_index(c, k);
        if (p == Param::Color) {
            const glm::vec3 wanted = e.colours[step];
            if (type.color_wheel && type.color_wheel->slots.size() > 1) {
                out.color_slot = nearest_slot(*type.color_wheel, wanted);
                out.color = type.color_wheel->slots[static_cast<std::size_t>(out.color_slot)].color;
            } else {
                out.color_slot = 0;
                out.color = glm::clamp(wanted, glm::vec3(0.0f), glm::vec3(1.0f));
            }
        } else if (t.slot) {
            const Wheel* wheel = type_wheel(type, t.wheel);
            t.slot(out) = wheel_step(e.steps[step], wheel ? wheel->slots.size() : 0);
        } else if (t.value) {
            t.value(out) = clamp_to(p, type, e.steps[step]);
        }
        return;
    }
    if (t.value) t.value(out) = clamp_to(p, type, t.value(out) + e.size * waveform_value(e, c));
}

// A cell member's Dimmer or Color: the cell's own level or colour.
void cell_into(const Effect& e, std::size_t cell, const FixtureType& type, double c, FixtureState& out) {
    if (out.cells.size() != type.cells.size()) out.cells.resize(type.cells.size());
    CellState& s = out.cells[cell];
    FixtureState as_fixture;
    as_fixture.dimmer = s.dimmer;
    as_fixture.color = s.color;
    waveform_into(e, e.param, type, c, as_fixture);
    s.dimmer = as_fixture.dimmer;
    s.color = as_fixture.color;
}

template <typename F>
void for_each_param(ParamSet set, F&& f) {
    for (std::size_t p = 0; p < kParamCount; ++p)
        if (set.test(p)) f(static_cast<Param>(p));
}

glm::vec2 shape_point(Shape shape, double c) {
    const double a = 2.0 * std::numbers::pi * fraction(c);
    switch (shape) {
        case Shape::none: break;
        case Shape::circle: return {float(std::sin(a)), float(std::cos(a))};
        case Shape::figure8: return {float(std::sin(a)), float(std::sin(2.0 * a))};
        case Shape::line: return {float(std::sin(a)), float(std::sin(a))};
    }
    return {0.0f, 0.0f};
}

// `around`: the position preset the shape goes round, if the effect names one and the show has it.
void shape_into(const Effect& e, const Rig& rig, std::size_t member, const Preset* around, double c,
                FixtureState& out) {
    const Fixture& fixture = rig.fixtures[member];
    const FixtureType& type = rig.types[fixture.type];
    const glm::vec2 xy = shape_point(e.shape, c);
    if (e.space == ShapeSpace::degrees) {
        if (around)
            if (const auto centre = preset_values(*around, rig, member))
                for_each_param(centre->params, [&](Param p) { copy_param(p, centre->values, out); });
        out.pan_deg = clamp_to(Param::Pan, type, out.pan_deg + e.size * xy.x);
        out.tilt_deg = clamp_to(Param::Tilt, type, out.tilt_deg + e.shape_height() * xy.y);
        return;
    }
    const std::optional<glm::vec3> point = around ? preset_point(*around, rig, member) : std::nullopt;
    const glm::vec3 target = point.value_or(e.around) + glm::vec3(e.size * xy.x, e.shape_height() * xy.y, 0.0f);
    if (const auto aimed = aim_at(fixture, type, target, {out.pan_deg, out.tilt_deg})) {
        out.pan_deg = aimed->pan_deg;
        out.tilt_deg = aimed->tilt_deg;
    }
}

}  // namespace

std::string_view waveform_name(Waveform w) { return kWaveforms[static_cast<std::size_t>(w)]; }
std::optional<Waveform> parse_waveform(std::string_view name) { return parse_name<Waveform>(kWaveforms, name); }
std::string_view shape_name(Shape s) { return kShapes[static_cast<std::size_t>(s)]; }
std::optional<Shape> parse_shape(std::string_view name) { return parse_name<Shape>(kShapes, name); }
std::string_view direction_name(Direction d) { return kDirections[static_cast<std::size_t>(d)]; }
std::optional<Direction> parse_direction(std::string_view name) { return parse_name<Direction>(kDirections, name); }

bool waves_param(Param p) {
    const ParamTraits& t = param_traits(p);
    return bool(t.value) && !t.slot;
}

bool steps_param(Param p) { return waves_param(p) || p == Param::Color || param_traits(p).blend == Blend::slot; }

ParamSet Effect::params() const {
    return shape == Shape::none ? param_bit(param) : param_bit(Param::Pan) | param_bit(Param::Tilt);
}

double member_offset_deg(const Effect& e, std::size_t i, std::size_t n) {
    assert(i < n);
    const std::size_t wings = static_cast<std::size_t>(std::max(1, e.wings));
    std::size_t m = ceil_div(n, wings);
    std::size_t j = i % m;
    if ((i / m) % 2 == 1) j = m - 1 - j;
    const std::size_t blocks = static_cast<std::size_t>(std::max(1, e.blocks));
    j /= blocks;
    m = ceil_div(m, blocks);
    if (e.groups > 0) {
        const auto g = static_cast<std::size_t>(e.groups);
        j %= g;
        m = std::min(m, g);
    }
    return e.spread_deg * double(j) / double(m);
}

float waveform_value(const Effect& e, double cycles) {
    const double x = fraction(cycles);
    switch (e.waveform) {
        case Waveform::sine: return float(std::sin(2.0 * std::numbers::pi * x));
        case Waveform::triangle: return float(x < 0.25 ? 4.0 * x : x < 0.75 ? 2.0 - 4.0 * x : 4.0 * x - 4.0);
        case Waveform::square: return x < double(e.duty) ? 1.0f : -1.0f;
        case Waveform::ramp_up: return float(2.0 * x - 1.0);
        case Waveform::ramp_down: return float(1.0 - 2.0 * x);
        case Waveform::steps: {
            const std::size_t k = std::max(e.steps.size(), e.colours.size());
            return k == 0 ? 0.0f : float(step_index(cycles, k));
        }
    }
    return 0.0f;
}

float effect_amount(const RunningEffect& r, double t) {
    const Effect& e = r.effect;
    double amount = e.fade_in_s > 0.0 ? std::clamp((t - r.start_s) / e.fade_in_s, 0.0, 1.0) : 1.0;
    if (r.stop_s && t >= *r.stop_s)
        amount *= e.fade_out_s > 0.0 ? std::max(0.0, 1.0 - (t - *r.stop_s) / e.fade_out_s) : 0.0;
    return float(amount);
}

bool effect_ended(const RunningEffect& r, double t) { return r.stop_s && t >= *r.stop_s + r.effect.fade_out_s; }

void apply_effect(const Rig& rig, const RunningEffect& r, EffectClock clock, std::span<FixtureState> states,
                  std::span<ParamSet> held, const std::vector<Preset>* presets) {
    assert(states.size() == rig.fixtures.size() && (held.empty() || held.size() == states.size()));
    const Effect& e = r.effect;
    // A still's phase shows the effect whole, unless it has been stopped.
    const float amount = clock.at_phase ? (r.stop_s && clock.t >= *r.stop_s ? 0.0f : 1.0f) : effect_amount(r, clock.t);
    if (amount <= 0.0f || e.rate_hz <= 0.0) return;
    const ParamSet params = e.params();
    const Preset* around = presets && e.around_preset && e.shape != Shape::none
                               ? find_preset(*presets, Feature::position, *e.around_preset)
                               : nullptr;
    const std::size_t n = e.members.size();
    for (std::size_t i = 0; i < n; ++i) {
        const CellRef& member = e.members[i];
        if (member.fixture >= states.size()) continue;
        const Fixture& fixture = rig.fixtures[member.fixture];
        const FixtureType& type = rig.types[fixture.type];
        const double c = member_cycles(r, i, n, clock);
        FixtureState& state = states[member.fixture];
        FixtureState target = state;
        const bool on_cell = member.cell && *member.cell < type.cells.size() && e.shape == Shape::none &&
                             (e.param == Param::Dimmer || e.param == Param::Color);
        if (e.shape != Shape::none) {
            shape_into(e, rig, member.fixture, around, c, target);
        } else if (on_cell) {
            cell_into(e, *member.cell, type, c, target);
        } else {
            waveform_into(e, e.param, type, c, target);
        }
        const ParamSet moved = on_cell ? param_bit(Param::Cells) : params;
        for_each_param(moved, [&](Param p) { blend_param(p, target, amount, state); });
        if (!held.empty()) held[member.fixture] |= moved;
    }
}

void apply_effects(const Rig& rig, std::span<const RunningEffect> effects, EffectClock clock,
                   std::span<FixtureState> states, std::span<ParamSet> held, const std::vector<Preset>* presets) {
    for (const RunningEffect& r : effects) apply_effect(rig, r, clock, states, held, presets);
}

bool remap_effect_members(Effect& e, std::span<const std::optional<std::size_t>> previous) {
    const FixtureMapping now_at = fixtures_after(previous);
    std::vector<CellRef> kept;
    kept.reserve(e.members.size());
    for (CellRef m : e.members) {
        const std::optional<std::size_t> at = m.fixture < now_at.size() ? now_at[m.fixture] : std::nullopt;
        if (!at) continue;
        m.fixture = *at;
        kept.push_back(m);
    }
    const bool dropped = kept.size() != e.members.size();
    e.members = std::move(kept);
    return dropped;
}

}  // namespace previs
