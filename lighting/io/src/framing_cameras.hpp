// Cameras for a venue whose file has none (an MVR): "foh" from the audience (towards +Y), "top"
// from above and "side" from stage right, each aimed at the rig's centre and as far from it as
// frames the rig, but inside the venue where the venue encloses the rig (a room seen from outside
// is its walls), the field of view then widened to frame it.
#pragma once

#include <vector>

#include "previs/core/bounds.hpp"
#include "previs/core/camera.hpp"

namespace previs::io {

// `rig`: the fixtures and where they point; empty: the venue is framed instead.
std::vector<Camera> framing_cameras(const Aabb& venue, const Aabb& rig);

}  // namespace previs::io
