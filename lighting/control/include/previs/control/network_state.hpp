// The network as a source of the stage: each fixture's state decoded from its universe's slots,
// and the coils that drive cue playback.
#pragma once

#include <span>
#include <vector>

#include "previs/control/modbus_protocol.hpp"
#include "previs/core/dmx.hpp"
#include "previs/core/playback.hpp"
#include "previs/core/rig.hpp"
#include "previs/core/stage.hpp"

namespace previs::control {

// Every fixture patched in a universe that has had a write (Universe::updated set) gets, as the
// network source, the parameters its mode drives, decoded from its slots, at the universe's
// update time. Fixtures of unwritten universes are left alone. Calling it again with the same
// universes changes nothing.
void follow_network(const Rig& rig, std::span<const Universe> universes, Stage& stage);

// The network's universes from its two inputs (the Modbus server, Art-Net and sACN), one source of
// the stage: per universe the one written last, as if one console had written both. Universe u at
// index u - 1 of each; the result is as long as the longer.
std::vector<Universe> latest_universes(std::span<const Universe> a, std::span<const Universe> b);

// The GO, BACK and RELEASE coils as cue playback events at `t`; SNAPSHOT is not playback's and
// changes nothing.
void press_playback(Playback& playback, Coil coil, double t);

}  // namespace previs::control
