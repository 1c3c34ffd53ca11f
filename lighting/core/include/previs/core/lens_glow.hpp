// A lens as a camera sees it: a disc of the type's lens size glowing with the light the beam sends
// towards the eye, so that a lens looking into the camera is as bright as its luminous intensity
// over its area makes it (a million cd/m^2 and more for a spot at full), and one seen from the
// side is dark. The renderer draws the disc with this luminance; its glare does the rest.
#pragma once

#include <glm/glm.hpp>

#include "previs/core/spot.hpp"

namespace previs {

// The luminance (cd/m^2, per linear RGB channel) of `spot`'s lens, a disc of `lens_radius_m` at
// spot.position facing along the beam, seen from `eye`: I(theta) / (pi r^2 cos theta), I(theta)
// the beam's intensity towards the eye (candela, dimmer, filter and the profile of its beam and
// field angles), theta the eye's angle from the beam's axis. 0 behind the lens.
glm::vec3 lens_luminance(const Spot& spot, float lens_radius_m, const glm::vec3& eye);

}  // namespace previs
