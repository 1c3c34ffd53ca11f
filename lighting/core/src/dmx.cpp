#include "previs/core/dmx.hpp"

#include <algorithm>
#include <cassert>
#include <cstddef>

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
    bool any = false;      // the mode has a colour channel: `color` is recomposed
    bool additive = false; // the mode has a ColorAdd channel
    glm::vec3 cmy{0.0f};
    glm::vec3 rgb{0.0f};   // with ColorAdd channels, a missing or unset emitter is dark
    float cto = 0.0f;
};

bool is_gobo_wheel(Attribute a) { return a == Attribute::Gobo1 || a == Attribute::Gobo2; }

void apply(const FixtureType& type, Attribute attribute, const DmxRange& r, std::uint32_t value,
           FixtureState& s, ColorParts& color) {
    const float v = interpolate(r, value);
    const bool lin = r.kind == RangeKind::linear;
    switch (attribute) {
        case Attribute::Pan: if (lin) s.pan_deg = v; break;
        case Attribute::Tilt: if (lin) s.tilt_deg = v; break;
        case Attribute::Zoom: if (lin) s.zoom_deg = v; break;
        case Attribute::Dimmer: if (lin) s.dimmer = apply_curve(type.dimmer_curve, v); break;
        case Attribute::Focus1: if (lin) s.focus = v; break;
        case Attribute::Iris: if (lin) s.iris = v; break;
        case Attribute::Frost1: if (lin) s.frost = v; break;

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

        case Attribute::Prism1: if (r.kind == RangeKind::slot) s.prism_slot = r.slot; break;
        case Attribute::Prism1PosRotate:
            if (lin) {
                s.prism_rotation_deg = v;
                s.prism_spin_rpm = 0.0f;
            } else if (r.kind == RangeKind::spin) {
                s.prism_spin_rpm = v;
            }
            break;

        case Attribute::Color1: if (r.kind == RangeKind::slot) s.color_slot = r.slot; break;
        case Attribute::ColorSub_C: if (lin) color.cmy.x = unit(v); break;
        case Attribute::ColorSub_M: if (lin) color.cmy.y = unit(v); break;
        case Attribute::ColorSub_Y: if (lin) color.cmy.z = unit(v); break;
        case Attribute::ColorAdd_R: if (lin) color.rgb.x = unit(v); break;
        case Attribute::ColorAdd_G: if (lin) color.rgb.y = unit(v); break;
        case Attribute::ColorAdd_B: if (lin) color.rgb.z = unit(v); break;
        case Attribute::CTO: if (lin) color.cto = unit(v); break;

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
    }
}

void note_color_channel(Attribute a, ColorParts& color) {
    switch (a) {
        case Attribute::ColorAdd_R:
        case Attribute::ColorAdd_G:
        case Attribute::ColorAdd_B: color.additive = true; [[fallthrough]];
        case Attribute::Color1:
        case Attribute::ColorSub_C:
        case Attribute::ColorSub_M:
        case Attribute::ColorSub_Y:
        case Attribute::CTO: color.any = true; break;
        default: break;
    }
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

FixtureState decode(const FixtureType& type, const DmxMode& mode,
                    std::span<const std::uint8_t> footprint, const FixtureState& defaults) {
    FixtureState s = defaults;
    ColorParts color;
    for (const DmxChannel& c : mode.channels) note_color_channel(c.attribute, color);
    // Gobo wheel channels last, so that a wheel spin wins over the rotate channel's index
    // whatever order the mode lists them in.
    for (const bool wheels : {false, true}) {
        for (const DmxChannel& c : mode.channels) {
            if (is_gobo_wheel(c.attribute) != wheels) continue;
            const std::uint32_t value = channel_value(c, footprint);
            if (const DmxRange* r = find_range(c, value)) apply(type, c.attribute, *r, value, s, color);
        }
    }
    if (color.any) {
        glm::vec3 wheel{1.0f};
        if (type.color_wheel && s.color_slot >= 0 &&
            std::size_t(s.color_slot) < type.color_wheel->slots.size())
            wheel = type.color_wheel->slots[std::size_t(s.color_slot)].color;
        const glm::vec3 rgb = color.additive ? color.rgb : glm::vec3(1.0f);
        s.color = wheel * (glm::vec3(1.0f) - color.cmy) * rgb * cto_filter(color.cto);
    }
    return s;
}

}  // namespace previs
