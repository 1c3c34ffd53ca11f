// Spreading one thing over an ordered selection, as consoles fan and align: values from a first
// to a last (a fan), and per-fixture focus points along a line or over an area. Pure functions of
// the member count: the selection's order says which member takes which.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace previs {

// How a fan spreads `from`..`to` over the members:
//   linear: `from` at the first, `to` at the last, evenly between;
//   centre: from the centre out: `from` at the centre, `to` at both ends, by distance from the
//           centre (an odd count's middle member takes `from` exactly);
//   mirror: each half fans from its end inwards: `from` at both ends, `to` in the middle (an even
//           count's two middle members both take `to`).
enum class FanShape : std::uint8_t { linear, centre, mirror };

// The fan's value for each of `count` members, in order; one member takes `from`.
std::vector<float> fan_values(std::size_t count, float from, float to, FanShape shape);

// `count` points evenly along the line from `a` to `b`, both ends included (one: the middle).
std::vector<glm::vec3> points_along_line(std::size_t count, const glm::vec3& a, const glm::vec3& b);

// `count` points on a grid over the rectangle with opposite corners `a` and `b` (its sides along
// X and Y; Z goes from a.z to b.z along Y): columns = ceil(sqrt(count)), rows = as many as it
// takes, each point at the centre of its grid cell, row by row from `a`'s corner.
std::vector<glm::vec3> points_over_area(std::size_t count, const glm::vec3& a, const glm::vec3& b);

}  // namespace previs
