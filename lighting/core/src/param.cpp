#include "previs/core/param.hpp"

#include <array>
#include <cassert>

namespace previs {

namespace {

constexpr std::array<std::string_view, kParamCount> kNames{
    "Pan", "Tilt", "Zoom", "Dimmer", "Color",
    "Gobo1", "Gobo1Pos", "Gobo2", "Gobo2Pos", "Prism1", "Prism1Pos",
    "Focus1", "Iris", "Frost1", "Shutter1",
    "Haze1", "Fan1",
};

bool has_spin(const DmxChannel& c) {
    for (const DmxRange& r : c.ranges)
        if (r.kind == RangeKind::spin) return true;
    return false;
}

}  // namespace

std::string_view param_name(Param p) { return kNames[static_cast<std::size_t>(p)]; }

std::optional<Param> parse_param(std::string_view name) {
    for (std::size_t i = 0; i < kParamCount; ++i)
        if (kNames[i] == name) return static_cast<Param>(i);
    return std::nullopt;
}

ParamGroup param_group(Param p) {
    switch (p) {
        case Param::Pan:
        case Param::Tilt: return ParamGroup::position;
        case Param::Color: return ParamGroup::color;
        case Param::Dimmer:
        case Param::Shutter1:
        case Param::Haze1:
        case Param::Fan1: return ParamGroup::intensity;
        default: return ParamGroup::beam;
    }
}

void copy_param(Param p, const FixtureState& from, FixtureState& to) {
    switch (p) {
        case Param::Pan: to.pan_deg = from.pan_deg; break;
        case Param::Tilt: to.tilt_deg = from.tilt_deg; break;
        case Param::Zoom: to.zoom_deg = from.zoom_deg; break;
        case Param::Dimmer: to.dimmer = from.dimmer; break;
        case Param::Color:
            to.color = from.color;
            to.color_slot = from.color_slot;
            break;
        case Param::Gobo1:
        case Param::Gobo2: {
            const std::size_t w = p == Param::Gobo1 ? 0 : 1;
            to.gobos[w].slot = from.gobos[w].slot;
            to.gobos[w].shake_hz = from.gobos[w].shake_hz;
            break;
        }
        case Param::Gobo1Pos:
        case Param::Gobo2Pos: {
            const std::size_t w = p == Param::Gobo1Pos ? 0 : 1;
            to.gobos[w].rotation_deg = from.gobos[w].rotation_deg;
            to.gobos[w].spin_rpm = from.gobos[w].spin_rpm;
            break;
        }
        case Param::Prism1: to.prism_slot = from.prism_slot; break;
        case Param::Prism1Pos:
            to.prism_rotation_deg = from.prism_rotation_deg;
            to.prism_spin_rpm = from.prism_spin_rpm;
            break;
        case Param::Focus1: to.focus = from.focus; break;
        case Param::Iris: to.iris = from.iris; break;
        case Param::Frost1: to.frost = from.frost; break;
        case Param::Shutter1:
            to.shutter = from.shutter;
            to.strobe_hz = from.strobe_hz;
            break;
        case Param::Haze1: to.haze_output = from.haze_output; break;
        case Param::Fan1: to.fan = from.fan; break;
    }
}

bool same_param(Param p, const FixtureState& a, const FixtureState& b) {
    const auto wheel = [](Param q) { return q == Param::Gobo1 || q == Param::Gobo1Pos ? 0u : 1u; };
    switch (p) {
        case Param::Pan: return a.pan_deg == b.pan_deg;
        case Param::Tilt: return a.tilt_deg == b.tilt_deg;
        case Param::Zoom: return a.zoom_deg == b.zoom_deg;
        case Param::Dimmer: return a.dimmer == b.dimmer;
        case Param::Color: return a.color == b.color && a.color_slot == b.color_slot;
        case Param::Gobo1:
        case Param::Gobo2: {
            const GoboState &g = a.gobos[wheel(p)], &h = b.gobos[wheel(p)];
            return g.slot == h.slot && g.shake_hz == h.shake_hz;
        }
        case Param::Gobo1Pos:
        case Param::Gobo2Pos: {
            const GoboState &g = a.gobos[wheel(p)], &h = b.gobos[wheel(p)];
            return g.rotation_deg == h.rotation_deg && g.spin_rpm == h.spin_rpm;
        }
        case Param::Prism1: return a.prism_slot == b.prism_slot;
        case Param::Prism1Pos:
            return a.prism_rotation_deg == b.prism_rotation_deg && a.prism_spin_rpm == b.prism_spin_rpm;
        case Param::Focus1: return a.focus == b.focus;
        case Param::Iris: return a.iris == b.iris;
        case Param::Frost1: return a.frost == b.frost;
        case Param::Shutter1: return a.shutter == b.shutter && a.strobe_hz == b.strobe_hz;
        case Param::Haze1: return a.haze_output == b.haze_output;
        case Param::Fan1: return a.fan == b.fan;
    }
    return true;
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
