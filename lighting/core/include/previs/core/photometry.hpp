// A beam's intensity profile as a function of its beam angle (full angle at 50 % of the peak) and
// field angle (full angle at 10 %), the ANSI/IES definitions GDTF's BeamAngle and FieldAngle use,
// and the on-axis intensity that makes the light it delivers equal the lamp's flux. The profile is
// defined in angle from the axis, so it holds from a 1 degree pin beam to a 120 degree flood:
//   g(theta) = exp2(-(theta / s)^p),   I(theta) / I(0) = max((g - e) / (1 - e), 0)
// with the floor e = kProfileFloor windowing it to 0 at the cutoff c where g = e, and s, p solved
// in closed form so that I = 0.5 at beam / 2 and 0.1 at field / 2 (docs/fixture-type-format.md,
// "Photometry"). Everything here is computed once per spot on the CPU; the shaders evaluate
// I(theta) from the constants of `beam_profile` (shaders/spot_light.glsl, beam_profile).
#pragma once

#include "previs/core/fixture_type.hpp"

namespace previs {

// The on-axis intensity a spot is given never exceeds this (the show file's candela limit).
inline constexpr float kMaxFixtureCandela = 1e7f;
// The profile's floor: g falls to it at the cutoff, where the windowed profile reaches 0.
inline constexpr double kProfileFloor = 1.0 / 32.0;
// Beam angles outside these are held to them.
inline constexpr float kMinBeamDeg = 0.5f;
inline constexpr float kMaxBeamDeg = 160.0f;
// The field angle is held within these multiples of the beam angle (a field equal to the beam
// would be a step; past 3 the exponent falls below 1 and the profile becomes a spike).
inline constexpr float kMinFieldToBeam = 1.05f;
inline constexpr float kMaxFieldToBeam = 3.0f;
// The widest projector frustum (full angle): a profile whose cutoff lies further out is cut there.
inline constexpr float kMaxFrustumDeg = 170.0f;
// A wash's field angle over its beam angle: a soft profile, close to a Gaussian (p = 1.63).
inline constexpr float kWashFieldToBeam = 2.0f;
// Full frost: the beam angle grows by this share and the field reaches at least kWashFieldToBeam
// times it; in between, linearly.
inline constexpr float kFrostBeamGrowth = 0.25f;

struct BeamAngles {
    float beam_deg = 25.0f;   // full angle at 50 % of the peak
    float field_deg = 30.0f;  // full angle at 10 % of the peak

    bool operator==(const BeamAngles&) const = default;
};

// The angles held to the ranges above: beam in [kMinBeamDeg, kMaxBeamDeg], field in
// [kMinFieldToBeam, kMaxFieldToBeam] times it and below 180.
BeamAngles held_angles(BeamAngles a);

// The profile's constants: I(theta) / I(0) = max(1 - floor_gain * (1 - exp2(-(theta * inv_scale)^exponent)), 0).
struct BeamProfile {
    double inv_scale = 1.0;   // 1 / s, per radian
    double exponent = 2.0;    // p
    double floor_gain = 1.0;  // 1 / (1 - kProfileFloor)
    double cutoff_rad = 1.0;  // c: the half-angle at which the profile reaches 0
};
BeamProfile beam_profile(BeamAngles angles);  // of held_angles(angles)

// I(theta) / I(0) at `theta_rad` from the axis.
double relative_intensity(const BeamProfile& profile, double theta_rad);

// The projector frustum's half-angle: the cutoff, at most kMaxFrustumDeg / 2.
double frustum_half_angle_rad(const BeamProfile& profile);

// The profile's solid-angle integral (sr) within the frustum: the flux of a beam of 1 cd on axis.
// Composite Gauss-Legendre over [0, beam/2], [beam/2, field/2], [field/2, edge], accurate to 1e-5.
double profile_solid_angle(const BeamProfile& profile);

// On-axis luminous intensity of `flux_lm` leaving in this profile: flux / profile_solid_angle, in
// [0, kMaxFixtureCandela]. Linear in flux.
float beam_candela(float flux_lm, BeamAngles angles);

// A type's angles at the beam angle `zoom_deg` (the state's zoom): the field angle's ratio to the
// beam angle runs linearly from the type's at zoom_min_deg to its at zoom_max_deg.
BeamAngles zoom_angles(const FixtureType& type, float zoom_deg);

// The angles through frost (0..1): the beam grows by kFrostBeamGrowth * frost, the field's ratio to
// it moves towards kWashFieldToBeam (never narrower than it was).
BeamAngles frosted(BeamAngles a, float frost);

// The field angle that a type file's legacy `edge_softness` (0..1: the part of the half-angle the
// edge used to fade over) stands for: field = beam / (1 - edge_softness / 2).
float field_from_edge_softness(float beam_deg, float edge_softness);

}  // namespace previs
