// The beam profile (photometry.hpp) against its definitions: 50 % of the peak at half the beam
// angle, 10 % at half the field angle, from a 1 degree pin beam to a 120 degree flood; the solid
// angle and the on-axis candela against literal figures (an independent computation, a 200,000
// step midpoint sum), and the flux kept through zoom and frost.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "previs/core/fixture_spot.hpp"
#include "previs/core/photometry.hpp"

namespace previs {
namespace {

constexpr double kPi = std::numbers::pi;

double rad(double deg) { return deg * kPi / 180.0; }

// 2 pi * the integral of I sin(theta) up to the frustum's edge, in many small even steps.
double midpoint_solid_angle(const BeamProfile& p, int steps = 200000) {
    const double edge = frustum_half_angle_rad(p), h = edge / steps;
    double sum = 0.0;
    for (int k = 0; k < steps; ++k) {
        const double t = (k + 0.5) * h;
        sum += relative_intensity(p, t) * std::sin(t);
    }
    return 2.0 * kPi * sum * h;
}

struct Case {
    float beam, field;
    double solid_angle;  // sr, literal
};
// From a separate implementation of the profile (200,000 midpoint steps).
constexpr Case kCases[] = {
    {1.0f, 1.3f, 2.461306e-4}, {3.8f, 5.0f, 3.577318e-3}, {5.5f, 7.0f, 7.364813e-3}, {25.0f, 50.0f, 0.2322242},
    {55.0f, 70.0f, 0.7198203}, {90.0f, 117.0f, 1.869787}, {90.0f, 140.0f, 2.081435}, {120.0f, 160.0f, 3.177393},
};

TEST(PhotometryTest, TheProfileIsHalfAtTheBeamAngleAndATenthAtTheFieldAngle) {
    for (const Case& c : kCases) {
        const BeamProfile p = beam_profile({c.beam, c.field});
        EXPECT_DOUBLE_EQ(relative_intensity(p, 0.0), 1.0);
        EXPECT_NEAR(relative_intensity(p, rad(0.5 * c.beam)), 0.5, 0.005) << c.beam;
        EXPECT_NEAR(relative_intensity(p, rad(0.5 * c.field)), 0.1, 0.001) << c.beam;
        // Falling all the way, and nothing past the cutoff.
        EXPECT_GT(relative_intensity(p, rad(0.25 * c.beam)), 0.5);
        EXPECT_LT(relative_intensity(p, rad(0.5 * c.field) * 1.01), 0.1);
        EXPECT_EQ(relative_intensity(p, p.cutoff_rad * 1.0001), 0.0);
        EXPECT_GT(relative_intensity(p, p.cutoff_rad * 0.99), 0.0);
    }
}

TEST(PhotometryTest, TheConstantsAreTheClosedFormSolution) {
    // 25 / 50: a wash's profile, close to a Gaussian.
    const BeamProfile wash = beam_profile({25.0f, 50.0f});
    EXPECT_NEAR(wash.exponent, 1.6332, 1e-4);
    EXPECT_NEAR(1.0 / wash.inv_scale, 0.22432, 1e-5);
    EXPECT_NEAR(2.0 * wash.cutoff_rad * 180.0 / kPi, 68.862, 1e-3);
    EXPECT_DOUBLE_EQ(wash.floor_gain, 32.0 / 31.0);
    // 5.5 / 7: a profile spot's sharp one.
    const BeamProfile sharp = beam_profile({5.5f, 7.0f});
    EXPECT_NEAR(sharp.exponent, 4.6943, 1e-4);
    EXPECT_NEAR(2.0 * sharp.cutoff_rad * 180.0 / kPi, 7.8246, 1e-4);
}

TEST(PhotometryTest, TheSolidAngleIsTheProfilesIntegral) {
    for (const Case& c : kCases) {
        const BeamProfile p = beam_profile({c.beam, c.field});
        EXPECT_NEAR(profile_solid_angle(p), c.solid_angle, c.solid_angle * 1e-5) << c.beam;
        EXPECT_NEAR(midpoint_solid_angle(p), c.solid_angle, c.solid_angle * 1e-5) << c.beam;
    }
}

TEST(PhotometryTest, TheFrustumSpansTheCutoffUpToItsLimit) {
    EXPECT_NEAR(frustum_half_angle_rad(beam_profile({5.5f, 7.0f})) * 360.0 / kPi, 7.8246, 1e-4);
    EXPECT_NEAR(frustum_half_angle_rad(beam_profile({90.0f, 117.0f})) * 360.0 / kPi, 132.0696, 1e-3);
    // 90 / 140 would reach 171.7 degrees: held to 170.
    EXPECT_NEAR(frustum_half_angle_rad(beam_profile({90.0f, 140.0f})) * 360.0 / kPi, 170.0, 1e-9);
}

// The old cone clamped cos(inner) - cos(outer) to 1/1024: a 3.8 degree beam gave 31 % of its
// intensity on axis. The profile reaches its peak on axis at any width, and its candela spreads
// exactly the flux.
TEST(PhotometryTest, ANarrowBeamReachesFullIntensityOnAxisAndKeepsItsFlux) {
    const BeamProfile p = beam_profile({3.8f, 5.0f});
    EXPECT_DOUBLE_EQ(relative_intensity(p, 0.0), 1.0);
    EXPECT_GT(relative_intensity(p, rad(1.0)), 0.9);
    EXPECT_NEAR(beam_candela(7950.0f, {3.8f, 5.0f}), 7950.0 / 3.577318e-3, 7950.0 / 3.577318e-3 * 1e-5);
    EXPECT_NEAR(beam_candela(1000.0f, {3.8f, 5.0f}) * midpoint_solid_angle(p), 1000.0, 1000.0 * 1e-5);
}

TEST(PhotometryTest, CandelaIsLinearInFluxAndBounded) {
    EXPECT_NEAR(beam_candela(1000.0f, {25.0f, 50.0f}), 4306.18f, 0.05f);
    EXPECT_NEAR(beam_candela(3000.0f, {25.0f, 50.0f}), 3.0f * beam_candela(1000.0f, {25.0f, 50.0f}), 0.01f);
    EXPECT_NEAR(beam_candela(1000.0f, {1.0f, 1.3f}), 4.06288e6f, 50.0f);
    EXPECT_EQ(beam_candela(0.0f, {25.0f, 50.0f}), 0.0f);
    EXPECT_EQ(beam_candela(-5.0f, {25.0f, 50.0f}), 0.0f);
    EXPECT_EQ(beam_candela(1e7f, {1.0f, 1.3f}), kMaxFixtureCandela);
}

TEST(PhotometryTest, AnglesAreHeldToTheModelsRange) {
    EXPECT_EQ(held_angles({0.1f, 0.2f}), (BeamAngles{0.5f, 0.525f}));
    EXPECT_EQ(held_angles({20.0f, 20.0f}), (BeamAngles{20.0f, 21.0f}));  // a step: 1.05 times
    EXPECT_EQ(held_angles({20.0f, 90.0f}), (BeamAngles{20.0f, 60.0f}));  // a spike: 3 times
    EXPECT_EQ(held_angles({170.0f, 175.0f}), (BeamAngles{160.0f, 175.0f}));
    EXPECT_EQ(held_angles({100.0f, 250.0f}), (BeamAngles{100.0f, 179.0f}));
    // Held angles still give a finite profile and candela.
    EXPECT_TRUE(std::isfinite(beam_candela(1000.0f, {0.0f, 0.0f})));
    EXPECT_EQ(beam_candela(1000.0f, {0.0f, 0.0f}), beam_candela(1000.0f, {0.5f, 0.525f}));
}

TEST(PhotometryTest, ZoomRunsTheFieldsRatioBetweenTheTypesEnds) {
    FixtureType t;
    t.zoom_min_deg = 10.0f;
    t.field_to_beam_narrow = 1.3f;
    t.zoom_max_deg = 50.0f;
    t.field_to_beam_wide = 1.6f;
    EXPECT_EQ(zoom_angles(t, 10.0f), (BeamAngles{10.0f, 13.0f}));
    EXPECT_EQ(zoom_angles(t, 50.0f), (BeamAngles{50.0f, 80.0f}));
    EXPECT_FLOAT_EQ(zoom_angles(t, 30.0f).field_deg, 30.0f * 1.45f);
    EXPECT_FLOAT_EQ(zoom_angles(t, 60.0f).field_deg, 60.0f * 1.6f);  // past the end: its ratio
    // The default type: a sharp lens's ratio over its whole range.
    const FixtureType d;
    EXPECT_FLOAT_EQ(zoom_angles(d, 20.0f).field_deg, 20.0f / 0.925f);
}

TEST(PhotometryTest, FrostWidensTheProfileAndKeepsTheFlux) {
    const BeamAngles sharp{20.0f, 26.0f};
    EXPECT_EQ(frosted(sharp, 0.0f), sharp);
    const BeamAngles full = frosted(sharp, 1.0f);
    EXPECT_FLOAT_EQ(full.beam_deg, 25.0f);   // 1.25 times
    EXPECT_FLOAT_EQ(full.field_deg, 50.0f);  // a wash's ratio, 2
    const BeamAngles half = frosted(sharp, 0.5f);
    EXPECT_FLOAT_EQ(half.beam_deg, 22.5f);
    EXPECT_FLOAT_EQ(half.field_deg, 22.5f * 1.65f);
    // A type already softer than a wash keeps its ratio.
    EXPECT_FLOAT_EQ(frosted({20.0f, 50.0f}, 1.0f).field_deg, 62.5f);
    // The flux through the frosted profile is the lamp's: the candela follows the solid angle.
    for (float f : {0.0f, 0.3f, 0.7f, 1.0f}) {
        const BeamAngles a = frosted(sharp, f);
        const double flux = beam_candela(20000.0f, a) * midpoint_solid_angle(beam_profile(a), 20000);
        EXPECT_NEAR(flux, 20000.0, 20000.0 * 1e-4) << f;
    }
}

TEST(PhotometryTest, ALegacyEdgeSoftnessMapsOntoAFieldAngle) {
    EXPECT_FLOAT_EQ(field_from_edge_softness(20.0f, 0.0f), 20.0f);
    EXPECT_FLOAT_EQ(field_from_edge_softness(20.0f, 0.15f), 20.0f / 0.925f);
    EXPECT_FLOAT_EQ(field_from_edge_softness(20.0f, 0.6f), 20.0f / 0.7f);
    EXPECT_FLOAT_EQ(field_from_edge_softness(20.0f, 1.0f), 40.0f);
    EXPECT_FLOAT_EQ(field_from_edge_softness(20.0f, 3.0f), 40.0f);  // held to 1
}

}  // namespace
}  // namespace previs
