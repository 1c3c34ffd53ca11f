#include "previs/core/fixture_spot.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <span>
#include <vector>

#include "previs/core/dmx.hpp"
#include "previs/core/param.hpp"

namespace previs {

namespace {

// The open time of a strobe from phase 0 to `periods` periods, in periods: whole periods give a
// duty each, the last one its flash up to the phase reached.
double open_periods(double periods) {
    const double whole = std::floor(periods);
    return whole * kStrobeDuty + std::min(periods - whole, kStrobeDuty);
}

// Degrees in [0, 360): spin over a long show keeps float precision.
float wrap_degrees(double deg) {
    double d = std::fmod(deg, 360.0);
    if (d < 0.0) d += 360.0;
    return d >= 360.0 ? 0.0f : float(d);
}

// Indexed rotation, plus spin (rpm = 6 deg/s), plus a shake's swing.
float gobo_rotation(const GoboState& g, double time_s) {
    double deg = double(g.rotation_deg) + double(g.spin_rpm) * 6.0 * time_s;
    if (g.shake_hz > 0.0f)
        deg += double(kShakeAmplitudeDeg) * std::sin(2.0 * std::numbers::pi * double(g.shake_hz) * time_s);
    return wrap_degrees(deg);
}

// The slot that `p` selects on its wheel, or null for an open slot (0) or a missing wheel. A slot
// past the wheel is a bug in whoever set the state; shown open.
const WheelSlot* selected_slot(const FixtureType& type, Param p, const FixtureState& state) {
    const ParamTraits& t = param_traits(p);
    const Wheel* wheel = type_wheel(type, t.wheel);
    const int slot = t.slot(state);
    if (!wheel || slot == 0) return nullptr;
    assert(slot > 0 && std::size_t(slot) < wheel->slots.size());
    if (slot < 0 || std::size_t(slot) >= wheel->slots.size()) return nullptr;
    return &wheel->slots[std::size_t(slot)];
}

}  // namespace

float shutter_transmission(ShutterMode mode, float strobe_hz, double time_s, double exposure_s) {
    assert(exposure_s >= 0.0);
    switch (mode) {
        case ShutterMode::open: return 1.0f;
        case ShutterMode::closed: return 0.0f;
        case ShutterMode::strobe: break;
    }
    if (!(strobe_hz > 0.0f)) return 1.0f;
    const double hz = double(strobe_hz);
    const double from = time_s * hz;
    if (!(exposure_s > 0.0)) {
        const double phase = from - std::floor(from);
        return phase < kStrobeDuty ? 1.0f : 0.0f;
    }
    const double to = (time_s + exposure_s) * hz;
    const double mean = (open_periods(to) - open_periods(from)) / (to - from);
    return float(std::clamp(mean, 0.0, 1.0));
}

Spot fixture_spot(const Fixture& f, const FixtureType& type, const FixtureState& state, double time_s,
                  double exposure_s, const GoboLookup& gobo_index) {
    const auto index_of = [&](const std::string& name) -> std::size_t {
        if (auto i = gobo_index(name)) return *i;
        if (auto open = gobo_index("open")) return *open;
        return 0;
    };
    Spot s;
    s.name = f.name;
    s.position = f.position;
    s.mounting_deg = f.mounting_deg;
    s.body_size = type.body_size;
    // A type that throws no light (a hazer) has no head to turn: its body is drawn as a box.
    s.body_is_box = !(type.luminous_flux_lm > 0.0f);
    s.pan_deg = state.pan_deg;
    s.tilt_deg = state.tilt_deg;
    if (type.model) {
        // The light leaves the lens, ahead of the pivot along the turned head.
        s.model = type.model;
        s.pivot = f.position;
        const ModelPose pose = model_pose(*type.model, f.position, f.mounting_deg, s.pan_deg, s.tilt_deg);
        s.position = glm::vec3(pose.head * glm::vec4(type.model->lens_in_head(), 1.0f));
    }
    // Frost widens the profile and keeps the flux: the candela follows the frosted angles.
    const float frost = std::clamp(state.frost, 0.0f, 1.0f);
    const BeamAngles angles = frosted(zoom_angles(type, state.zoom_deg), frost);
    s.beam_angle_deg = angles.beam_deg;
    s.field_angle_deg = angles.field_deg;
    s.color = glm::clamp(state.color, glm::vec3(0.0f), glm::vec3(1.0f));
    s.candela = beam_candela(type.luminous_flux_lm, angles);
    // A type that throws no light is dark at any dimmer (a hazer, whose home state has the
    // dimmer at full for want of a Dimmer channel).
    s.intensity = type.luminous_flux_lm > 0.0f
                      ? std::clamp(state.dimmer, 0.0f, 1.0f) *
                            shutter_transmission(state.shutter, state.strobe_hz, time_s, exposure_s)
                      : 0.0f;

    const WheelSlot* g1 = selected_slot(type, Param::Gobo1, state);
    s.gobo = g1 && !g1->gobo.empty() ? g1->gobo : "open";
    s.gobo_index = index_of(s.gobo);
    s.optics.gobo_rotation_deg = gobo_rotation(state.gobos[0], time_s);
    if (const WheelSlot* g2 = selected_slot(type, Param::Gobo2, state); g2 && !g2->gobo.empty())
        s.optics.gobo2 = index_of(g2->gobo);
    s.optics.gobo2_rotation_deg = gobo_rotation(state.gobos[1], time_s);

    const WheelSlot* prism = selected_slot(type, Param::Prism1, state);
    if (prism && prism->facets > 1) {
        s.optics.prism_facets = prism->facets;
        s.optics.prism_linear = prism->linear_prism;
    }
    s.optics.prism_rotation_deg =
        wrap_degrees(double(state.prism_rotation_deg) + double(state.prism_spin_rpm) * 6.0 * time_s);

    s.optics.iris = std::clamp(state.iris, 0.0f, 1.0f);
    s.optics.blur = std::clamp(std::max(std::abs(state.focus - 0.5f) * 2.0f, frost), 0.0f, 1.0f);
    return s;
}

namespace {

// Each number the mode's defaults decode to (an angle, a level, a rotation or its rate) as the
// shortest decimal that encodes to the same DMX value: the centre of a 16-bit pan over 540
// degrees, 32768, decodes to 0.004119936 degrees, a look as no designer types it; 0 gives the
// same DMX. A value that no decimal of up to six places encodes back to it stays as decoded.
void as_typed(const FixtureType& type, const DmxMode& mode, std::span<const std::uint8_t> footprint, FixtureState& s) {
    const ParamSet driven = mode_params(mode);
    std::vector<std::uint8_t> encoded(footprint.size());
    for (std::size_t p = 0; p < kParamCount; ++p) {
        if (!driven.test(p)) continue;
        for (const Field<float>& field : {kParams[p].value, kParams[p].rate}) {
            if (!field) continue;
            const double decoded = field(s);
            for (int decimals = 0; decimals <= 6; ++decimals) {
                const double scale = std::pow(10.0, decimals);
                FixtureState typed = s;
                field(typed) = float(std::round(decoded * scale) / scale) + 0.0f;  // + 0: never -0
                std::copy(footprint.begin(), footprint.end(), encoded.begin());
                encode(type, mode, typed, param_bit(Param(p)), encoded);
                if (std::equal(encoded.begin(), encoded.end(), footprint.begin())) {
                    field(s) = field(typed);
                    break;
                }
            }
        }
    }
}

}  // namespace

FixtureState home_state(const FixtureType& type, const DmxMode& mode) {
    std::vector<std::uint8_t> footprint(std::size_t(std::max(mode.footprint, 0)), 0);
    bool has_zoom = false, has_dimmer = false;
    for (const DmxChannel& c : mode.channels) {
        has_zoom = has_zoom || c.attribute == Attribute::Zoom;
        // A cell's dimmer is its own level: without a master the fixture is at full.
        has_dimmer = has_dimmer || (c.attribute == Attribute::Dimmer && !c.cell);
        const std::uint32_t v = std::min(c.default_value, c.max_value());
        assert(c.coarse >= 0 && std::size_t(c.coarse) < footprint.size());
        if (c.fine) {
            assert(*c.fine >= 0 && std::size_t(*c.fine) < footprint.size());
            footprint[std::size_t(c.coarse)] = std::uint8_t(v >> 8);
            footprint[std::size_t(*c.fine)] = std::uint8_t(v & 0xffu);
        } else {
            footprint[std::size_t(c.coarse)] = std::uint8_t(v);
        }
    }
    FixtureState defaults;
    if (!has_zoom) defaults.zoom_deg = type.zoom_min_deg;
    // Without a dimmer the light is at full, and its emitters or shutter say how much comes out.
    if (!has_dimmer) defaults.dimmer = 1.0f;
    FixtureState home = decode(type, mode, footprint, defaults);
    as_typed(type, mode, footprint, home);
    return home;
}

}  // namespace previs
