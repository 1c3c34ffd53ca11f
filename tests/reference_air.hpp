// An independent CPU model of the light haze scatters towards a camera, for tests: the single-
// scattering integral along a view ray in many small even steps (none of the shader's
// equiangular sampling, interval finding or culling), each point lit by a prism-free spot
// through its gobo (reference_projection.hpp's ray-to-image-plane lookup), its profile, the inverse
// square, a Henyey-Greenstein phase function, the haze's transmittance on both legs, and boxes
// that shadow it.
#pragma once

#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>
#include <numbers>
#include <vector>

#include "previs/core/atmosphere.hpp"
#include "previs/core/image.hpp"
#include "previs/core/projector.hpp"
#include "previs/core/spot.hpp"
#include "reference_projection.hpp"

namespace previs::test {

// Closer to the lens than this, the renderer takes the source's distance as this: a lens is no
// point (haze.frag's kLensRadius).
inline constexpr double kReferenceLensRadius = 0.05;

struct ReferenceBox {
    glm::dvec3 lo, hi;
};

struct AirSpot {
    Spot spot;
    const Image* gobo;
};

inline double reference_phase(double g, double cos_theta) {
    const double d = 1.0 + g * g - 2.0 * g * cos_theta;
    return (1.0 - g * g) / (4.0 * std::numbers::pi * d * std::sqrt(d));
}

// Radiance (cd/m^2 per channel) the haze scatters towards `eye` along the unit direction `dir`
// from t = 0 to t_end: for each spot, a coarse scan of `scan` steps finds where the ray is in
// its cone (a plain angle test per point), then `steps` even steps integrate from one scan step
// before the first point inside to one after the last.
inline glm::dvec3 reference_in_scattering(const std::vector<AirSpot>& spots, const Atmosphere& air,
                                          const std::vector<ReferenceBox>& occluders, glm::dvec3 eye, glm::dvec3 dir,
                                          double t_end, int scan = 1024, int steps = 800) {
    const double sigma_s = air.scattering_per_m(), sigma_t = air.extinction_per_m();
    glm::dvec3 sum(0.0);
    for (const AirSpot& a : spots) {
        const Spot& s = a.spot;
        const HeadAxes axes = reference_axes(s);
        const ReferenceProfile profile(s);
        const double half_height = std::tan(profile.frustum_half());
        const double cos_half = std::cos(profile.frustum_half());
        const double aspect = a.gobo->aspect();
        const glm::dvec3 lens(s.position);
        const double intensity = double(s.candela) * double(s.intensity);
        const auto in_cone = [&](double t) {
            const glm::dvec3 to_p = eye + t * dir - lens;
            return glm::dot(to_p, axes.beam) >= cos_half * glm::length(to_p);
        };
        const double coarse = t_end / scan;
        double first = -1.0, last = -1.0;
        for (int k = 0; k <= scan; ++k)
            if (in_cone(k * coarse)) {
                if (first < 0.0) first = k * coarse;
                last = k * coarse;
            }
        if (first < 0.0) continue;
        const double from = std::max(0.0, first - coarse), to = std::min(t_end, last + coarse);
        const double dt = (to - from) / steps;
        for (int k = 0; k < steps; ++k) {
            const double t = from + (k + 0.5) * dt;
            const glm::dvec3 p = eye + t * dir;
            const glm::dvec3 to_p = p - lens;
            const double d = glm::length(to_p);
            const glm::dvec3 l = to_p / d;
            const double along = glm::dot(l, axes.beam);
            if (along < cos_half) continue;  // outside the cone
            // The gobo: the ray from the lens through p met with the image plane 1 m ahead.
            const glm::dvec3 hit = l / along;
            const glm::dvec2 uv{0.5 + glm::dot(hit, axes.right) / (2.0 * aspect * half_height),
                                0.5 + glm::dot(hit, axes.up) / (2.0 * half_height)};
            if (uv.x < 0.0 || uv.y < 0.0 || uv.x > 1.0 || uv.y > 1.0) continue;
            bool shadowed = false;
            for (const ReferenceBox& b : occluders) shadowed = shadowed || segment_hits_box(lens, p, b.lo, b.hi);
            if (shadowed) continue;
            const double falloff = profile.at(std::acos(std::min(along, 1.0)));
            const double d2 = std::max(d * d, kReferenceLensRadius * kReferenceLensRadius);
            const double weight = sigma_s * reference_phase(air.anisotropy, glm::dot(l, -dir)) * intensity * falloff /
                                  d2 * std::exp(-sigma_t * (t + d)) * dt;
            sum += glm::dvec3(s.color) * sample_bilinear_border(*a.gobo, uv) * weight;
        }
    }
    return sum;
}

}  // namespace previs::test
