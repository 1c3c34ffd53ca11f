#include "previs/core/param.hpp"

#include <array>
#include <cassert>

namespace previs {

namespace {

glm::vec2 pan_travel(const FixtureType& t) { return glm::vec2(-0.5f, 0.5f) * t.pan_range_deg; }
glm::vec2 tilt_travel(const FixtureType& t) { return glm::vec2(-0.5f, 0.5f) * t.tilt_range_deg; }
glm::vec2 zoom_travel(const FixtureType& t) { return {t.zoom_min_deg, t.zoom_max_deg}; }
glm::vec2 unit_level(const FixtureType&) { return {0.0f, 1.0f}; }

using enum ParamGroup;
using enum Blend;

// In the enum's order: param_traits indexes it. Each field is a generic lambda, so that one
// accessor reads a const state and writes a mutable one.
constexpr std::array<ParamTraits, kParamCount> kParams{{
    {.name = "Pan", .group = position, .blend = degrees, .range = pan_travel,
     .attribute = Attribute::Pan,
     .value = [](auto& s) -> auto& { return s.pan_deg; }},
    {.name = "Tilt", .group = position, .blend = degrees, .range = tilt_travel,
     .attribute = Attribute::Tilt,
     .value = [](auto& s) -> auto& { return s.tilt_deg; }},
    {.name = "Zoom", .group = beam, .blend = degrees, .range = zoom_travel,
     .attribute = Attribute::Zoom,
     .value = [](auto& s) -> auto& { return s.zoom_deg; }},
    {.name = "Dimmer", .group = intensity, .blend = level, .range = unit_level,
     .attribute = Attribute::Dimmer,
     .value = [](auto& s) -> auto& { return s.dimmer; }},
    {.name = "Color", .group = color, .blend = rgb, .wheel = TypeWheel::color,
     .attribute = Attribute::Color1,
     .slot = [](auto& s) -> auto& { return s.color_slot; },
     .rgb = [](auto& s) -> auto& { return s.color; }},
    {.name = "Gobo1", .group = beam, .blend = slot, .wheel = TypeWheel::gobo1,
     .attribute = Attribute::Gobo1,
     .rate = [](auto& s) -> auto& { return s.gobos[0].shake_hz; },
     .slot = [](auto& s) -> auto& { return s.gobos[0].slot; }},
    {.name = "Gobo1Pos", .group = beam, .blend = rotation, .wheel = TypeWheel::gobo1,
     .attribute = Attribute::Gobo1PosRotate,
     .value = [](auto& s) -> auto& { return s.gobos[0].rotation_deg; },
     .rate = [](auto& s) -> auto& { return s.gobos[0].spin_rpm; }},
    {.name = "Gobo2", .group = beam, .blend = slot, .wheel = TypeWheel::gobo2,
     .attribute = Attribute::Gobo2,
     .rate = [](auto& s) -> auto& { return s.gobos[1].shake_hz; },
     .slot = [](auto& s) -> auto& { return s.gobos[1].slot; }},
    {.name = "Gobo2Pos", .group = beam, .blend = rotation, .wheel = TypeWheel::gobo2,
     .attribute = Attribute::Gobo2PosRotate,
     .value = [](auto& s) -> auto& { return s.gobos[1].rotation_deg; },
     .rate = [](auto& s) -> auto& { return s.gobos[1].spin_rpm; }},
    {.name = "Prism1", .group = beam, .blend = slot, .wheel = TypeWheel::prism,
     .attribute = Attribute::Prism1,
     .slot = [](auto& s) -> auto& { return s.prism_slot; }},
    {.name = "Prism1Pos", .group = beam, .blend = rotation, .wheel = TypeWheel::prism,
     .attribute = Attribute::Prism1PosRotate,
     .value = [](auto& s) -> auto& { return s.prism_rotation_deg; },
     .rate = [](auto& s) -> auto& { return s.prism_spin_rpm; }},
    {.name = "Focus1", .group = beam, .blend = level, .range = unit_level,
     .attribute = Attribute::Focus1,
     .value = [](auto& s) -> auto& { return s.focus; }},
    {.name = "Iris", .group = beam, .blend = level, .range = unit_level,
     .attribute = Attribute::Iris,
     .value = [](auto& s) -> auto& { return s.iris; }},
    {.name = "Frost1", .group = beam, .blend = level, .range = unit_level,
     .attribute = Attribute::Frost1,
     .value = [](auto& s) -> auto& { return s.frost; }},
    {.name = "Shutter1", .group = intensity, .blend = shutter,
     .attribute = Attribute::Shutter1,
     .rate = [](auto& s) -> auto& { return s.strobe_hz; },
     .mode = [](auto& s) -> auto& { return s.shutter; }},
    {.name = "Haze1", .group = intensity, .blend = level, .range = unit_level,
     .attribute = Attribute::Haze1, .hazer_only = true,
     .value = [](auto& s) -> auto& { return s.haze_output; }},
    {.name = "Fan1", .group = intensity, .blend = level, .range = unit_level,
     .attribute = Attribute::Fan1, .hazer_only = true,
     .value = [](auto& s) -> auto& { return s.fan; }},
}};

// The fields each blend needs, which the cue file and fades rely on.
constexpr bool fits_blend(const ParamTraits& t) {
    switch (t.blend) {
        case degrees:
        case level: return t.range && t.value && !t.rate && !t.slot && !t.rgb && !t.mode;
        case rgb: return t.rgb && t.slot && t.wheel != TypeWheel::none && !t.value && !t.rate;
        case slot: return t.slot && t.wheel != TypeWheel::none && !t.value && !t.rgb && !t.mode;
        case rotation: return t.value && t.rate && t.wheel != TypeWheel::none && !t.slot;
        case shutter: return t.mode && t.rate && !t.value && !t.slot && !t.rgb;
    }
    return false;
}
constexpr bool table_fits() {
    for (const ParamTraits& t : kParams)
        if (t.name.empty() || !fits_blend(t)) return false;
    return true;
}
static_assert(table_fits());

template <typename F>
void for_each_field(const ParamTraits& t, F&& f) {
    f(t.value);
    f(t.rate);
    f(t.slot);
    f(t.rgb);
    f(t.mode);
}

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

const ParamTraits& param_traits(Param p) { return kParams[static_cast<std::size_t>(p)]; }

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
    for_each_field(param_traits(p), [&](const auto& field) {
        if (field) field(to) = field(from);
    });
}

bool same_param(Param p, const FixtureState& a, const FixtureState& b) {
    bool same = true;
    for_each_field(param_traits(p), [&](const auto& field) { same = same && (!field || field(a) == field(b)); });
    return same;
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
