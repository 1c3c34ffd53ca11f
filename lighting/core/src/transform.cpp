#include "previs/core/transform.hpp"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "previs/core/units.hpp"

namespace previs {

glm::mat3 euler_rotation(const glm::vec3& r) {
    glm::mat4 m(1.0f);
    m = glm::rotate(m, radians(r.z), glm::vec3(0, 0, 1));
    m = glm::rotate(m, radians(r.y), glm::vec3(0, 1, 0));
    m = glm::rotate(m, radians(r.x), glm::vec3(1, 0, 0));
    return glm::mat3(m);
}

glm::vec3 euler_deg(const glm::mat3& r) {
    // Rz * Ry * Rx has, in row 2, (-sin y, cos y sin x, cos y cos x) and, in column 0,
    // (cos z cos y, sin z cos y, -sin y). glm indexes [column][row].
    const float sin_y = glm::clamp(-r[0][2], -1.0f, 1.0f);
    const float y = std::asin(sin_y);
    if (std::abs(sin_y) > 0.99999f) {
        // Gimbal lock: only z - x (or z + x) is defined. With x = 0, column 1 is (-sin z, cos z, 0).
        return {0.0f, degrees(y), degrees(std::atan2(-r[1][0], r[1][1]))};
    }
    return {degrees(std::atan2(r[1][2], r[2][2])), degrees(y), degrees(std::atan2(r[0][1], r[0][0]))};
}

glm::mat4 Transform::matrix() const {
    glm::mat4 m = glm::mat4(euler_rotation(rotation_deg));
    m[3] = glm::vec4(position, 1.0f);
    return glm::scale(m, scale);
}

}  // namespace previs
