// fixture_spot, shutter_transmission and home_state: a moving head's physical state as the spot the
// renderer draws, with exact values for the strobe integral, spin, shake, prism and gobo lookup.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "previs/core/dmx.hpp"
#include "previs/core/fixture_spot.hpp"
#include "previs/core/show.hpp"

namespace previs {
namespace {

constexpr double kPi = std::numbers::pi;

WheelSlot gobo_slot(std::string name, std::string gobo) {
    WheelSlot s;
    s.name = std::move(name);
    s.gobo = std::move(gobo);
    return s;
}
WheelSlot prism_slot(std::string name, int facets, bool linear) {
    WheelSlot s;
    s.name = std::move(name);
    s.facets = facets;
    s.linear_prism = linear;
    return s;
}
WheelSlot open_slot() { return gobo_slot("Open", ""); }

DmxChannel channel(Attribute a, int coarse, std::uint32_t default_value, std::vector<DmxRange> ranges,
                   std::optional<int> fine = std::nullopt) {
    DmxChannel c;
    c.attribute = a;
    c.coarse = coarse;
    c.fine = fine;
    c.default_value = default_value;
    c.ranges = std::move(ranges);
    return c;
}

// Two gobo wheels, a prism wheel with a circular and a linear prism, and two modes: one with
// 16-bit pan, zoom and a shutter, one with pan and tilt only.
FixtureType make_type() {
    FixtureType t;
    t.name = "Spot";
    t.zoom_min_deg = 10.0f;
    t.zoom_max_deg = 40.0f;
    t.luminous_flux_lm = 20000.0f;
    t.body_size = {0.45f, 0.32f, 0.75f};  // not FixtureType's default, nor Spot's
    t.gobo_wheels.push_back(Wheel{"Gobo 1", {open_slot(), gobo_slot("Star", "star"), gobo_slot("Dots", "dots")}});
    t.gobo_wheels.push_back(Wheel{"Gobo 2", {open_slot(), gobo_slot("Lines", "lines"), gobo_slot("Mine", "mine")}});
    t.prism_wheel =
        Wheel{"Prism",
              {prism_slot("Open", 0, false), prism_slot("3-facet", 3, false), prism_slot("4-linear", 4, true)}};

    DmxMode full;
    full.name = "Full";
    full.footprint = 6;
    full.channels.push_back(channel(Attribute::Pan, 0, 49152, {{0, 65535, RangeKind::linear, -270, 270, 0}}, 1));
    full.channels.push_back(channel(Attribute::Tilt, 2, 64, {{0, 255, RangeKind::linear, -135, 135, 0}}));
    full.channels.push_back(channel(Attribute::Zoom, 3, 255, {{0, 255, RangeKind::linear, 10, 40, 0}}));
    full.channels.push_back(channel(Attribute::Shutter1, 4, 200,
                                    {{0, 9, RangeKind::closed, 0, 0, 0},
                                     {10, 199, RangeKind::open, 0, 0, 0},
                                     {200, 255, RangeKind::strobe, 5, 60, 0}}));
    full.channels.push_back(channel(Attribute::Dimmer, 5, 255, {{0, 255, RangeKind::linear, 0, 1, 0}}));
    t.modes.push_back(full);

    DmxMode basic;
    basic.name = "Basic";
    basic.footprint = 2;
    basic.channels.push_back(channel(Attribute::Pan, 0, 0, {{0, 255, RangeKind::linear, -270, 270, 0}}));
    basic.channels.push_back(channel(Attribute::Tilt, 1, 255, {{0, 255, RangeKind::linear, -135, 135, 0}}));
    t.modes.push_back(basic);
    return t;
}

Fixture make_fixture() {
    Fixture f;
    f.number = 101;
    f.name = "Spot 1";
    f.mode = "Full";
    f.position = {1.0f, -1.5f, 6.2f};
    f.mounting_deg = {0.0f, 0.0f, 30.0f};
    return f;
}

// Gobo images as a show holds them: names in order.
const std::vector<std::string> kGobos{"open", "star", "dots", "lines", "mine"};
std::optional<std::size_t> lookup(const std::string& name) {
    for (std::size_t i = 0; i < kGobos.size(); ++i)
        if (kGobos[i] == name) return i;
    return std::nullopt;
}

Spot spot_at(const FixtureState& state, double t = 0.0, double exposure = 0.0) {
    return fixture_spot(make_fixture(), make_type(), state, t, exposure, lookup);
}

// ---------------------------------------------------------------------------------------------
// Shutter

TEST(ShutterTransmission, OpenAndClosed) {
    EXPECT_EQ(shutter_transmission(ShutterMode::open, 0.0f, 3.7, 0.02), 1.0f);
    EXPECT_EQ(shutter_transmission(ShutterMode::closed, 10.0f, 3.7, 0.02), 0.0f);
    EXPECT_EQ(shutter_transmission(ShutterMode::open, 0.0f, 3.7, 0.0), 1.0f);
    EXPECT_EQ(shutter_transmission(ShutterMode::closed, 0.0f, 3.7, 0.0), 0.0f);
}

TEST(ShutterTransmission, WholePeriodsGiveTheDuty) {
    // 10 Hz: a 10 ms flash every 100 ms.
    EXPECT_DOUBLE_EQ(kStrobeDuty, 0.1);
    EXPECT_FLOAT_EQ(shutter_transmission(ShutterMode::strobe, 10.0f, 0.0, 0.1), 0.1f);
    EXPECT_FLOAT_EQ(shutter_transmission(ShutterMode::strobe, 10.0f, 0.0, 0.3), 0.1f);
    // One whole period from any phase.
    EXPECT_NEAR(shutter_transmission(ShutterMode::strobe, 10.0f, 0.037, 0.1), 0.1f, 1e-6f);
    EXPECT_NEAR(shutter_transmission(ShutterMode::strobe, 10.0f, 123.456, 0.1), 0.1f, 1e-5f);
}

TEST(ShutterTransmission, PartsOfAFlash) {
    // [5 ms, 15 ms) holds the second half of the flash [0, 10 ms): 5 ms of 10 ms.
    EXPECT_NEAR(shutter_transmission(ShutterMode::strobe, 10.0f, 0.005, 0.01), 0.5f, 1e-6f);
    // Inside the flash: fully open; between flashes: dark.
    EXPECT_NEAR(shutter_transmission(ShutterMode::strobe, 10.0f, 0.002, 0.005), 1.0f, 1e-6f);
    EXPECT_NEAR(shutter_transmission(ShutterMode::strobe, 10.0f, 0.02, 0.05), 0.0f, 1e-6f);
    // A 1/30 s frame from t = 0 at 10 Hz: the 10 ms flash of 33.3 ms.
    EXPECT_NEAR(shutter_transmission(ShutterMode::strobe, 10.0f, 0.0, 1.0 / 30.0), 0.3f, 1e-6f);
    // [95 ms, 205 ms) holds the whole flash at 100 ms and half the one at 200 ms: 15 of 110 ms.
    EXPECT_NEAR(shutter_transmission(ShutterMode::strobe, 10.0f, 0.095, 0.11), 15.0f / 110.0f, 1e-6f);
}

TEST(ShutterTransmission, ZeroExposureIsTheInstantaneousValue) {
    EXPECT_EQ(shutter_transmission(ShutterMode::strobe, 10.0f, 0.0, 0.0), 1.0f);
    EXPECT_EQ(shutter_transmission(ShutterMode::strobe, 10.0f, 0.005, 0.0), 1.0f);
    EXPECT_EQ(shutter_transmission(ShutterMode::strobe, 10.0f, 0.011, 0.0), 0.0f);
    EXPECT_EQ(shutter_transmission(ShutterMode::strobe, 10.0f, 0.105, 0.0), 1.0f);
    EXPECT_EQ(shutter_transmission(ShutterMode::strobe, 10.0f, 0.15, 0.0), 0.0f);
}

TEST(ShutterTransmission, StrobeAtZeroHertzStaysOpen) {
    EXPECT_EQ(shutter_transmission(ShutterMode::strobe, 0.0f, 1.0, 0.1), 1.0f);
}

TEST(ShutterTransmission, IsDeterministic) {
    for (double t = 0.0; t < 2.0; t += 0.0137)
        EXPECT_EQ(shutter_transmission(ShutterMode::strobe, 7.3f, t, 1.0 / 30.0),
                  shutter_transmission(ShutterMode::strobe, 7.3f, t, 1.0 / 30.0));
}

TEST(FixtureSpot, StrobeScalesTheIntensity) {
    FixtureState s;
    s.dimmer = 0.8f;
    s.shutter = ShutterMode::strobe;
    s.strobe_hz = 10.0f;
    EXPECT_NEAR(spot_at(s, 0.0, 0.1).intensity, 0.08f, 1e-6f);
    EXPECT_NEAR(spot_at(s, 0.005, 0.01).intensity, 0.4f, 1e-6f);
    s.shutter = ShutterMode::closed;
    EXPECT_EQ(spot_at(s).intensity, 0.0f);
    s.shutter = ShutterMode::open;
    EXPECT_FLOAT_EQ(spot_at(s).intensity, 0.8f);
}

// ---------------------------------------------------------------------------------------------
// Candela and the profile's angles

// The type's field/beam ratio is 1 / 0.925 (the default) at both zoom ends: zoom 20 gives a
// field of 21.62 deg, and 20,000 lm over that profile (photometry.hpp) 213,353 cd on axis.
TEST(FixtureSpot, CandelaAndAnglesFollowTheZoom) {
    FixtureState s;
    s.zoom_deg = 20.0f;
    EXPECT_FLOAT_EQ(spot_at(s).beam_angle_deg, 20.0f);
    EXPECT_FLOAT_EQ(spot_at(s).field_angle_deg, 20.0f / 0.925f);
    EXPECT_FLOAT_EQ(spot_at(s).candela, beam_candela(20000.0f, {20.0f, 20.0f / 0.925f}));
    EXPECT_NEAR(spot_at(s).candela, 213353.0f, 5.0f);
    s.zoom_deg = 40.0f;
    EXPECT_FLOAT_EQ(spot_at(s).candela, beam_candela(20000.0f, {40.0f, 40.0f / 0.925f}));
    EXPECT_NEAR(spot_at(s).candela / beam_candela(20000.0f, {20.0f, 20.0f / 0.925f}), 0.25f, 0.01f);
}

// The candela is linear in the type's flux (a multi-cell fixture scales it by a cell's share).
TEST(FixtureSpot, CandelaIsLinearInTheTypesFlux) {
    FixtureType t = make_type();
    FixtureState s;
    const float full = fixture_spot(make_fixture(), t, s, 0.0, 0.0, lookup).candela;
    t.luminous_flux_lm = 5000.0f;
    EXPECT_FLOAT_EQ(fixture_spot(make_fixture(), t, s, 0.0, 0.0, lookup).candela, 0.25f * full);
}

// ---------------------------------------------------------------------------------------------
// The plain mapping

TEST(FixtureSpot, CopiesTheFixtureAndTheState) {
    FixtureState s;
    s.pan_deg = -42.5f;
    s.tilt_deg = 31.0f;
    s.zoom_deg = 18.0f;
    s.dimmer = 0.6f;
    s.color = {0.9f, 0.4f, 0.1f};
    s.iris = 0.4f;
    const Spot spot = spot_at(s);
    EXPECT_EQ(spot.name, "Spot 1");
    EXPECT_EQ(spot.position, glm::vec3(1.0f, -1.5f, 6.2f));
    EXPECT_EQ(spot.mounting_deg, glm::vec3(0.0f, 0.0f, 30.0f));
    EXPECT_EQ(spot.body_size, glm::vec3(0.45f, 0.32f, 0.75f));
    EXPECT_EQ(spot.pan_deg, -42.5f);
    EXPECT_EQ(spot.tilt_deg, 31.0f);
    EXPECT_EQ(spot.beam_angle_deg, 18.0f);
    EXPECT_EQ(spot.color, glm::vec3(0.9f, 0.4f, 0.1f));
    EXPECT_FLOAT_EQ(spot.intensity, 0.6f);
    EXPECT_EQ(spot.optics.iris, 0.4f);
    EXPECT_EQ(spot.optics.blur, 0.0f);  // focus 0.5, no frost: sharp
    EXPECT_FLOAT_EQ(spot.field_angle_deg, 18.0f / 0.925f);
}

// A type that throws no light (a hazer): its spot is dark at any dimmer and its body one box; a
// light's body is the moving head's.
TEST(FixtureSpot, ATypeWithoutFluxIsDarkAndABox) {
    FixtureState s;
    s.dimmer = 1.0f;
    EXPECT_FALSE(spot_at(s).body_is_box);
    EXPECT_GT(spot_at(s).intensity * spot_at(s).candela, 0.0f);
    FixtureType hazer = make_type();
    hazer.luminous_flux_lm = 0.0f;
    hazer.haze_percent = 40.0f;
    const Spot spot = fixture_spot(make_fixture(), hazer, s, 0.0, 0.0, lookup);
    EXPECT_EQ(spot.candela, 0.0f);
    EXPECT_EQ(spot.intensity, 0.0f);
    EXPECT_TRUE(spot.body_is_box);
    EXPECT_EQ(spot.body_size, glm::vec3(0.45f, 0.32f, 0.75f));
}

TEST(FixtureSpot, BlurFromFocusAndFrost) {
    FixtureState s;
    s.focus = 0.0f;
    EXPECT_FLOAT_EQ(spot_at(s).optics.blur, 1.0f);
    s.focus = 0.75f;
    EXPECT_FLOAT_EQ(spot_at(s).optics.blur, 0.5f);
    s.frost = 0.8f;  // more than the focus blur: frost wins
    EXPECT_FLOAT_EQ(spot_at(s).optics.blur, 0.8f);
    s.frost = 0.2f;  // less: focus wins
    EXPECT_FLOAT_EQ(spot_at(s).optics.blur, 0.5f);
}

// Frost widens the profile (photometry.hpp, frosted) and keeps the flux: at full frost the
// 20 deg beam is 25 deg in a 50 deg field, a wash's, its candela the flux over that profile.
TEST(FixtureSpot, FrostWidensTheProfileAndKeepsTheFlux) {
    FixtureState s;
    s.zoom_deg = 20.0f;
    s.frost = 1.0f;
    const Spot full = spot_at(s);
    EXPECT_FLOAT_EQ(full.beam_angle_deg, 25.0f);
    EXPECT_FLOAT_EQ(full.field_angle_deg, 50.0f);
    EXPECT_NEAR(full.candela, 20000.0 / 0.2322242, 5.0);
    s.frost = 0.5f;
    EXPECT_FLOAT_EQ(spot_at(s).beam_angle_deg, 22.5f);
    EXPECT_NEAR(spot_at(s).field_angle_deg, 22.5f * (1.0f / 0.925f + 0.5f * (2.0f - 1.0f / 0.925f)), 1e-4f);
}

// A PAR or a wash: the type's own field angles, which the zoom scales.
TEST(FixtureSpot, FieldAnglesFromTheType) {
    FixtureType soft = make_type();
    soft.field_to_beam_narrow = 2.0f;  // at the 10 deg beam: a 20 deg field
    soft.field_to_beam_wide = 1.5f;    // at 40 deg: 60 deg
    const auto spot = [&](float zoom) {
        FixtureState s;
        s.zoom_deg = zoom;
        return fixture_spot(make_fixture(), soft, s, 0.0, 0.0, lookup);
    };
    EXPECT_FLOAT_EQ(spot(10.0f).field_angle_deg, 20.0f);
    EXPECT_FLOAT_EQ(spot(40.0f).field_angle_deg, 60.0f);
    EXPECT_FLOAT_EQ(spot(25.0f).field_angle_deg, 25.0f * 1.75f);
    EXPECT_FLOAT_EQ(spot(10.0f).optics.blur, 0.0f);  // a soft profile is no blurred gobo
}

// ---------------------------------------------------------------------------------------------
// Gobos

TEST(FixtureSpot, GoboLookupByImageName) {
    FixtureState s;
    Spot spot = spot_at(s);  // slot 0 of both wheels: open, no second gobo
    EXPECT_EQ(spot.gobo, "open");
    EXPECT_EQ(spot.gobo_index, 0u);
    EXPECT_FALSE(spot.optics.gobo2);

    s.gobos[0].slot = 2;  // Dots
    spot = spot_at(s);
    EXPECT_EQ(spot.gobo, "dots");
    EXPECT_EQ(spot.gobo_index, 2u);
    EXPECT_FALSE(spot.optics.gobo2);

    s.gobos[1].slot = 1;  // Lines on the second wheel
    spot = spot_at(s);
    EXPECT_EQ(spot.gobo_index, 2u);
    ASSERT_TRUE(spot.optics.gobo2);
    EXPECT_EQ(*spot.optics.gobo2, 3u);

    s.gobos[0].slot = 0;  // only the second wheel: the first is open
    spot = spot_at(s);
    EXPECT_EQ(spot.gobo, "open");
    EXPECT_EQ(spot.gobo_index, 0u);
    ASSERT_TRUE(spot.optics.gobo2);
    EXPECT_EQ(*spot.optics.gobo2, 3u);
}

TEST(FixtureSpot, OpenIsFoundByNameWhereverItIs) {
    const std::vector<std::string> gobos{"star", "dots", "open"};
    const GoboLookup find = [&](const std::string& name) -> std::optional<std::size_t> {
        for (std::size_t i = 0; i < gobos.size(); ++i)
            if (gobos[i] == name) return i;
        return std::nullopt;
    };
    FixtureState s;
    Spot spot = fixture_spot(make_fixture(), make_type(), s, 0.0, 0.0, find);
    EXPECT_EQ(spot.gobo_index, 2u);
    s.gobos[0].slot = 1;  // star
    spot = fixture_spot(make_fixture(), make_type(), s, 0.0, 0.0, find);
    EXPECT_EQ(spot.gobo_index, 0u);
    // "mine" is not there: shown open rather than another gobo.
    s.gobos[1].slot = 2;
    spot = fixture_spot(make_fixture(), make_type(), s, 0.0, 0.0, find);
    ASSERT_TRUE(spot.optics.gobo2);
    EXPECT_EQ(*spot.optics.gobo2, 2u);
}

TEST(FixtureSpot, TypeWithoutGoboWheelsIsOpen) {
    FixtureType type = make_type();
    type.gobo_wheels.clear();
    const Spot spot = fixture_spot(make_fixture(), type, FixtureState{}, 0.0, 0.0, lookup);
    EXPECT_EQ(spot.gobo, "open");
    EXPECT_EQ(spot.gobo_index, 0u);
    EXPECT_FALSE(spot.optics.gobo2);
}

TEST(FixtureSpot, IndexedRotation) {
    FixtureState s;
    s.gobos[0].rotation_deg = 45.0f;
    s.gobos[1].rotation_deg = 10.0f;
    const Spot spot = spot_at(s, 5.0);
    EXPECT_FLOAT_EQ(spot.optics.gobo_rotation_deg, 45.0f);
    EXPECT_FLOAT_EQ(spot.optics.gobo2_rotation_deg, 10.0f);
    s.gobos[0].rotation_deg = -30.0f;  // reported in [0, 360)
    EXPECT_FLOAT_EQ(spot_at(s).optics.gobo_rotation_deg, 330.0f);
}

TEST(FixtureSpot, SpinTurnsSixDegreesASecondPerRpm) {
    FixtureState s;
    s.gobos[0].rotation_deg = 10.0f;
    s.gobos[0].spin_rpm = 10.0f;  // 60 deg/s
    EXPECT_FLOAT_EQ(spot_at(s, 0.0).optics.gobo_rotation_deg, 10.0f);
    EXPECT_FLOAT_EQ(spot_at(s, 0.5).optics.gobo_rotation_deg, 40.0f);
    EXPECT_FLOAT_EQ(spot_at(s, 2.0).optics.gobo_rotation_deg, 130.0f);
    EXPECT_NEAR(spot_at(s, 6.0).optics.gobo_rotation_deg, 10.0f, 1e-4f);  // a whole turn
    s.gobos[0].spin_rpm = -15.0f;                                         // the other way, 90 deg/s
    EXPECT_FLOAT_EQ(spot_at(s, 1.0).optics.gobo_rotation_deg, 280.0f);
    // Over an hour the angle stays exact: 10 + 3600 * -90 = 10 (mod 360).
    EXPECT_NEAR(spot_at(s, 3600.0).optics.gobo_rotation_deg, 10.0f, 1e-3f);
    // The second wheel spins on its own.
    s.gobos[1].spin_rpm = 5.0f;
    EXPECT_FLOAT_EQ(spot_at(s, 1.0).optics.gobo2_rotation_deg, 30.0f);
}

TEST(FixtureSpot, ShakeWobblesAboutTheIndexedAngle) {
    FixtureState s;
    s.gobos[0].slot = 1;
    s.gobos[0].rotation_deg = 90.0f;
    s.gobos[0].shake_hz = 2.0f;  // period 0.5 s
    EXPECT_NEAR(spot_at(s, 0.0).optics.gobo_rotation_deg, 90.0f, 1e-4f);
    EXPECT_NEAR(spot_at(s, 0.125).optics.gobo_rotation_deg, 90.0f + kShakeAmplitudeDeg, 1e-4f);
    EXPECT_NEAR(spot_at(s, 0.25).optics.gobo_rotation_deg, 90.0f, 1e-4f);
    EXPECT_NEAR(spot_at(s, 0.375).optics.gobo_rotation_deg, 90.0f - kShakeAmplitudeDeg, 1e-4f);
    EXPECT_NEAR(spot_at(s, 0.1).optics.gobo_rotation_deg, 90.0f + 8.0f * float(std::sin(2.0 * kPi * 2.0 * 0.1)), 1e-4f);
    // No shake: no wobble.
    s.gobos[0].shake_hz = 0.0f;
    EXPECT_FLOAT_EQ(spot_at(s, 0.125).optics.gobo_rotation_deg, 90.0f);
}

// ---------------------------------------------------------------------------------------------
// Prism

TEST(FixtureSpot, PrismFromTheWheel) {
    FixtureState s;
    EXPECT_EQ(spot_at(s).optics.prism_facets, 0);
    s.prism_slot = 1;
    Spot spot = spot_at(s);
    EXPECT_EQ(spot.optics.prism_facets, 3);
    EXPECT_FALSE(spot.optics.prism_linear);
    s.prism_slot = 2;
    spot = spot_at(s);
    EXPECT_EQ(spot.optics.prism_facets, 4);
    EXPECT_TRUE(spot.optics.prism_linear);

    FixtureType no_prism = make_type();
    no_prism.prism_wheel.reset();
    s.prism_slot = 0;
    EXPECT_EQ(fixture_spot(make_fixture(), no_prism, s, 0.0, 0.0, lookup).optics.prism_facets, 0);
}

TEST(FixtureSpot, PrismRotationAndSpin) {
    FixtureState s;
    s.prism_slot = 1;
    s.prism_rotation_deg = 20.0f;
    EXPECT_FLOAT_EQ(spot_at(s, 3.0).optics.prism_rotation_deg, 20.0f);
    s.prism_spin_rpm = 2.5f;  // 15 deg/s
    EXPECT_FLOAT_EQ(spot_at(s, 2.0).optics.prism_rotation_deg, 50.0f);
    s.prism_spin_rpm = -2.5f;
    EXPECT_FLOAT_EQ(spot_at(s, 2.0).optics.prism_rotation_deg, 350.0f);
}

// ---------------------------------------------------------------------------------------------
// Home state

TEST(HomeState, DecodesTheChannelDefaults) {
    const FixtureType type = make_type();
    const FixtureState home = home_state(type, type.modes[0]);
    // Pan 49152 of 0..65535 over -270..270 (135.0041 degrees) and tilt 64 of 0..255 over
    // -135..135 (-67.2353) as the shortest decimals that encode to the same values: 135.01, -67.
    EXPECT_EQ(home.pan_deg, 135.01f);
    EXPECT_EQ(home.tilt_deg, -67.0f);
    EXPECT_FLOAT_EQ(home.zoom_deg, 40.0f);
    EXPECT_EQ(home.shutter, ShutterMode::strobe);
    EXPECT_FLOAT_EQ(home.strobe_hz, 5.0f);
    EXPECT_FLOAT_EQ(home.dimmer, 1.0f);
}

// The centre of a 16-bit pan over 540 degrees, 32768, decodes to 0.004119936 degrees: the look
// holds 0, which encodes to 32768 too, so a show saved from it reads as a designer writes one.
TEST(HomeState, ACentredPanIsZeroWhereDmxGivesTheSameValue) {
    FixtureType type = make_type();
    type.modes[0].channels[0].default_value = 32768;
    const DmxMode& mode = type.modes[0];
    const std::vector<std::uint8_t> slots{128, 0, 64, 255, 200, 255};
    EXPECT_NEAR(decode(type, mode, slots).pan_deg, 0.004119936f, 1e-7f);
    const FixtureState home = home_state(type, mode);
    EXPECT_EQ(home.pan_deg, 0.0f);
    std::vector<std::uint8_t> encoded(6, 0);
    encode(type, mode, home, kAllParams, encoded);
    EXPECT_EQ(encoded[0], 128);
    EXPECT_EQ(encoded[1], 0);
}

TEST(HomeState, NoZoomChannelGivesTheNarrowestBeam) {
    const FixtureType type = make_type();
    const FixtureState home = home_state(type, type.modes[1]);
    EXPECT_FLOAT_EQ(home.zoom_deg, 10.0f);
    EXPECT_FLOAT_EQ(home.pan_deg, -270.0f);
    EXPECT_FLOAT_EQ(home.tilt_deg, 135.0f);
    EXPECT_EQ(home.shutter, ShutterMode::open);  // no shutter channel: FixtureState's default
}

// An LED PAR's RGB mode or a strobe's rate-only mode: the emitters or the shutter are the level.
TEST(HomeState, NoDimmerChannelIsAtFull) {
    const FixtureType type = make_type();
    EXPECT_EQ(home_state(type, type.modes[1]).dimmer, 1.0f);  // pan and tilt only
    FixtureType dimmed = make_type();
    dimmed.modes[1].channels.push_back(channel(Attribute::Dimmer, 1, 0, {{0, 255, RangeKind::linear, 0, 1, 0}}));
    dimmed.modes[1].channels.erase(dimmed.modes[1].channels.begin() + 1);  // the dimmer where tilt was
    EXPECT_EQ(home_state(dimmed, dimmed.modes[1]).dimmer, 0.0f);           // a dimmer at 0 is dark
}

// ---------------------------------------------------------------------------------------------
// frame_spots

TEST(FrameSpots, OneSpotPerFixtureInRigOrder) {
    Show show;
    for (const std::string& name : kGobos) show.gobos.push_back({name, Image{}});
    show.rig.types.push_back(make_type());
    Fixture a = make_fixture();
    Fixture b = make_fixture();
    b.number = 102;
    b.name = "Spot 2";
    show.rig.fixtures = {a, b};
    FixtureState sa, sb;
    sa.gobos[0].slot = 1;  // star
    sb.gobos[0].slot = 2;  // dots
    sb.shutter = ShutterMode::strobe;
    sb.strobe_hz = 10.0f;
    sb.dimmer = 1.0f;
    show.fixture_states = {sa, sb};

    const std::vector<Spot> spots = frame_spots(show, 0.0, 0.1);
    ASSERT_EQ(spots.size(), 2u);
    EXPECT_EQ(spots[0].name, "Spot 1");
    EXPECT_EQ(spots[0].gobo_index, 1u);
    EXPECT_EQ(spots[1].name, "Spot 2");
    EXPECT_EQ(spots[1].gobo_index, 2u);
    EXPECT_NEAR(spots[1].intensity, 0.1f, 1e-6f);
    // The states given instead of the show's: the second fixture's gobo changes, nothing else.
    std::vector<FixtureState> moved = show.fixture_states;
    moved[1].gobos[0].slot = 1;
    const std::vector<Spot> given = frame_spots(show, moved, 0.0, 0.1);
    ASSERT_EQ(given.size(), 2u);
    EXPECT_EQ(given[0].gobo_index, 1u);
    EXPECT_EQ(given[1].gobo_index, 1u);
    EXPECT_EQ(show.find_gobo("dots"), std::optional<std::size_t>(2));
    EXPECT_EQ(show.find_gobo("nope"), std::nullopt);
}

}  // namespace
}  // namespace previs
