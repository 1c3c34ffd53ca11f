// Pointing moving heads: pan and tilt that put the beam axis through a target, and movement
// that follows the targets no faster than the fixture can.
#pragma once

#include <optional>

#include "previs/core/fixture_type.hpp"
#include "previs/core/rig.hpp"

namespace previs {

struct PanTilt {
    float pan_deg = 0.0f;
    float tilt_deg = 0.0f;
};

// Pan and tilt within the type's ranges whose beam axis passes through `target`; of all such
// solutions the one nearest `current`. nullopt if the ranges allow none (or target = lens).
std::optional<PanTilt> aim_at(const Fixture& fixture, const FixtureType& type, const glm::vec3& target,
                              const PanTilt& current);

// Moves `current` towards `target` by at most the type's max speeds over `dt_s` seconds.
PanTilt follow(const PanTilt& current, const PanTilt& target, const FixtureType& type, float dt_s);

}  // namespace previs
