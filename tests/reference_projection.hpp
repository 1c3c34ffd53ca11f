// An independent CPU model of a gobo spot, for tests: the head's axes from quaternions, and the
// gobo coordinate of a point as the ray from the point to the lens intersected with the image
// plane one metre in front of it (not the projector matrices previs::core computes).
#pragma once

#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <numbers>
#include <optional>
#include <vector>

#include "previs/core/camera.hpp"
#include "previs/core/image.hpp"
#include "previs/core/projector.hpp"
#include "previs/core/spot.hpp"

namespace previs::test {

struct HeadAxes {
    glm::dvec3 right, up, beam;  // head +X, +Y, -Z in world space
};

inline HeadAxes reference_axes(const Spot& s) {
    const auto axis_angle = [](double deg, glm::dvec3 axis) { return glm::angleAxis(glm::radians(deg), axis); };
    const glm::dquat mounting = axis_angle(s.mounting_deg.z, {0, 0, 1}) * axis_angle(s.mounting_deg.y, {0, 1, 0}) *
                                axis_angle(s.mounting_deg.x, {1, 0, 0});
    const glm::dquat q = mounting * axis_angle(s.pan_deg, {0, 0, 1}) * axis_angle(s.tilt_deg, {1, 0, 0});
    return {q * glm::dvec3(1, 0, 0), q * glm::dvec3(0, 1, 0), q * glm::dvec3(0, 0, -1)};
}

// The beam profile from its definition, solved here on its own (not photometry.cpp's code):
// I / I0 = max((g - e) / (1 - e), 0), g = 2^-((theta / s)^p), e = 1/32, I / I0 = 1/2 at half the
// beam angle and 1/10 at half the field angle; the field held to [1.05, 3] times the beam and
// below 179 degrees, the beam to [0.5, 160].
struct ReferenceProfile {
    double s = 1.0, p = 2.0, cutoff = 1.0;  // radians; cutoff: where g = e

    explicit ReferenceProfile(const Spot& spot) {
        const double beam = std::clamp(double(spot.beam_angle_deg), 0.5, 160.0);
        const double field = std::clamp(double(spot.field_angle_deg), double(float(beam) * 1.05f),
                                        std::min(double(float(beam) * 3.0f), 179.0));
        const double e = 1.0 / 32.0;
        const auto level = [&](double i) { return -std::log2(i * (1.0 - e) + e); };
        const double b = glm::radians(beam) / 2.0, f = glm::radians(field) / 2.0;
        // (b / s)^p = level(0.5), (f / s)^p = level(0.1).
        p = std::log(level(0.1) / level(0.5)) / std::log(f / b);
        s = b / std::pow(level(0.5), 1.0 / p);
        cutoff = s * std::pow(-std::log2(e), 1.0 / p);
    }
    double at(double theta) const {
        const double e = 1.0 / 32.0;
        return std::max((std::exp2(-std::pow(theta / s, p)) - e) / (1.0 - e), 0.0);
    }
    // The projector's half-angle: the cutoff, at most 85 degrees.
    double frustum_half() const { return std::min(cutoff, glm::radians(85.0)); }
};

struct ReferenceUv {
    glm::dvec2 uv;
    bool in_front;  // the point lies in front of the lens
};

// `aspect` = gobo width / height; the vertical field of view is the profile's frustum.
inline ReferenceUv reference_uv(const Spot& s, double aspect, glm::dvec3 point) {
    const HeadAxes a = reference_axes(s);
    const glm::dvec3 lens(s.position);
    const glm::dvec3 ray = point - lens;
    const double depth = glm::dot(ray, a.beam);
    const glm::dvec3 hit = ray / depth;  // on the plane at distance 1, relative to the lens
    const double half_height = std::tan(ReferenceProfile(s).frustum_half());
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

// Where the unturned image must be read so that the picture appears turned by `deg`
// counter-clockwise in (u right, v up). Seen from the lens, looking along the beam with the
// gobo's up (head +Y) up, the head's +X is on the right (beam x up = (-Z) x (+Y) = +X): that is
// the unmirrored view, so counter-clockwise in uv is counter-clockwise as seen from the lens.
// The turn is rigid in the image's own plane: u runs over the width, v over the height, and
// `aspect` = width / height.
inline glm::dvec2 reference_turned_uv(glm::dvec2 uv, double deg, double aspect = 1.0) {
    const double a = -glm::radians(deg);  // turning the picture one way = reading it the other
    const glm::dvec2 p{(uv.x - 0.5) * aspect, uv.y - 0.5};
    const glm::dvec2 q{std::cos(a) * p.x - std::sin(a) * p.y, std::sin(a) * p.x + std::cos(a) * p.y};
    return {q.x / aspect + 0.5, q.y + 0.5};
}

// Centres of a prism's copies of the gobo in gobo uv (0.5 = the beam's axis), each `offset`
// gobo widths from the axis: around a circle at rotation + k * 360 / facets, or (linear) evenly
// in a row from -offset to +offset along the direction `rotation`.
inline std::vector<glm::dvec2> reference_prism_centres(int facets, bool linear, double rotation_deg, double offset) {
    std::vector<glm::dvec2> centres;
    if (facets <= 1) return {glm::dvec2(0.5)};
    for (int k = 0; k < facets; ++k) {
        double a = glm::radians(rotation_deg), r = offset;
        if (linear) r = offset * (-1.0 + 2.0 * k / (facets - 1));
        else a += 2.0 * std::numbers::pi * k / facets;
        centres.push_back(glm::dvec2(0.5) + r * glm::dvec2(std::cos(a), std::sin(a)));
    }
    return centres;
}

// Illuminance (lux, per colour channel) a prism-free spot throws on a surface at `point` with
// unit normal `normal`, before its gobo: colour * I / d^2 * profile(theta) * max(N.L, 0), theta
// the angle to the beam's axis (reference_axes), nothing past the frustum's half-angle. `to_light`
// is set to the unit vector from the point to the lens.
inline glm::dvec3 reference_illuminance(const Spot& s, glm::dvec3 point, glm::dvec3 normal, glm::dvec3& to_light) {
    const glm::dvec3 d = glm::dvec3(s.position) - point;
    const double d2 = std::max(glm::dot(d, d), 1e-4);
    to_light = d / std::sqrt(d2);
    const ReferenceProfile profile(s);
    const double theta = std::acos(std::clamp(glm::dot(-to_light, reference_axes(s).beam), -1.0, 1.0));
    const double falloff = theta <= profile.frustum_half() ? profile.at(theta) : 0.0;
    const double intensity = double(s.candela) * double(s.intensity);
    return glm::dvec3(s.color) * (intensity * falloff * std::max(glm::dot(normal, to_light), 0.0) / d2);
}

// Lambert plus the energy-normalised Blinn-Phong lobe of a dielectric (4 %), exponent
// 2 / alpha^2 - 2 with alpha = max(roughness^2, 1e-3).
inline glm::dvec3 reference_brdf(glm::dvec3 albedo, double roughness, glm::dvec3 n, glm::dvec3 l, glm::dvec3 v) {
    const double alpha = std::max(roughness * roughness, 1e-3);
    const double shininess = 2.0 / (alpha * alpha) - 2.0;
    const glm::dvec3 h = glm::normalize(l + v);
    const double pi = std::numbers::pi;
    const double specular = 0.04 * (shininess + 8.0) / (8.0 * pi) * std::pow(std::max(glm::dot(n, h), 0.0), shininess);
    return albedo / pi + glm::dvec3(specular);
}

// Luminance (cd/m^2) a prism-free, unturned, iris-open spot with gobo `gobo` gives a point
// seen from `eye`: lit only inside its frustum (in front of the lens, uv in [0, 1]).
inline glm::dvec3 reference_luminance(const Spot& s, const Image& gobo, glm::dvec3 point, glm::dvec3 normal,
                                      glm::dvec3 eye, glm::dvec3 albedo, double roughness) {
    const ReferenceUv r = reference_uv(s, gobo.aspect(), point);
    if (!r.in_front || r.uv.x < 0.0 || r.uv.y < 0.0 || r.uv.x > 1.0 || r.uv.y > 1.0) return glm::dvec3(0.0);
    glm::dvec3 l;
    const glm::dvec3 e = reference_illuminance(s, point, normal, l);
    const glm::dvec3 v = glm::normalize(eye - point);
    return e * sample_bilinear_border(gobo, r.uv) * reference_brdf(albedo, roughness, normal, l, v);
}

// Whether the segment from `from` to `to` passes through the box [lo, hi] (slab test).
inline bool segment_hits_box(glm::dvec3 from, glm::dvec3 to, glm::dvec3 lo, glm::dvec3 hi) {
    const glm::dvec3 d = to - from;
    double t0 = 0.0, t1 = 1.0;
    for (int i = 0; i < 3; ++i) {
        if (std::abs(d[i]) < 1e-12) {
            if (from[i] < lo[i] || from[i] > hi[i]) return false;
            continue;
        }
        double a = (lo[i] - from[i]) / d[i], b = (hi[i] - from[i]) / d[i];
        if (a > b) std::swap(a, b);
        t0 = std::max(t0, a);
        t1 = std::min(t1, b);
        if (t0 > t1) return false;
    }
    return true;
}

// The world point seen through pixel (x, y) (rows top to bottom) on the plane z = `height`.
inline std::optional<glm::dvec3> pixel_on_plane(const Camera& camera, glm::ivec2 size, double x, double y,
                                                double height, const Aabb& bounds) {
    const float aspect = float(size.x) / float(size.y);
    const glm::dmat4 inverse =
        glm::inverse(glm::dmat4(camera_projection(camera, aspect, bounds) * camera_view(camera)));
    const glm::dvec2 ndc{(x + 0.5) / size.x * 2.0 - 1.0, 1.0 - (y + 0.5) / size.y * 2.0};
    const glm::dvec4 a = inverse * glm::dvec4(ndc, -1.0, 1.0), b = inverse * glm::dvec4(ndc, 1.0, 1.0);
    const glm::dvec3 from = glm::dvec3(a) / a.w, to = glm::dvec3(b) / b.w;
    if (std::abs(to.z - from.z) < 1e-12) return std::nullopt;
    const double t = (height - from.z) / (to.z - from.z);
    if (t < 0.0 || t > 1.0) return std::nullopt;
    return from + t * (to - from);
}

}  // namespace previs::test
