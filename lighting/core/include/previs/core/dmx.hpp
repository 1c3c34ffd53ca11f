// DMX as OLA models it: a universe is 512 slots plus the time of its last update and a
// priority. Decoding turns a patched fixture's slots into its physical state through its mode.
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <span>

#include "previs/core/fixture_state.hpp"
#include "previs/core/fixture_type.hpp"

namespace previs {

inline constexpr int kSlotsPerUniverse = 512;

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
// (only if the mode has a ColorAdd channel; a missing emitter is then dark) x cto_filter(CTO).
// A gobo wheel's spin range overrides its rotate channel's spin.
FixtureState decode(const FixtureType& type, const DmxMode& mode,
                    std::span<const std::uint8_t> footprint, const FixtureState& defaults = {});

}  // namespace previs
