// DMX as OLA models it: a universe is 512 slots plus the time of its last update and a
// priority. Decoding turns a patched fixture's slots into its physical state through its mode;
// encoding is its inverse, for a console that drives fixtures by their physical values.
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <span>

#include "previs/core/fixture_state.hpp"
#include "previs/core/fixture_type.hpp"
#include "previs/core/param.hpp"

namespace previs {

inline constexpr int kSlotsPerUniverse = 512;
// A full universe refreshes about 44 times a second (DMX512 at 250 kbit/s): the consoles' rate.
inline constexpr int kDmxRefreshHz = 44;

struct Universe {
    std::array<std::uint8_t, kSlotsPerUniverse> slots{};
    std::chrono::steady_clock::time_point updated{};
    int priority = 100;
};

// A channel's raw value: coarse, or coarse * 256 + fine. `footprint` holds the fixture's slots
// from its start address.
std::uint32_t channel_value(const DmxChannel& channel, std::span<const std::uint8_t> footprint);

// The linear filter of a CTO at `amount` 0..1: white at 0, a full (about 3200 K) CTO at 1.
glm::vec3 cto_filter(float amount);

// The fixture's physical state from its slots. Attributes the mode lacks, and channels whose
// value lies in none of their ranges, keep `defaults`. A mode with any colour channel (Color1,
// ColorSub_*, ColorAdd_*, CTO) recomposes `color` as colour wheel slot x (1 - CMY) x RGB levels
// (only if the mode has a ColorAdd channel; a missing emitter is then dark; a white emitter adds
// its level to each of R, G and B, the sum held at 1) x cto_filter(CTO).
// A gobo wheel's spin range overrides its rotate channel's spin. Haze1 and Fan1 give a hazer's
// haze_output and fan, held in [0, 1].
FixtureState decode(const FixtureType& type, const DmxMode& mode, std::span<const std::uint8_t> footprint,
                    const FixtureState& defaults = {});

// The inverse of decode() for `params`: each channel of `mode` that drives one of them gets the
// value (coarse, and fine for 16 bits) that decode() turns back into `state`'s, to the nearest
// DMX step. A value outside every range of its kind takes the nearest range end; an indexed
// rotation is taken modulo 360 first. Wheel slots, open and closed take the channel's default
// where it selects them, else the middle of the first range that does. Colour becomes the
// colour wheel's slot `color_slot` times CMY (1 - colour / wheel colour) or, in a mode with
// ColorAdd channels, those emitter levels (a white emitter takes the part the three share), with
// CTO at 0. A gobo wheel whose mode has no spinning rotate channel carries the spin instead of
// the slot. Channels of other parameters keep their values in `footprint`.
void encode(const FixtureType& type, const DmxMode& mode, const FixtureState& state, ParamSet params,
            std::span<std::uint8_t> footprint);

}  // namespace previs
