// The window's free camera: orbits a target, pans and dollies with the mouse, and jumps to the
// venue's named cameras. It produces an ordinary Camera for the renderer.
#pragma once

#include <glm/glm.hpp>

#include "previs/core/camera.hpp"

namespace previs {

struct OrbitCamera {
    glm::vec3 target{0.0f, 0.0f, 1.0f};
    float distance = 15.0f;
    float yaw_deg = -90.0f;   // azimuth of the eye around the target, from +X
    float pitch_deg = 20.0f;  // elevation of the eye above the target
    float fov_deg = 45.0f;

    static OrbitCamera from(const Camera& camera);
    Camera camera() const;

    void orbit(float dx_deg, float dy_deg);
    void pan(float dx, float dy);  // in units of the distance
    void dolly(float steps);       // > 0 moves closer
};

}  // namespace previs
