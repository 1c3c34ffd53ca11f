// A named viewpoint on the venue (front of house, side, top...): the camera that draws.
#pragma once

#include <glm/glm.hpp>
#include <string>

#include "previs/core/bounds.hpp"

namespace previs {

struct Camera {
    std::string name;
    glm::vec3 position{0.0f, -15.0f, 5.0f};
    glm::vec3 target{0.0f, 0.0f, 1.0f};
    float fov_deg = 45.0f;  // vertical

    bool operator==(const Camera&) const = default;
};

// World Z is up; a camera looking straight down uses +Y as its up instead.
glm::mat4 camera_view(const Camera& camera);
glm::mat4 camera_projection(const Camera& camera, float aspect, const Aabb& bounds);

}  // namespace previs
