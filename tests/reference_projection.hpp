// An independent CPU model of a gobo spot, for tests: the head's axes from quaternions, and the
// gobo coordinate of a point as the ray from the point to the lens intersected with the image
// plane one metre in front of it (not the projector matrices previs::core computes).
#pragma once

#include <cmath>
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "previs/core/image.hpp"
#include "previs/core/spot.hpp"

namespace previs::test {

struct HeadAxes {
    glm::dvec3 right, up, beam;  // head +X, +Y, -Z in world space
};

inline HeadAxes reference_axes(const Spot& s) {
    const auto axis_angle = [](double deg, glm::dvec3 axis) {
        return glm::angleAxis(glm::radians(deg), axis);
    };
    const glm::dquat mounting = axis_angle(s.mounting_deg.z, {0, 0, 1}) *
                                axis_angle(s.mounting_deg.y, {0, 1, 0}) *
                                axis_angle(s.mounting_deg.x, {1, 0, 0});
    const glm::dquat q = mounting * axis_angle(s.pan_deg, {0, 0, 1}) * axis_angle(s.tilt_deg, {1, 0, 0});
    return {q * glm::dvec3(1, 0, 0), q * glm::dvec3(0, 1, 0), q * glm::dvec3(0, 0, -1)};
}

struct ReferenceUv {
    glm::dvec2 uv;
    bool in_front;  // the point lies in front of the lens
};

// `aspect` = gobo width / height; the vertical field of view is the beam angle.
inline ReferenceUv reference_uv(const Spot& s, double aspect, glm::dvec3 point) {
    const HeadAxes a = reference_axes(s);
    const glm::dvec3 lens(s.position);
    const glm::dvec3 ray = point - lens;
    const double depth = glm::dot(ray, a.beam);
    const glm::dvec3 hit = ray / depth;  // on the plane at distance 1, relative to the lens
    const double half_height = std::tan(glm::radians(double(s.beam_angle_deg)) / 2.0);
    return {{0.5 + glm::dot(hit, a.right) / (2.0 * aspect * half_height),
             0.5 + glm::dot(hit, a.up) / (2.0 * half_height)},
            depth > 0.0};
}

// Bilinear lookup as GL does it: texel centres at (i + 0.5) / size, v = 0 at the image's
// bottom row, outside the image a black border.
inline glm::dvec3 sample_bilinear_border(const Image& image, glm::dvec2 uv) {
    const double sx = uv.x * image.width - 0.5;
    const double sy = (1.0 - uv.y) * image.height - 0.5;  // image rows run top to bottom
    const int x0 = int(std::floor(sx)), y0 = int(std::floor(sy));
    const double fx = sx - x0, fy = sy - y0;
    const auto texel = [&](int x, int y) {
        if (x < 0 || y < 0 || x >= image.width || y >= image.height) return glm::dvec3(0.0);
        return glm::dvec3(image.at(x, y, 0), image.at(x, y, 1), image.at(x, y, 2));
    };
    return glm::mix(glm::mix(texel(x0, y0), texel(x0 + 1, y0), fx),
                    glm::mix(texel(x0, y0 + 1), texel(x0 + 1, y0 + 1), fx), fy);
}

}  // namespace previs::test
