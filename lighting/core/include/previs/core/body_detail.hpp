// How finely a fixture's body is drawn, from what it covers on screen, and whether it can be on
// screen at all. A CPU rasteriser pays for every triangle, however few pixels it covers, and a
// rig of hundreds of heads is hundreds of small bodies: each gets the fewest triangles that look
// the same as more would, and a body outside the view gets none.
#pragma once

#include <array>
#include <glm/glm.hpp>

namespace previs {

// The polygons a round part may be drawn as, in sides.
inline constexpr std::array<int, 6> kCircleSegments{6, 8, 12, 16, 24, 32};

// Sides for a circle of `radius_px` pixels on screen: the fewest of kCircleSegments whose
// polygon stays within half a pixel of the circle (where a pixel's centre is in or out of it
// the same), the most where none does.
int circle_segments(float radius_px);

// The radius in pixels of a sphere's image at `centre` under `view_projection` (a perspective
// camera's), for a viewport `viewport_height_px` tall; infinite when the camera is inside the
// sphere or beside it (nothing smaller would do).
float projected_radius_px(const glm::mat4& view_projection, float viewport_height_px, glm::vec3 centre, float radius);

// False only when the sphere lies wholly outside one of the view frustum's six planes.
bool sphere_in_view(const glm::mat4& view_projection, glm::vec3 centre, float radius);

}  // namespace previs
