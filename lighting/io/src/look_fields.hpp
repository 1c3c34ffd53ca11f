// The names of a look's fields in a show file (docs/show-format.md, Rig), shared by the reader
// (show_file.cpp) and the writer (show_writer.cpp) so that both spell them alike.
#pragma once

#include <array>
#include <utility>

#include "previs/core/fixture_state.hpp"

namespace previs::io {

// Per gobo wheel: the slot, the indexed rotation, the spin and the shake.
inline constexpr std::array<std::array<const char*, 4>, 2> kGoboKeys{{
    {"gobo1", "gobo1_rotation", "gobo1_spin_rpm", "gobo1_shake_hz"},
    {"gobo2", "gobo2_rotation", "gobo2_spin_rpm", "gobo2_shake_hz"},
}};
inline constexpr std::array<const char*, 2> kGoboWheelNames{"first gobo wheel", "second gobo wheel"};
inline constexpr std::array<const char*, 3> kPrismKeys{"prism", "prism_rotation", "prism_spin_rpm"};

// A hazer's output and fan (a type with a "haze" figure only).
inline constexpr std::array<const char*, 2> kHazerKeys{"haze_output", "fan"};

inline constexpr std::array<std::pair<const char*, ShutterMode>, 3> kShutterNames{{
    {"open", ShutterMode::open},
    {"closed", ShutterMode::closed},
    {"strobe", ShutterMode::strobe},
}};

}  // namespace previs::io
