// Rays into the venue, for the window's "aim at the point I click" and fixture picking.
#pragma once

#include <glm/glm.hpp>
#include <optional>

#include "previs/core/camera.hpp"
#include "previs/core/show.hpp"

namespace previs {

struct Ray {
    glm::vec3 origin;
    glm::vec3 direction;  // unit
};

// The ray through a point of the picture: ndc in [-1, 1]^2, +y up.
Ray camera_ray(const Camera& camera, float aspect, glm::vec2 ndc);

struct RayHit {
    float distance = 0.0f;
    glm::vec3 point{0.0f};
    std::size_t object = 0;  // index into Venue::objects
};

// The nearest venue surface the ray meets (both sides of every triangle count).
std::optional<RayHit> raycast(const Venue& venue, const Ray& ray);

// Distance along the ray to the sphere, if it meets it.
std::optional<float> ray_sphere(const Ray& ray, const glm::vec3& centre, float radius);

}  // namespace previs
