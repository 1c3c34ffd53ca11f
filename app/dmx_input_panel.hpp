// The window's Network section, its Art-Net and sACN part beside the Modbus peers: what is
// listened for, each source (its name, protocol, universe, priority, packets per second and the
// time since its last packet; its address on hover) and what was refused or ignored, by kind.
#pragma once

#include "previs/control/net_input.hpp"

namespace previs::app {

// `input` null: neither protocol was asked for.
void dmx_input_section(const control::NetInput* input);

}  // namespace previs::app
