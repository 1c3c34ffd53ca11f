#include "previs/core/orbit_camera.hpp"

#include <algorithm>
#include <cmath>

#include "previs/core/units.hpp"

namespace previs {

namespace {
glm::vec3 eye_direction(float yaw_deg, float pitch_deg) {
    const float yaw = radians(yaw_deg), pitch = radians(pitch_deg);
    return {std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw), std::sin(pitch)};
}
}  // namespace

OrbitCamera OrbitCamera::from(const Camera& c) {
    OrbitCamera o;
    const glm::vec3 offset = c.position - c.target;
    o.target = c.target;
    o.distance = glm::length(offset);
    const glm::vec3 d = offset / o.distance;
    o.pitch_deg = degrees(std::asin(std::clamp(d.z, -1.0f, 1.0f)));
    o.yaw_deg = degrees(std::atan2(d.y, d.x));
    o.fov_deg = c.fov_deg;
    return o;
}

Camera OrbitCamera::camera() const {
    Camera c;
    c.name = "orbit";
    c.target = target;
    c.position = target + distance * eye_direction(yaw_deg, pitch_deg);
    c.fov_deg = fov_deg;
    return c;
}

void OrbitCamera::orbit(float dx_deg, float dy_deg) {
    yaw_deg -= dx_deg;
    pitch_deg = std::clamp(pitch_deg + dy_deg, -89.0f, 89.0f);
}

void OrbitCamera::pan(float dx, float dy) {
    const glm::vec3 forward = -eye_direction(yaw_deg, pitch_deg);
    const glm::vec3 right = glm::normalize(glm::cross(forward, glm::vec3(0, 0, 1)));
    const glm::vec3 up = glm::cross(right, forward);
    target += distance * (-dx * right + dy * up);
}

void OrbitCamera::dolly(float steps) { distance = std::clamp(distance * std::pow(0.9f, steps), 0.5f, 200.0f); }

}  // namespace previs
