// One light as the renderer draws it at one instant, in physical units: made from a rig fixture,
// its type and its state by fixture_spot (frame_spots, show.hpp, one per cell each frame);
// the show holds fixtures and their states, not spots.
#pragma once

#include <glm/glm.hpp>
#include <cstddef>
#include <optional>
#include <string>

#include "previs/core/fixture_model.hpp"

namespace previs {

// What a moving head's optics add to a plain gobo spot, as they are at one instant: rotations
// already include spin and shake at that time (the renderer knows no clock).
struct SpotOptics {
    float gobo_rotation_deg = 0.0f;    // the first gobo, counter-clockwise as seen from the lens
    std::optional<std::size_t> gobo2;  // a second wheel's gobo stacked on the first (Show::gobos)
    float gobo2_rotation_deg = 0.0f;
    int prism_facets = 0;       // 0 = no prism; else this many copies of the gobo
    bool prism_linear = false;  // copies in a row instead of around a circle
    float prism_rotation_deg = 0.0f;
    float iris = 1.0f;  // 1 = open; the aperture's radius as part of the gobo's
    float blur = 0.0f;  // 0 = sharp; from focus and frost, 0..1

    bool operator==(const SpotOptics&) const = default;
};

struct Spot {
    std::string name;
    glm::vec3 position{0.0f};      // lens centre, metres
    glm::vec3 mounting_deg{0.0f};  // Euler XYZ of the base; 0 = hung, beam down at pan = tilt = 0
    float pan_deg = 0.0f;          // about the base's Z axis
    float tilt_deg = 0.0f;         // about the yoke's X axis
    // The beam's axes in the head's frame: a cell of a multi-cell fixture turned as its file says
    // (cell_spots). Identity: the beam along the head's -Z.
    glm::mat3 beam_turn{1.0f};
    float beam_angle_deg = 25.0f;   // full angle at 50 % of the peak intensity (photometry.hpp)
    float field_angle_deg = 27.0f;  // full angle at 10 %; the frustum spans the profile's cutoff
    std::string gobo = "open";      // gobo name (gobos/NAME.png) or image path
    std::size_t gobo_index = 0;     // the gobo's image in Show::gobos
    glm::vec3 color{1.0f};          // linear RGB filter, 0..1
    float intensity = 1.0f;         // dimmer, 0..1
    float candela = 20000.0f;       // luminous intensity on the beam axis at full
    SpotOptics optics;
    glm::vec3 body_size{0.35f, 0.3f, 0.5f};  // base width, depth, total height (m); 0 = no body
    // The body is one box of body_size centred on `position` (a fixture without a lens, such as a
    // hazer), not a base, a yoke and a head.
    bool body_is_box = false;
    // A type's own body (GDTF models), drawn turned by pan and tilt about `pivot`; `position`, the
    // lens, is then ahead of the pivot along the head. None: the simple body around `position`.
    SharedFixtureModel model;
    glm::vec3 pivot{0.0f};

    bool operator==(const Spot&) const = default;
};

}  // namespace previs
