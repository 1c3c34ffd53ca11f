#include "previs/core/lens_glow.hpp"

#include <algorithm>
#include <cmath>

#include "previs/core/photometry.hpp"
#include "previs/core/projector.hpp"
#include "previs/core/units.hpp"

namespace previs {

glm::vec3 lens_luminance(const Spot& spot, float lens_radius_m, const glm::vec3& eye) {
    const glm::vec3 axis = -glm::normalize(glm::vec3(head_transform(spot)[2]));
    const glm::vec3 to_eye = eye - spot.position;
    const float distance = glm::length(to_eye);
    if (!(distance > 0.0f) || !(lens_radius_m > 0.0f)) return glm::vec3(0.0f);
    const float cos_theta = glm::dot(axis, to_eye) / distance;
    if (cos_theta <= 0.0f) return glm::vec3(0.0f);
    const double theta = std::acos(std::min(double(cos_theta), 1.0));
    const BeamProfile profile = beam_profile({spot.beam_angle_deg, spot.field_angle_deg});
    const auto intensity = float(spot.candela * spot.intensity * relative_intensity(profile, theta));
    // The disc is seen foreshortened by cos theta; near edge-on the profile has long reached 0
    // (its cutoff is at most 85 degrees), so the floor only keeps the division finite.
    const float seen_area = kPi * lens_radius_m * lens_radius_m * std::max(cos_theta, 0.05f);
    return spot.color * (intensity / seen_area);
}

}  // namespace previs
