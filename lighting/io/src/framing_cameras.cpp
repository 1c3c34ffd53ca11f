#include "framing_cameras.hpp"

#include <algorithm>
#include <cmath>

#include "previs/core/raycast.hpp"
#include "previs/core/units.hpp"

namespace previs::io {

namespace {

constexpr float kMaxFovDeg = 100.0f;
// How far short of the surface behind it a camera stops, as a part of the way there.
constexpr float kShortOfSurface = 0.95f;

// The camera looking along `direction` at `target`, framing a sphere of `radius` about it.
Camera framing(const char* name, glm::vec3 direction, float fov_deg, const Venue& venue, const glm::vec3& target,
               float radius) {
    direction = glm::normalize(direction);
    float distance = radius / std::tan(0.5f * radians(fov_deg));
    if (const auto behind = raycast(venue, Ray{target, -direction}))
        distance = std::min(distance, std::max(behind->distance * kShortOfSurface, 0.1f));
    const float fits = degrees(2.0f * std::atan(radius / distance));
    return Camera{name, target - direction * distance, target, std::clamp(fits, fov_deg, kMaxFovDeg)};
}

}  // namespace

std::vector<Camera> framing_cameras(const Venue& venue, const Aabb& rig) {
    const Aabb framed = rig.empty() ? venue.bounds() : rig;
    const glm::vec3 centre = framed.center();
    const float radius = std::max(0.5f * glm::length(framed.max - framed.min), 1.0f) * 1.1f;
    // From above, the floor of what is framed (where the rig's light lands) is what to see.
    const glm::vec3 floor{centre.x, centre.y, framed.min.z};
    return {framing("foh", {0.0f, 1.0f, -0.25f}, 42.0f, venue, centre, radius),
            framing("top", {0.0f, 0.0f, -1.0f}, 40.0f, venue, floor, radius),
            framing("side", {-1.0f, 0.0f, -0.25f}, 50.0f, venue, centre, radius)};
}

}  // namespace previs::io
