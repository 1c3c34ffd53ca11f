// The network as a source of the stage: each fixture's state decoded from its universe's slots.
#pragma once

#include <span>

#include "previs/core/dmx.hpp"
#include "previs/core/rig.hpp"
#include "previs/core/stage.hpp"

namespace previs::control {

// Every fixture patched in a universe that has had a write (Universe::updated set) gets, as the
// network source, the parameters its mode drives, decoded from its slots, at the universe's
// update time. Fixtures of unwritten universes are left alone. Calling it again with the same
// universes changes nothing.
void follow_network(const Rig& rig, std::span<const Universe> universes, Stage& stage);

}  // namespace previs::control
