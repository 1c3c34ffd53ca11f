// The atmosphere of previs::core: the haze percent's mapping onto a scattering coefficient, the
// Henyey-Greenstein phase function (normalised, forward for g > 0, literal values), and the air a
// frame sees: the show's haze plus its hazers' output and fan, held at 100 %.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "previs/core/atmosphere.hpp"
#include "previs/core/show.hpp"
#include "rig_builders.hpp"

namespace previs {
namespace {

TEST(Atmosphere, HazePercentMapsLinearlyOntoScattering) {
    Atmosphere air;
    EXPECT_TRUE(air.clear());
    EXPECT_EQ(air.scattering_per_m(), 0.0f);
    EXPECT_EQ(air.extinction_per_m(), 0.0f);
    air.haze_percent = 100.0f;
    EXPECT_FLOAT_EQ(air.scattering_per_m(), 0.1f);
    EXPECT_FLOAT_EQ(air.extinction_per_m(), 0.1f / 0.95f);
    air.haze_percent = 10.0f;  // the demo's
    EXPECT_FALSE(air.clear());
    EXPECT_FLOAT_EQ(air.scattering_per_m(), 0.01f);
    air.scattering_albedo = 0.5f;
    EXPECT_FLOAT_EQ(air.extinction_per_m(), 0.02f);
    // The meteorological visibility at full haze and the default albedo: about 37 m.
    EXPECT_NEAR(3.912f / Atmosphere{.haze_percent = 100.0f}.extinction_per_m(), 37.16f, 0.01f);
}

TEST(Atmosphere, HenyeyGreensteinLiteralValues) {
    // (1 - g^2) / (4 pi (1 + g^2 - 2 g cos)^1.5), g = 0.7.
    EXPECT_NEAR(henyey_greenstein(0.7f, 1.0f), 1.50313f, 1e-5f);     // straight on
    EXPECT_NEAR(henyey_greenstein(0.7f, -1.0f), 0.0082606f, 1e-7f);  // straight back
    EXPECT_NEAR(henyey_greenstein(0.7f, 0.0f), 0.0223142f, 1e-7f);   // across
    // g = 0 scatters alike in every direction: 1 / 4 pi.
    for (float c : {-1.0f, -0.3f, 0.0f, 0.8f, 1.0f})
        EXPECT_FLOAT_EQ(henyey_greenstein(0.0f, c), 1.0f / (4.0f * std::numbers::pi_v<float>)) << c;
    // Negative g mirrors positive g.
    EXPECT_FLOAT_EQ(henyey_greenstein(-0.7f, -1.0f), henyey_greenstein(0.7f, 1.0f));
}

// Over the sphere, d omega = 2 pi d(cos theta): the midpoint rule in cos theta over many small
// steps, fine enough for the spike at g = 0.95.
TEST(Atmosphere, HenyeyGreensteinIntegratesToOneOverTheSphere) {
    for (float g : {-0.95f, -0.5f, 0.0f, 0.3f, 0.7f, 0.95f}) {
        const int steps = 200000;
        double sum = 0.0;
        for (int i = 0; i < steps; ++i) {
            const double c = -1.0 + (i + 0.5) * 2.0 / steps;
            sum += double(henyey_greenstein(g, float(c))) * 2.0 * std::numbers::pi * (2.0 / steps);
        }
        EXPECT_NEAR(sum, 1.0, 1e-3) << "g = " << g;
    }
}

// A show of two hazers (40 % and 20 % at full) and a light, in that order in the rig.
Show hazer_show(float show_haze) {
    Show show;
    show.atmosphere.haze_percent = show_haze;
    show.atmosphere.anisotropy = 0.6f;
    FixtureType big = test::make_type("Big hazer", {{"2-channel", 2}});
    big.luminous_flux_lm = 0.0f;
    big.haze_percent = 40.0f;
    FixtureType small = big;
    small.name = "Small hazer";
    small.haze_percent = 20.0f;
    const FixtureType light = test::make_type("Spot", {{"Basic", 10}});
    show.rig.types = {big, small, light};
    show.rig.fixtures = {test::fixture(301, "Hazer 1", "2-channel", 2, 301, 0),
                         test::fixture(302, "Hazer 2", "2-channel", 2, 303, 1),
                         test::fixture(101, "Spot 1", "Basic", 1, 1, 2)};
    show.fixture_states.resize(3);
    return show;
}

TEST(FrameAtmosphere, TheShowsHazePlusEachHazersOutputAndFan) {
    const Show show = hazer_show(10.0f);
    std::vector<FixtureState> states(3);
    // Off: the show's alone.
    EXPECT_EQ(frame_atmosphere(show, states), show.atmosphere);

    states[0].haze_output = 0.6f;
    states[0].fan = 0.5f;  // 40 x 0.6 x 0.75 = 18
    states[1].haze_output = 1.0f;
    states[1].fan = 0.0f;  // 20 x 1 x 0.5 = 10: with the fan off half of it pools by the machine
    // A light's haze fields (set by hand) add nothing: its type has no haze figure.
    states[2].haze_output = 1.0f;
    states[2].fan = 1.0f;
    EXPECT_FLOAT_EQ(hazer_haze_percent(show.rig.types[0], states[0]), 18.0f);
    EXPECT_FLOAT_EQ(hazer_haze_percent(show.rig.types[1], states[1]), 10.0f);
    EXPECT_EQ(hazer_haze_percent(show.rig.types[2], states[2]), 0.0f);
    const Atmosphere air = frame_atmosphere(show, states);
    EXPECT_FLOAT_EQ(air.haze_percent, 38.0f);
    EXPECT_EQ(air.anisotropy, 0.6f) << "the show's phase function stays";
    EXPECT_EQ(air.scattering_albedo, 0.95f);
    EXPECT_FLOAT_EQ(air.scattering_per_m(), 0.038f);

    // Full output and fan: the type's figure.
    states[1].fan = 1.0f;
    EXPECT_FLOAT_EQ(hazer_haze_percent(show.rig.types[1], states[1]), 20.0f);
}

TEST(FrameAtmosphere, TheSumIsHeldAtOneHundredPercent) {
    const Show show = hazer_show(70.0f);
    std::vector<FixtureState> states(3);
    for (std::size_t i = 0; i < 2; ++i) states[i].haze_output = states[i].fan = 1.0f;  // 70 + 40 + 20
    EXPECT_EQ(frame_atmosphere(show, states).haze_percent, 100.0f);
    states[0].fan = 0.0f;  // 70 + 20 + 20 = 110
    EXPECT_EQ(frame_atmosphere(show, states).haze_percent, 100.0f);
    states[0].haze_output = 0.25f;  // 70 + 5 + 20 = 95
    EXPECT_FLOAT_EQ(frame_atmosphere(show, states).haze_percent, 95.0f);
    // Levels outside 0..1 (a bug upstream) count as held there.
    states[0].haze_output = -3.0f;
    states[1].fan = 7.0f;
    EXPECT_FLOAT_EQ(frame_atmosphere(show, states).haze_percent, 90.0f);
}

// The air holds the venue, every lit lens and the floor under it: a plot's floor plane at z = 0
// with fixtures 6 m above it gives a box from the floor up to the lenses; a dark one adds nothing.
TEST(AirBounds, TheVenueGrownToEveryLensAndTheFloorUnderIt) {
    const Aabb floor_plane{glm::vec3(-10.0f, -8.0f, 0.0f), glm::vec3(10.0f, 8.0f, 0.0f)};
    std::vector<Spot> spots(3);
    spots[0].position = {-3.0f, 2.0f, 6.0f};
    spots[1].position = {12.0f, -1.0f, 6.5f};  // a truss beyond the floor's edge
    spots[2].position = {40.0f, 40.0f, 25.0f};
    spots[2].intensity = 0.0f;  // dark
    const Aabb air = air_bounds(floor_plane, spots);
    EXPECT_EQ(air.min, glm::vec3(-10.0f, -8.0f, 0.0f));
    EXPECT_EQ(air.max, glm::vec3(12.0f, 8.0f, 6.5f));

    // A pit below the stage keeps its depth; no venue at all: the floor is z = 0.
    const Aabb pit{glm::vec3(-1.0f, -1.0f, -2.0f), glm::vec3(1.0f, 1.0f, 1.0f)};
    const Aabb with_pit = air_bounds(pit, std::span(spots).first(1));
    EXPECT_EQ(with_pit.min, glm::vec3(-3.0f, -1.0f, -2.0f));
    EXPECT_EQ(with_pit.max, glm::vec3(1.0f, 2.0f, 6.0f));
    const Aabb bare = air_bounds(Aabb{}, std::span(spots).first(1));
    EXPECT_EQ(bare.min, glm::vec3(-3.0f, 2.0f, 0.0f));
    EXPECT_EQ(bare.max, glm::vec3(-3.0f, 2.0f, 6.0f));
    // Nothing at all: no box (cameras keep their default planes).
    EXPECT_TRUE(air_bounds(Aabb{}, {}).empty());
    // A venue holding the rig already is the air's box as it is.
    const Aabb hall{glm::vec3(-20.0f, -20.0f, -1.0f), glm::vec3(20.0f, 20.0f, 15.0f)};
    const Aabb same = air_bounds(hall, spots);
    EXPECT_EQ(same.min, hall.min);
    EXPECT_EQ(same.max, hall.max);
}

}  // namespace
}  // namespace previs
