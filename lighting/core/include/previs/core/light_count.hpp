// How many lights a show may have: the renderer's buffers grow with the rig up to kMaxLights, and
// a show file, an MVR or a rig edit past it is refused with one line before anything is drawn
// (docs/show-format.md, "Limits"). A light is a spot the renderer draws.
#pragma once

#include <cstddef>

#include "previs/core/result.hpp"
#include "previs/core/rig.hpp"

namespace previs {

inline constexpr std::size_t kMaxLights = 16384;

// The spots frame_spots makes of `rig` (show.hpp): one per cell of every fixture (one for a type
// without cells, a hazer's dark one included). Every fixture makes at least one, so a file of more
// fixtures than kMaxLights can be refused before they are read, and the whole count checked once
// their types are known.
std::size_t light_count(const Rig& rig);

// "16385 lights, more than the 16384 a show may have" past kMaxLights.
Result<void> check_light_count(std::size_t lights);

}  // namespace previs
