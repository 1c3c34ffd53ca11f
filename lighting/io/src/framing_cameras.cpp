#include "framing_cameras.hpp"

#include <algorithm>
#include <cmath>

#include "previs/core/units.hpp"

namespace previs::io {

namespace {

constexpr float kMaxFovDeg = 100.0f;

// The camera looking along `direction` at the middle of `framed`, inside `venue` along every
// axis on which the venue reaches past the framed box on both sides.
Camera framing(const char* name, glm::vec3 direction, float fov_deg, const Aabb& venue, const Aabb& framed) {
    direction = glm::normalize(direction);
    const glm::vec3 target = framed.center();
    const float radius = std::max(0.5f * glm::length(framed.max - framed.min), 1.0f) * 1.1f;
    glm::vec3 position = target - direction * (radius / std::tan(0.5f * radians(fov_deg)));
    for (int axis = 0; axis < 3; ++axis) {
        if (venue.min[axis] < framed.min[axis] && venue.max[axis] > framed.max[axis]) {
            const float margin = 0.02f * (venue.max[axis] - venue.min[axis]);
            position[axis] = std::clamp(position[axis], venue.min[axis] + margin, venue.max[axis] - margin);
        }
    }
    const float distance = glm::length(target - position);
    const float fits = degrees(2.0f * std::atan(radius / std::max(distance, 0.1f)));
    return Camera{name, position, target, std::clamp(fits, fov_deg, kMaxFovDeg)};
}

}  // namespace

std::vector<Camera> framing_cameras(const Aabb& venue, const Aabb& rig) {
    const Aabb& framed = rig.empty() ? venue : rig;
    return {framing("foh", {0.0f, 1.0f, -0.25f}, 42.0f, venue, framed),
            framing("top", {0.0f, 0.0f, -1.0f}, 40.0f, venue, framed),
            framing("side", {-1.0f, 0.0f, -0.25f}, 50.0f, venue, framed)};
}

}  // namespace previs::io
