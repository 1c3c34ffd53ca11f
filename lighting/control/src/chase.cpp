#include "previs/control/chase.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>

#include "previs/core/dmx.hpp"

namespace previs::control {

namespace {

constexpr std::array<std::string_view, 4> kNames{"figure8", "gobo", "color", "wave"};

// Saturated linear colours, in hue order so that each step is a clear change.
constexpr std::array<glm::vec3, 6> kPalette{{
    {1.0f, 0.0f, 0.0f},
    {1.0f, 1.0f, 0.0f},
    {0.0f, 1.0f, 0.0f},
    {0.0f, 1.0f, 1.0f},
    {0.0f, 0.0f, 1.0f},
    {1.0f, 0.0f, 1.0f},
}};

bool has_channel(const DmxMode& mode, Attribute a) {
    return std::any_of(mode.channels.begin(), mode.channels.end(),
                       [&](const DmxChannel& c) { return c.attribute == a; });
}

bool mixes_colour(const DmxMode& mode) {
    for (const Attribute a :
         {Attribute::ColorSub_C, Attribute::ColorSub_M, Attribute::ColorSub_Y, Attribute::ColorAdd_R,
          Attribute::ColorAdd_G, Attribute::ColorAdd_B, Attribute::ColorAdd_W})
        if (has_channel(mode, a)) return true;
    return false;
}

// The step a chase that changes every kChaseStepS is on at t, counted from 0.
long step_at(double t) { return static_cast<long>(std::floor(t / kChaseStepS)); }

// i mod n, for a negative i too.
std::size_t wrap(long i, std::size_t n) {
    const long m = static_cast<long>(n);
    return static_cast<std::size_t>(((i % m) + m) % m);
}

// The wheel slot (past the open slot 0) whose colour is nearest `wanted` in hue and saturation:
// both scaled to a brightest component of 1, since a deep filter is still the colour asked for.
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

ChaseLook look_of(Chase chase, const FixtureType& type, const DmxMode& mode, const FixtureState& base, std::size_t k,
                  std::size_t n, double t) {
    ChaseLook look{base, param_bit(Param::Shutter1)};
    FixtureState& s = look.state;
    s.shutter = ShutterMode::open;
    s.strobe_hz = 0.0f;
    if (chase != Chase::wave) {
        s.dimmer = 1.0f;
        look.params |= param_bit(Param::Dimmer);
    }
    const double lag = static_cast<double>(k) / static_cast<double>(n);  // of a period
    switch (chase) {
        case Chase::figure8: {
            const double theta = 2.0 * std::numbers::pi * (t / kFigure8PeriodS - lag);
            s.pan_deg = std::clamp(base.pan_deg + kFigure8PanDeg * float(std::sin(theta)), -type.pan_range_deg / 2.0f,
                                   type.pan_range_deg / 2.0f);
            s.tilt_deg = std::clamp(base.tilt_deg + kFigure8TiltDeg * float(std::sin(2.0 * theta)),
                                    -type.tilt_range_deg / 2.0f, type.tilt_range_deg / 2.0f);
            look.params |= param_bit(Param::Pan) | param_bit(Param::Tilt);
            break;
        }
        case Chase::gobo:
            if (!type.gobo_wheels.empty() && type.gobo_wheels[0].slots.size() > 1) {
                const std::size_t gobos = type.gobo_wheels[0].slots.size() - 1;  // past the open slot
                s.gobos[0].slot = 1 + static_cast<int>(wrap(step_at(t), gobos));
                s.gobos[0].shake_hz = 0.0f;
                look.params |= param_bit(Param::Gobo1);
            }
            break;
        case Chase::color: {
            const glm::vec3 wanted = kPalette[wrap(step_at(t), kPalette.size())];
            if (type.color_wheel && type.color_wheel->slots.size() > 1 && has_channel(mode, Attribute::Color1)) {
                s.color_slot = nearest_slot(*type.color_wheel, wanted);
                s.color = type.color_wheel->slots[static_cast<std::size_t>(s.color_slot)].color;
                look.params |= param_bit(Param::Color);
            } else if (mixes_colour(mode)) {
                s.color_slot = 0;
                s.color = wanted;
                look.params |= param_bit(Param::Color);
            }
            break;
        }
        case Chase::wave: {
            const double theta = 2.0 * std::numbers::pi * (t / kWavePeriodS - lag);
            s.dimmer = float(0.5 + 0.5 * std::sin(theta));
            look.params |= param_bit(Param::Dimmer);
            break;
        }
    }
    look.params &= mode_params(mode);
    return look;
}

}  // namespace

std::optional<Chase> parse_chase(std::string_view name) {
    for (std::size_t i = 0; i < kNames.size(); ++i)
        if (kNames[i] == name) return static_cast<Chase>(i);
    return std::nullopt;
}

std::string_view chase_name(Chase chase) { return kNames[static_cast<std::size_t>(chase)]; }

std::vector<ChaseLook> playback_looks(const Rig& rig, const CueList& list, std::span<const PlaybackEvent> events,
                                      std::span<const FixtureState> base, std::span<const std::size_t> fixtures,
                                      double t, PlaybackState& state) {
    state = evaluate_playback(list, events, base, t);
    const std::vector<FixtureState> states = apply_playback(state, base);
    std::vector<ChaseLook> looks;
    looks.reserve(fixtures.size());
    for (const std::size_t f : fixtures) {
        ChaseLook look{states[f], {}};
        const Fixture& fixture = rig.fixtures[f];
        if (const DmxMode* mode = rig.types[fixture.type].find_mode(fixture.mode)) look.params = mode_params(*mode);
        looks.push_back(look);
    }
    return looks;
}

std::vector<ChaseLook> chase_looks(Chase chase, const Rig& rig, std::span<const FixtureState> base,
                                   std::span<const std::size_t> fixtures, double t) {
    assert(base.size() == rig.fixtures.size());
    std::vector<ChaseLook> looks;
    looks.reserve(fixtures.size());
    for (std::size_t k = 0; k < fixtures.size(); ++k) {
        const Fixture& f = rig.fixtures[fixtures[k]];
        const FixtureType& type = rig.types[f.type];
        const DmxMode* mode = type.find_mode(f.mode);
        if (!mode) {  // validate_patch refuses such a rig; nothing to drive
            looks.push_back({base[fixtures[k]], ParamSet{}});
            continue;
        }
        looks.push_back(look_of(chase, type, *mode, base[fixtures[k]], k, fixtures.size(), t));
    }
    return looks;
}

std::vector<FootprintWrite> chase_writes(const Rig& rig, std::span<const std::size_t> fixtures,
                                         std::span<const ChaseLook> looks, std::size_t max_registers) {
    assert(fixtures.size() == looks.size() && max_registers > 0);
    std::vector<FootprintWrite> writes;
    for (std::size_t k = 0; k < fixtures.size(); ++k) {
        const Fixture& f = rig.fixtures[fixtures[k]];
        const FixtureType& type = rig.types[f.type];
        const DmxMode* mode = type.find_mode(f.mode);
        if (!mode || mode->footprint <= 0 || f.address < 1 || f.address - 1 + mode->footprint > kSlotsPerUniverse)
            continue;
        // Defaults first: encode() leaves a channel alone where no range can show the value.
        std::vector<std::uint8_t> slots(static_cast<std::size_t>(mode->footprint), 0);
        for (const DmxChannel& c : mode->channels) {
            if (c.fine) {
                slots[static_cast<std::size_t>(c.coarse)] = static_cast<std::uint8_t>(c.default_value >> 8);
                slots[static_cast<std::size_t>(*c.fine)] = static_cast<std::uint8_t>(c.default_value & 0xFFu);
            } else {
                slots[static_cast<std::size_t>(c.coarse)] = static_cast<std::uint8_t>(c.default_value);
            }
        }
        // Every parameter, not only the chase's: the footprint is written whole, and the rest
        // of it is to show the fixture's base look, not its channels' defaults.
        encode(type, *mode, looks[k].state, mode_params(*mode), slots);
        for (std::size_t at = 0; at < slots.size(); at += max_registers) {
            const std::size_t count = std::min(max_registers, slots.size() - at);
            FootprintWrite w;
            w.fixture = fixtures[k];
            w.universe = f.universe;
            w.slot = f.address + static_cast<int>(at);
            w.values.assign(slots.begin() + static_cast<std::ptrdiff_t>(at),
                            slots.begin() + static_cast<std::ptrdiff_t>(at + count));
            writes.push_back(std::move(w));
        }
    }
    std::stable_sort(writes.begin(), writes.end(), [](const FootprintWrite& a, const FootprintWrite& b) {
        return a.universe != b.universe ? a.universe < b.universe : a.slot < b.slot;
    });
    return writes;
}

}  // namespace previs::control
