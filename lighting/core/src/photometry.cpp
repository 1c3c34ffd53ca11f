#include "previs/core/photometry.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace previs {

namespace {

constexpr double kPi = std::numbers::pi;

double to_rad(double deg) { return deg * kPi / 180.0; }

// -log2 of g where the windowed profile is `level` of its peak: g = level (1 - e) + e.
double log_level(double level) { return -std::log2(level * (1.0 - kProfileFloor) + kProfileFloor); }

// 16-point Gauss-Legendre nodes and weights on [-1, 1], found once by Newton's method on P16.
struct GaussLegendre {
    static constexpr int n = 16;
    std::array<double, n> x{}, w{};
    GaussLegendre() {
        for (int i = 0; i < n; ++i) {
            double z = std::cos(kPi * (i + 0.75) / (n + 0.5)), dp = 1.0;
            for (int iteration = 0; iteration < 100; ++iteration) {
                double p0 = 1.0, p1 = z;
                for (int k = 2; k <= n; ++k) {
                    const double p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
                    p0 = p1;
                    p1 = p2;
                }
                dp = n * (z * p1 - p0) / (z * z - 1.0);
                const double step = p1 / dp;
                z -= step;
                if (std::abs(step) < 1e-15) break;
            }
            x[std::size_t(i)] = z;
            w[std::size_t(i)] = 2.0 / ((1.0 - z * z) * dp * dp);
        }
    }
};

// 2 pi * the integral of I(theta) sin(theta) over [a, b].
double ring_integral(const BeamProfile& profile, double a, double b) {
    static const GaussLegendre rule;
    if (!(b > a)) return 0.0;
    const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
    double sum = 0.0;
    for (int i = 0; i < GaussLegendre::n; ++i) {
        const double theta = mid + half * rule.x[std::size_t(i)];
        sum += rule.w[std::size_t(i)] * relative_intensity(profile, theta) * std::sin(theta);
    }
    return 2.0 * kPi * half * sum;
}

}  // namespace

BeamAngles held_angles(BeamAngles a) {
    a.beam_deg = std::clamp(a.beam_deg, kMinBeamDeg, kMaxBeamDeg);
    a.field_deg = std::clamp(a.field_deg, a.beam_deg * kMinFieldToBeam, std::min(a.beam_deg * kMaxFieldToBeam, 179.0f));
    return a;
}

BeamProfile beam_profile(BeamAngles angles) {
    const BeamAngles a = held_angles(angles);
    const double b = to_rad(0.5 * a.beam_deg), f = to_rad(0.5 * a.field_deg);
    const double at_beam = log_level(0.5), at_field = log_level(0.1), at_cutoff = -std::log2(kProfileFloor);
    // (b / s)^p = at_beam and (f / s)^p = at_field, two equations in s and p.
    BeamProfile p;
    p.exponent = std::log(at_field / at_beam) / std::log(f / b);
    const double s = b / std::pow(at_beam, 1.0 / p.exponent);
    p.inv_scale = 1.0 / s;
    p.floor_gain = 1.0 / (1.0 - kProfileFloor);
    p.cutoff_rad = s * std::pow(at_cutoff, 1.0 / p.exponent);
    return p;
}

double relative_intensity(const BeamProfile& profile, double theta_rad) {
    const double g = std::exp2(-std::pow(std::abs(theta_rad) * profile.inv_scale, profile.exponent));
    return std::max(1.0 - profile.floor_gain * (1.0 - g), 0.0);
}

double frustum_half_angle_rad(const BeamProfile& profile) {
    return std::min(profile.cutoff_rad, to_rad(0.5 * kMaxFrustumDeg));
}

double profile_solid_angle(const BeamProfile& profile) {
    const double edge = frustum_half_angle_rad(profile);
    // The beam and field half-angles, where the profile bends most, split the quadrature.
    const double b = std::min(std::pow(log_level(0.5), 1.0 / profile.exponent) / profile.inv_scale, edge);
    const double f = std::min(std::pow(log_level(0.1), 1.0 / profile.exponent) / profile.inv_scale, edge);
    return ring_integral(profile, 0.0, b) + ring_integral(profile, b, f) + ring_integral(profile, f, edge);
}

float beam_candela(float flux_lm, BeamAngles angles) {
    if (!(flux_lm > 0.0f)) return 0.0f;
    const double omega = profile_solid_angle(beam_profile(angles));
    return float(std::min(double(flux_lm) / omega, double(kMaxFixtureCandela)));
}

BeamAngles zoom_angles(const FixtureType& type, float zoom_deg) {
    const float lo = std::max(type.zoom_min_deg, kMinBeamDeg), hi = std::max(type.zoom_max_deg, lo);
    const float ratio_lo = type.field_to_beam_narrow, ratio_hi = type.field_to_beam_wide;
    const float t = hi > lo ? std::clamp((zoom_deg - lo) / (hi - lo), 0.0f, 1.0f) : 0.0f;
    BeamAngles a;
    a.beam_deg = zoom_deg;
    a.field_deg = zoom_deg * (ratio_lo + (ratio_hi - ratio_lo) * t);
    return held_angles(a);
}

BeamAngles frosted(BeamAngles a, float frost) {
    const float f = std::clamp(frost, 0.0f, 1.0f);
    const float ratio = a.field_deg / a.beam_deg;
    const float soft = std::max(ratio, kWashFieldToBeam);
    BeamAngles out;
    out.beam_deg = a.beam_deg * (1.0f + kFrostBeamGrowth * f);
    out.field_deg = out.beam_deg * (ratio + (soft - ratio) * f);
    return held_angles(out);
}

float field_from_edge_softness(float beam_deg, float edge_softness) {
    return beam_deg / (1.0f - 0.5f * std::clamp(edge_softness, 0.0f, 1.0f));
}

}  // namespace previs
