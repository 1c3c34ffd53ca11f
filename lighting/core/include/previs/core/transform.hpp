// Placement of an object or a fixture: position in metres, rotation as Euler angles in degrees
// (applied X, then Y, then Z about the world axes), scale.
#pragma once

#include <glm/glm.hpp>

namespace previs {

struct Transform {
    glm::vec3 position{0.0f};
    glm::vec3 rotation_deg{0.0f};
    glm::vec3 scale{1.0f};

    glm::mat4 matrix() const;
};

// Rotation of Euler angles in degrees: Rz * Ry * Rx.
glm::mat3 euler_rotation(const glm::vec3& rotation_deg);
// The inverse for a rotation matrix (orthonormal, determinant 1): Euler angles in degrees, X and
// Z in (-180, 180], Y in [-90, 90], so that euler_rotation gives `rotation` back. At Y = +-90
// (gimbal lock) X and Z turn about one axis: X is taken as 0.
glm::vec3 euler_deg(const glm::mat3& rotation);

}  // namespace previs
