#include "previs/core/camera.hpp"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "previs/core/projector.hpp"
#include "previs/core/units.hpp"

namespace previs {

glm::mat4 camera_view(const Camera& c) {
    const glm::vec3 forward = glm::normalize(c.target - c.position);
    const bool vertical = std::abs(forward.z) > 0.999f;
    const glm::vec3 up = vertical ? glm::vec3(0, 1, 0) : glm::vec3(0, 0, 1);
    return glm::lookAt(c.position, c.target, up);
}

glm::mat4 camera_projection(const Camera& c, float aspect, const Aabb& bounds) {
    const glm::vec3 forward = glm::normalize(c.target - c.position);
    const ClipRange r = clip_range(c.position, forward, bounds);
    return glm::perspective(radians(c.fov_deg), aspect, r.near, r.far);
}

}  // namespace previs
