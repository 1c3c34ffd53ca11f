// Cameras for a venue whose file has none (an MVR): "foh" from the audience (towards +Y), "top"
// from above and "side" from stage right, each aimed at the rig and as far from it as frames it,
// but short of the first surface of the venue behind it (a room's wall or ceiling: seen from
// outside, a room is its walls), the field of view then widened to frame the rig.
#pragma once

#include <vector>

#include "previs/core/bounds.hpp"
#include "previs/core/camera.hpp"
#include "previs/core/show.hpp"

namespace previs::io {

// `rig`: the fixtures and where they point; empty: the venue is framed instead.
std::vector<Camera> framing_cameras(const Venue& venue, const Aabb& rig);

}  // namespace previs::io
