#include "previs/control/chase.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>

#include "previs/core/dmx.hpp"
#include "previs/core/effect.hpp"

namespace previs::control {

namespace {

constexpr std::array<std::string_view, 4> kNames{"figure8", "gobo", "color", "wave"};

// Saturated linear colours, in hue order so that each step is a clear change.
const std::vector<glm::vec3> kPalette{
    {1.0f, 0.0f, 0.0f}, {1.0f, 1.0f, 0.0f}, {0.0f, 1.0f, 0.0f},
    {0.0f, 1.0f, 1.0f}, {0.0f, 0.0f, 1.0f}, {1.0f, 0.0f, 1.0f},
};
constexpr int kGobos = 8;  // the gobo chase's steps: slots 1-8, wrapping on a wheel of fewer

// The chase as an effect of the engine (effect.hpp) on `fixtures`, in their order.
Effect chase_effect(Chase chase, std::span<const std::size_t> fixtures) {
    Effect e;
    e.number = static_cast<int>(chase) + 1;
    e.name = std::string(chase_name(chase));
    for (const std::size_t f : fixtures) e.members.push_back({f, std::nullopt});
    switch (chase) {
        case Chase::figure8:
            e.shape = Shape::figure8;
            e.size = kFigure8PanDeg;
            e.height = kFigure8TiltDeg;
            e.rate_hz = 1.0 / kFigure8PeriodS;
            e.spread_deg = 360.0;  // fixture k of n a k/n period behind
            break;
        case Chase::gobo:
            e.param = Param::Gobo1;
            e.waveform = Waveform::steps;
            for (int slot = 1; slot <= kGobos; ++slot) e.steps.push_back(float(slot));
            e.rate_hz = 1.0 / (kChaseStepS * kGobos);
            break;
        case Chase::color:
            e.param = Param::Color;
            e.waveform = Waveform::steps;
            e.colours = kPalette;
            e.rate_hz = 1.0 / (kChaseStepS * double(kPalette.size()));
            break;
        case Chase::wave:
            e.param = Param::Dimmer;
            e.waveform = Waveform::sine;
            e.size = 0.5f;  // about the 0.5 the chase sets underneath
            e.rate_hz = 1.0 / kWavePeriodS;
            e.spread_deg = 360.0;
            break;
    }
    return e;
}

// What the chase sets underneath its effect: the shutter open, the dimmer at full (the wave's
// centre at half), and for the gobo chase the gobo's shake stopped.
ParamSet set_underneath(Chase chase, FixtureState& s) {
    s.shutter = ShutterMode::open;
    s.strobe_hz = 0.0f;
    s.dimmer = chase == Chase::wave ? 0.5f : 1.0f;
    if (chase == Chase::gobo) s.gobos[0].shake_hz = 0.0f;
    return param_bit(Param::Shutter1) | param_bit(Param::Dimmer);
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
    apply_effects(rig, state.effects, {t, std::nullopt}, state.values, state.params);  // as FrameStep does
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
    std::vector<FixtureState> states(base.begin(), base.end());
    std::vector<ParamSet> params(states.size());
    for (const std::size_t f : fixtures) params[f] = set_underneath(chase, states[f]);
    apply_effect(rig, {chase_effect(chase, fixtures), 0.0, std::nullopt, std::nullopt}, {t, std::nullopt}, states,
                 params);
    std::vector<ChaseLook> looks;
    looks.reserve(fixtures.size());
    for (const std::size_t f : fixtures) {
        const Fixture& fixture = rig.fixtures[f];
        const DmxMode* mode = rig.types[fixture.type].find_mode(fixture.mode);
        if (!mode) {  // validate_patch refuses such a rig; nothing to drive
            looks.push_back({base[f], ParamSet{}});
            continue;
        }
        looks.push_back({states[f], params[f] & mode_params(*mode)});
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
