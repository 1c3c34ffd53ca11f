// A gobo spot in physical units: what a lighting designer sets, and what the DMX rig will map to.
#pragma once

#include <glm/glm.hpp>
#include <string>

namespace previs {

struct Spot {
    std::string name;
    glm::vec3 position{0.0f};       // lens centre, metres
    glm::vec3 mounting_deg{0.0f};   // Euler XYZ of the base; 0 = hung, beam down at pan = tilt = 0
    float pan_deg = 0.0f;           // about the base's Z axis
    float tilt_deg = 0.0f;          // about the yoke's X axis
    float beam_angle_deg = 25.0f;   // full angle, in (0, 180)
    std::string gobo = "open";      // gobo name (gobos/NAME.png) or image path
    glm::vec3 color{1.0f};          // linear RGB filter, 0..1
    float intensity = 1.0f;         // dimmer, 0..1
    float candela = 20000.0f;       // luminous intensity on the beam axis at full
    float edge_softness = 0.15f;    // part of the half-angle over which the cone fades, 0..1
};

}  // namespace previs
