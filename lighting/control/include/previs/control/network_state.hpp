// The stage following the network: each fixture's state decoded from its universe's slots.
#pragma once

#include <span>

#include "previs/core/dmx.hpp"
#include "previs/core/rig.hpp"

namespace previs::control {

// Fixtures patched in a universe that has had a write (Universe::updated set) take the state
// decode() gives from their slots, starting from `base` (the show's look) for what the mode
// lacks; the others keep `base`. `states` and `base` hold one entry per rig fixture.
void apply_universes(const Rig& rig, std::span<const Universe> universes,
                     std::span<const FixtureState> base, std::span<FixtureState> states);

}  // namespace previs::control
