#include "previs/core/body_detail.hpp"

#include <cmath>
#include <limits>

#include "previs/core/units.hpp"

namespace previs {

int circle_segments(float radius_px) {
    for (int n : kCircleSegments)
        // The polygon's edges are nearest the centre halfway along: r cos(pi / n) from it.
        if (radius_px * (1.0f - std::cos(kPi / float(n))) <= 0.5f) return n;
    return kCircleSegments.back();
}

float projected_radius_px(const glm::mat4& view_projection, float viewport_height_px, glm::vec3 centre, float radius) {
    const glm::vec4 row_y{view_projection[0][1], view_projection[1][1], view_projection[2][1], view_projection[3][1]};
    const glm::vec4 row_w{view_projection[0][3], view_projection[1][3], view_projection[2][3], view_projection[3][3]};
    const float w = glm::dot(row_w, glm::vec4(centre, 1.0f));  // the distance along the view axis
    if (w <= radius) return std::numeric_limits<float>::infinity();
    // The y row's length is the projection's vertical scale (the view's rows are unit vectors).
    return radius * glm::length(glm::vec3(row_y)) / w * 0.5f * viewport_height_px;
}

bool sphere_in_view(const glm::mat4& view_projection, glm::vec3 centre, float radius) {
    const glm::mat4 rows = glm::transpose(view_projection);
    // The planes w + x, w - x, w + y, ... (Gribb and Hartmann), each >= 0 inside.
    for (int axis = 0; axis < 3; ++axis) {
        for (float side : {1.0f, -1.0f}) {
            const glm::vec4 plane = rows[3] + side * rows[axis];
            const float distance = glm::dot(plane, glm::vec4(centre, 1.0f)) / glm::length(glm::vec3(plane));
            if (distance < -radius) return false;
        }
    }
    return true;
}

}  // namespace previs
