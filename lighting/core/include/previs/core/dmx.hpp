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

// The fixture's physical state from its slots. Attributes the mode lacks keep `defaults`.
FixtureState decode(const FixtureType& type, const DmxMode& mode,
                    std::span<const std::uint8_t> footprint, const FixtureState& defaults = {});

}  // namespace previs
