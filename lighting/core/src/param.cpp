#include "previs/core/param.hpp"

#include <array>
#include <type_traits>
#include <utility>

namespace previs {

namespace {

glm::vec2 pan_travel(const FixtureType& t) { return glm::vec2(-0.5f, 0.5f) * t.pan_range_deg; }
glm::vec2 tilt_travel(const FixtureType& t) { return glm::vec2(-0.5f, 0.5f) * t.tilt_range_deg; }
glm::vec2 zoom_travel(const FixtureType& t) { return {t.zoom_min_deg, t.zoom_max_deg}; }
glm::vec2 unit_level(const FixtureType&) { return {0.0f, 1.0f}; }

template <typename T>
constexpr Field<T> gobo(std::size_t wheel, T GoboState::*member) {
    return {wheel, member};
}

using enum ParamGroup;
using enum Blend;

}  // namespace

// In the enum's order: param_traits indexes it.
constexpr std::array<ParamTraits, kParamCount> kParams{{
    {.name = "Pan",
     .group = position,
     .blend = degrees,
     .range = pan_travel,
     .attribute = Attribute::Pan,
     .value = &FixtureState::pan_deg},
    {.name = "Tilt",
     .group = position,
     .blend = degrees,
     .range = tilt_travel,
     .attribute = Attribute::Tilt,
     .value = &FixtureState::tilt_deg},
    {.name = "Zoom",
     .group = beam,
     .blend = degrees,
     .range = zoom_travel,
     .attribute = Attribute::Zoom,
     .value = &FixtureState::zoom_deg},
    {.name = "Dimmer",
     .group = intensity,
     .blend = level,
     .range = unit_level,
     .attribute = Attribute::Dimmer,
     .value = &FixtureState::dimmer},
    {.name = "Color",
     .group = color,
     .blend = rgb,
     .wheel = TypeWheel::color,
     .attribute = Attribute::Color1,
     .slot = &FixtureState::color_slot,
     .rgb = &FixtureState::color},
    {.name = "Gobo1",
     .group = beam,
     .blend = slot,
     .wheel = TypeWheel::gobo1,
     .attribute = Attribute::Gobo1,
     .rate = gobo(0, &GoboState::shake_hz),
     .slot = gobo(0, &GoboState::slot)},
    {.name = "Gobo1Pos",
     .group = beam,
     .blend = rotation,
     .wheel = TypeWheel::gobo1,
     .attribute = Attribute::Gobo1PosRotate,
     .value = gobo(0, &GoboState::rotation_deg),
     .rate = gobo(0, &GoboState::spin_rpm)},
    {.name = "Gobo2",
     .group = beam,
     .blend = slot,
     .wheel = TypeWheel::gobo2,
     .attribute = Attribute::Gobo2,
     .rate = gobo(1, &GoboState::shake_hz),
     .slot = gobo(1, &GoboState::slot)},
    {.name = "Gobo2Pos",
     .group = beam,
     .blend = rotation,
     .wheel = TypeWheel::gobo2,
     .attribute = Attribute::Gobo2PosRotate,
     .value = gobo(1, &GoboState::rotation_deg),
     .rate = gobo(1, &GoboState::spin_rpm)},
    {.name = "Prism1",
     .group = beam,
     .blend = slot,
     .wheel = TypeWheel::prism,
     .attribute = Attribute::Prism1,
     .slot = &FixtureState::prism_slot},
    {.name = "Prism1Pos",
     .group = beam,
     .blend = rotation,
     .wheel = TypeWheel::prism,
     .attribute = Attribute::Prism1PosRotate,
     .value = &FixtureState::prism_rotation_deg,
     .rate = &FixtureState::prism_spin_rpm},
    {.name = "Focus1",
     .group = beam,
     .blend = level,
     .range = unit_level,
     .attribute = Attribute::Focus1,
     .value = &FixtureState::focus},
    {.name = "Iris",
     .group = beam,
     .blend = level,
     .range = unit_level,
     .attribute = Attribute::Iris,
     .value = &FixtureState::iris},
    {.name = "Frost1",
     .group = beam,
     .blend = level,
     .range = unit_level,
     .attribute = Attribute::Frost1,
     .value = &FixtureState::frost},
    {.name = "Shutter1",
     .group = intensity,
     .blend = shutter,
     .attribute = Attribute::Shutter1,
     .rate = &FixtureState::strobe_hz,
     .mode = &FixtureState::shutter},
    {.name = "Haze1",
     .group = intensity,
     .blend = level,
     .range = unit_level,
     .attribute = Attribute::Haze1,
     .hazer_only = true,
     .value = &FixtureState::haze_output},
    {.name = "Fan1",
     .group = intensity,
     .blend = level,
     .range = unit_level,
     .attribute = Attribute::Fan1,
     .hazer_only = true,
     .value = &FixtureState::fan},
    {.name = "Cells",
     .group = intensity,
     .blend = cells,
     .attribute = Attribute::Dimmer,
     .cells = &FixtureState::cells},
}};

namespace {

// The fields each blend needs, which the cue file and fades rely on.
constexpr bool fits_blend(const ParamTraits& t) {
    switch (t.blend) {
        case degrees:
        case level: return t.range && t.value && !t.rate && !t.slot && !t.rgb && !t.mode;
        case rgb: return t.rgb && t.slot && t.wheel != TypeWheel::none && !t.value && !t.rate;
        case slot: return t.slot && t.wheel != TypeWheel::none && !t.value && !t.rgb && !t.mode;
        case rotation: return t.value && t.rate && t.wheel != TypeWheel::none && !t.slot;
        case shutter: return t.mode && t.rate && !t.value && !t.slot && !t.rgb;
        case cells: return t.cells && !t.value && !t.rate && !t.slot && !t.rgb && !t.mode;
    }
    return false;
}
constexpr bool table_fits() {
    for (const ParamTraits& t : kParams)
        if (t.name.empty() || !fits_blend(t)) return false;
    return true;
}
static_assert(table_fits());

// (1 - p) a + p b rather than a + p (b - a): exactly a at p = 0 and exactly b at p = 1, so that a
// complete fade is its target (playback starts from a settled transition).
float mix(float a, float b, float p) { return (1.0f - p) * a + p * b; }

// Calls f on each field row I has, the row a constant: a field is then a load at a known offset.
template <std::size_t I, typename F>
void for_each_field(F&& f) {
    constexpr const ParamTraits& t = kParams[I];
    if constexpr (bool(t.value)) f(t.value);
    if constexpr (bool(t.rate)) f(t.rate);
    if constexpr (bool(t.slot)) f(t.slot);
    if constexpr (bool(t.rgb)) f(t.rgb);
    if constexpr (bool(t.mode)) f(t.mode);
    if constexpr (bool(t.cells)) f(t.cells);
}

template <std::size_t I>
void copy_row(const FixtureState& from, FixtureState& to) {
    for_each_field<I>([&](const auto& field) { field(to) = field(from); });
}

template <std::size_t I>
bool same_row(const FixtureState& a, const FixtureState& b) {
    bool same = true;
    for_each_field<I>([&](const auto& field) { same = same && field(a) == field(b); });
    return same;
}

template <std::size_t I>
void blend_row(const FixtureState& to, float progress, FixtureState& out) {
    if constexpr (snaps(kParams[I].blend)) {
        copy_row<I>(to, out);
    } else {
        for_each_field<I>([&](const auto& field) {
            auto& v = field(out);
            using T = std::remove_cvref_t<decltype(v)>;
            if constexpr (std::is_same_v<T, float>) {
                v = mix(v, field(to), progress);
            } else if constexpr (std::is_same_v<T, glm::vec3>) {
                for (int i = 0; i < 3; ++i) v[i] = mix(v[i], field(to)[i], progress);
            } else if constexpr (std::is_same_v<T, std::vector<CellState>>) {
                // Cells fade one by one; a fade from a look without them starts at the defaults,
                // and where the counts differ (another type) the target's cells snap.
                const std::vector<CellState>& target = field(to);
                if (v.empty()) v.resize(target.size());
                if (v.size() != target.size()) {
                    v = target;
                } else {
                    for (std::size_t k = 0; k < v.size(); ++k) {
                        v[k].dimmer = mix(v[k].dimmer, target[k].dimmer, progress);
                        for (int i = 0; i < 3; ++i) v[k].color[i] = mix(v[k].color[i], target[k].color[i], progress);
                    }
                }
            } else {
                v = field(to);  // slots and modes snap
            }
        });
    }
}

// Each row's copy, compare and blend, compiled with its fields known: playback and the stage
// merge call them for every param of every fixture, and reading the fields' member pointers at
// run time made playback_bench nearly twice as slow.
struct RowOps {
    void (*copy)(const FixtureState&, FixtureState&);
    bool (*same)(const FixtureState&, const FixtureState&);
    void (*blend)(const FixtureState&, float, FixtureState&);
};
constexpr auto kOps = []<std::size_t... I>(std::index_sequence<I...>) {
    return std::array{RowOps{&copy_row<I>, &same_row<I>, &blend_row<I>}...};
}
(std::make_index_sequence<kParamCount>{});

// The parameter a channel of attribute `a` is named for, if any.
const ParamTraits* driven_by(Attribute a) {
    for (const ParamTraits& t : kParams)
        if (t.attribute == a) return &t;
    return nullptr;
}

bool has_spin(const DmxChannel& c) {
    for (const DmxRange& r : c.ranges)
        if (r.kind == RangeKind::spin) return true;
    return false;
}

}  // namespace

std::optional<Param> parse_param(std::string_view name) {
    for (std::size_t i = 0; i < kParamCount; ++i)
        if (kParams[i].name == name) return static_cast<Param>(i);
    return std::nullopt;
}

const Wheel* type_wheel(const FixtureType& type, TypeWheel w) {
    switch (w) {
        case TypeWheel::none: return nullptr;
        case TypeWheel::color: return type.color_wheel ? &*type.color_wheel : nullptr;
        case TypeWheel::gobo1: return !type.gobo_wheels.empty() ? &type.gobo_wheels[0] : nullptr;
        case TypeWheel::gobo2: return type.gobo_wheels.size() > 1 ? &type.gobo_wheels[1] : nullptr;
        case TypeWheel::prism: return type.prism_wheel ? &*type.prism_wheel : nullptr;
    }
    return nullptr;
}

void copy_param(Param p, const FixtureState& from, FixtureState& to) {
    kOps[static_cast<std::size_t>(p)].copy(from, to);
}

bool same_param(Param p, const FixtureState& a, const FixtureState& b) {
    return kOps[static_cast<std::size_t>(p)].same(a, b);
}

void blend_param(Param p, const FixtureState& to, float progress, FixtureState& out) {
    kOps[static_cast<std::size_t>(p)].blend(to, progress, out);
}

const Wheel* selected_wheel(const FixtureType& type, Attribute a) {
    const ParamTraits* t = driven_by(a);
    return t && t->slot ? type_wheel(type, t->wheel) : nullptr;
}

TypeWheel attribute_wheel(Attribute a) {
    const ParamTraits* t = driven_by(a);
    return t ? t->wheel : TypeWheel::none;
}

ParamSet mode_params(const DmxMode& mode) {
    ParamSet set;
    for (const DmxChannel& c : mode.channels) {
        if (c.cell) {
            set |= param_bit(Param::Cells);
            continue;
        }
        switch (c.attribute) {
            case Attribute::Pan: set |= param_bit(Param::Pan); break;
            case Attribute::Tilt: set |= param_bit(Param::Tilt); break;
            case Attribute::Zoom: set |= param_bit(Param::Zoom); break;
            case Attribute::Dimmer: set |= param_bit(Param::Dimmer); break;
            case Attribute::Focus1: set |= param_bit(Param::Focus1); break;
            case Attribute::Iris: set |= param_bit(Param::Iris); break;
            case Attribute::Frost1: set |= param_bit(Param::Frost1); break;
            case Attribute::Prism1: set |= param_bit(Param::Prism1); break;
            case Attribute::Prism1PosRotate: set |= param_bit(Param::Prism1Pos); break;
            case Attribute::Gobo1:
                set |= param_bit(Param::Gobo1);
                if (has_spin(c)) set |= param_bit(Param::Gobo1Pos);
                break;
            case Attribute::Gobo2:
                set |= param_bit(Param::Gobo2);
                if (has_spin(c)) set |= param_bit(Param::Gobo2Pos);
                break;
            case Attribute::Gobo1PosRotate: set |= param_bit(Param::Gobo1Pos); break;
            case Attribute::Gobo2PosRotate: set |= param_bit(Param::Gobo2Pos); break;
            case Attribute::Color1:
            case Attribute::ColorAdd_R:
            case Attribute::ColorAdd_G:
            case Attribute::ColorAdd_B:
            case Attribute::ColorAdd_W:
            case Attribute::ColorSub_C:
            case Attribute::ColorSub_M:
            case Attribute::ColorSub_Y:
            case Attribute::CTO: set |= param_bit(Param::Color); break;
            case Attribute::Shutter1: set |= param_bit(Param::Shutter1); break;
            case Attribute::Haze1: set |= param_bit(Param::Haze1); break;
            case Attribute::Fan1: set |= param_bit(Param::Fan1); break;
        }
    }
    return set;
}

}  // namespace previs
