#include "previs/core/transform.hpp"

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

glm::mat4 Transform::matrix() const {
    glm::mat4 m = glm::mat4(euler_rotation(rotation_deg));
    m[3] = glm::vec4(position, 1.0f);
    return glm::scale(m, scale);
}

}  // namespace previs
