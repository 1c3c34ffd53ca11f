// The console's chases as pure functions of time over the demo show's patch: the figure eight's
// pan and tilt at literal times, the gobo and colour steps at their boundaries, the wave, and
// the writes, which cover the chosen fixtures' footprints and nothing else.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <vector>

#include "previs/control/chase.hpp"
#include "previs/core/dmx.hpp"
#include "previs/core/fixture_numbers.hpp"
#include "previs/io/show_file.hpp"

namespace previs::control {
namespace {

class DemoChase : public ::testing::Test {
protected:
    void SetUp() override {
        auto loaded = io::load_show(PREVIS_SOURCE_DIR "/venues/demo/show.json");
        ASSERT_TRUE(loaded) << loaded.error().message;
        show = std::move(*loaded);
    }
    std::vector<std::size_t> numbered(const std::string& text) const {
        return fixtures_numbered(show.rig, *parse_fixture_numbers(text));
    }
    std::vector<ChaseLook> looks(Chase chase, const std::vector<std::size_t>& fixtures, double t) const {
        return chase_looks(chase, show.rig, show.fixture_states, fixtures, t);
    }
    Show show;
};

TEST(Chase, NamesRoundTrip) {
    for (const Chase c : {Chase::figure8, Chase::gobo, Chase::color, Chase::wave})
        EXPECT_EQ(parse_chase(chase_name(c)), c) << chase_name(c);
    EXPECT_EQ(chase_name(Chase::figure8), "figure8");
    EXPECT_EQ(chase_name(Chase::color), "color");
    EXPECT_EQ(parse_chase("Figure8"), std::nullopt);
    EXPECT_EQ(parse_chase("colour"), std::nullopt);
    EXPECT_EQ(parse_chase(""), std::nullopt);
}

TEST_F(DemoChase, FigureEightAtLiteralTimes) {
    const std::vector<std::size_t> chosen = numbered("101-102");
    ASSERT_EQ(chosen, (std::vector<std::size_t>{0, 1}));
    const FixtureState& a = show.fixture_states[0];
    const FixtureState& b = show.fixture_states[1];

    std::vector<ChaseLook> at = looks(Chase::figure8, chosen, 0.0);
    ASSERT_EQ(at.size(), 2u);
    EXPECT_NEAR(at[0].state.pan_deg, a.pan_deg, 1e-4f);  // the figure's centre is the base look
    EXPECT_NEAR(at[0].state.tilt_deg, a.tilt_deg, 1e-4f);
    EXPECT_EQ(at[0].state.dimmer, 1.0f);
    EXPECT_EQ(at[0].state.shutter, ShutterMode::open);
    EXPECT_EQ(at[0].params,
              param_bit(Param::Pan) | param_bit(Param::Tilt) | param_bit(Param::Dimmer) | param_bit(Param::Shutter1));
    EXPECT_EQ(at[0].state.gobos[0].slot, a.gobos[0].slot);  // the rest of the look stays
    EXPECT_EQ(at[0].state.color_slot, a.color_slot);

    at = looks(Chase::figure8, chosen, 0.5);  // an eighth of the period: 25 sin 45, 12 sin 90
    EXPECT_NEAR(at[0].state.pan_deg, a.pan_deg + 17.6777f, 1e-3f);
    EXPECT_NEAR(at[0].state.tilt_deg, a.tilt_deg + 12.0f, 1e-3f);
    // The second of two runs half a period behind: 25 sin -135, 12 sin -270.
    EXPECT_NEAR(at[1].state.pan_deg, b.pan_deg - 17.6777f, 1e-3f);
    EXPECT_NEAR(at[1].state.tilt_deg, b.tilt_deg + 12.0f, 1e-3f);

    at = looks(Chase::figure8, chosen, 1.0);  // a quarter: the widest pan, tilt back through the centre
    EXPECT_NEAR(at[0].state.pan_deg, a.pan_deg + 25.0f, 1e-3f);
    EXPECT_NEAR(at[0].state.tilt_deg, a.tilt_deg, 1e-3f);
    EXPECT_NEAR(at[1].state.pan_deg, b.pan_deg - 25.0f, 1e-3f);

    at = looks(Chase::figure8, chosen, 1.5);
    EXPECT_NEAR(at[0].state.pan_deg, a.pan_deg + 17.6777f, 1e-3f);
    EXPECT_NEAR(at[0].state.tilt_deg, a.tilt_deg - 12.0f, 1e-3f);

    at = looks(Chase::figure8, chosen, 3.0);
    EXPECT_NEAR(at[0].state.pan_deg, a.pan_deg - 25.0f, 1e-3f);

    at = looks(Chase::figure8, chosen, 4.0);  // a whole period: back at the start
    EXPECT_NEAR(at[0].state.pan_deg, a.pan_deg, 1e-3f);
    EXPECT_NEAR(at[0].state.tilt_deg, a.tilt_deg, 1e-3f);
}

TEST_F(DemoChase, GoboStepsAtHalfSecondBoundaries) {
    // 101: a Spot 60, eight gobos past the open slot; 102: a Profile 1200, seven.
    const std::vector<std::size_t> chosen = numbered("101-102");
    const auto slots = [&](double t) {
        const std::vector<ChaseLook> at = looks(Chase::gobo, chosen, t);
        return std::array<int, 2>{at[0].state.gobos[0].slot, at[1].state.gobos[0].slot};
    };
    EXPECT_EQ(slots(0.0), (std::array<int, 2>{1, 1}));
    EXPECT_EQ(slots(0.499), (std::array<int, 2>{1, 1}));
    EXPECT_EQ(slots(0.5), (std::array<int, 2>{2, 2}));
    EXPECT_EQ(slots(0.999), (std::array<int, 2>{2, 2}));
    EXPECT_EQ(slots(1.0), (std::array<int, 2>{3, 3}));
    EXPECT_EQ(slots(3.0), (std::array<int, 2>{7, 7}));
    EXPECT_EQ(slots(3.5), (std::array<int, 2>{8, 1}));  // the profile's wheel comes round first
    // The chase is an eight-step effect: each pass starts again at slot 1 on every wheel (the
    // profile's seven gobos wrap within a pass rather than running on to 2).
    EXPECT_EQ(slots(4.0), (std::array<int, 2>{1, 1}));
    const std::vector<ChaseLook> at = looks(Chase::gobo, chosen, 0.0);
    EXPECT_EQ(at[0].params, param_bit(Param::Gobo1) | param_bit(Param::Dimmer) | param_bit(Param::Shutter1));
    EXPECT_EQ(at[1].state.dimmer, 1.0f);
    EXPECT_EQ(at[1].state.gobos[1].slot, show.fixture_states[1].gobos[1].slot);  // the other wheel stays
}

TEST_F(DemoChase, ColorStepsThroughWheelSlots) {
    const std::vector<std::size_t> chosen = numbered("103");  // a Beam 190: red, ..., yellow, ...
    ASSERT_EQ(chosen.size(), 1u);
    const Wheel& wheel = *show.rig.types[show.rig.fixtures[chosen[0]].type].color_wheel;
    const auto slot_name = [&](double t) {
        return wheel.slots[static_cast<std::size_t>(looks(Chase::color, chosen, t)[0].state.color_slot)].name;
    };
    EXPECT_EQ(slot_name(0.0), "Red");
    EXPECT_EQ(slot_name(0.49), "Red");
    EXPECT_EQ(slot_name(0.5), "Yellow");
    EXPECT_EQ(slot_name(1.0), "Green");
    EXPECT_EQ(slot_name(1.5), "Cyan");
    EXPECT_EQ(slot_name(2.0), "Blue");
    EXPECT_EQ(slot_name(3.0), "Red");  // six steps, round again
    const ChaseLook look = looks(Chase::color, chosen, 0.0)[0];
    EXPECT_EQ(look.state.color, wheel.slots[1].color);
    EXPECT_EQ(look.params, param_bit(Param::Color) | param_bit(Param::Dimmer) | param_bit(Param::Shutter1));
}

TEST(Chase, ColorMixesWhereThereIsNoWheel) {
    FixtureType wash;
    wash.rgb = true;
    DmxMode mode;
    mode.name = "RGB";
    mode.footprint = 3;
    for (const Attribute a : {Attribute::ColorAdd_R, Attribute::ColorAdd_G, Attribute::ColorAdd_B}) {
        DmxChannel c;
        c.attribute = a;
        c.coarse = static_cast<int>(mode.channels.size());
        c.ranges = {DmxRange{0, 255, RangeKind::linear, 0.0f, 1.0f, 0}};
        mode.channels.push_back(c);
    }
    wash.modes.push_back(mode);
    Rig rig;
    rig.types.push_back(wash);
    rig.fixtures.push_back(Fixture{1, "Wash", 0, "RGB", 1, 1, {}, {}});
    const std::vector<FixtureState> base(1);
    const std::vector<std::size_t> chosen{0};
    EXPECT_EQ(chase_looks(Chase::color, rig, base, chosen, 0.0)[0].state.color, glm::vec3(1.0f, 0.0f, 0.0f));
    EXPECT_EQ(chase_looks(Chase::color, rig, base, chosen, 0.75)[0].state.color, glm::vec3(1.0f, 1.0f, 0.0f));
    const std::vector<ChaseLook> looks = chase_looks(Chase::color, rig, base, chosen, 2.5);
    EXPECT_EQ(looks[0].state.color, glm::vec3(1.0f, 0.0f, 1.0f));
    EXPECT_EQ(looks[0].params, param_bit(Param::Color));  // the mode has no dimmer or shutter
    const std::vector<FootprintWrite> writes = chase_writes(rig, chosen, looks);
    ASSERT_EQ(writes.size(), 1u);
    EXPECT_EQ(writes[0].values, (std::vector<std::uint16_t>{255, 0, 255}));
}

TEST_F(DemoChase, WaveTravelsAcrossTheFixtures) {
    const std::vector<std::size_t> chosen = numbered("101-104");
    const auto dimmers = [&](double t) {
        std::vector<float> d;
        for (const ChaseLook& l : looks(Chase::wave, chosen, t)) d.push_back(l.state.dimmer);
        return d;
    };
    const std::vector<float> start = dimmers(0.0);  // fixture k is k/4 of a period behind
    ASSERT_EQ(start.size(), 4u);
    EXPECT_NEAR(start[0], 0.5f, 1e-5f);
    EXPECT_NEAR(start[1], 0.0f, 1e-5f);
    EXPECT_NEAR(start[2], 0.5f, 1e-5f);
    EXPECT_NEAR(start[3], 1.0f, 1e-5f);
    // A quarter period on, each has the level the one before it had: the wave moves along.
    const std::vector<float> later = dimmers(0.5);
    EXPECT_NEAR(later[0], 1.0f, 1e-5f);
    EXPECT_NEAR(later[1], 0.5f, 1e-5f);
    EXPECT_NEAR(later[2], 0.0f, 1e-5f);
    EXPECT_NEAR(later[3], 0.5f, 1e-5f);
    const std::vector<ChaseLook> at = looks(Chase::wave, chosen, 0.0);
    EXPECT_EQ(at[0].params, param_bit(Param::Dimmer) | param_bit(Param::Shutter1));
    EXPECT_EQ(at[0].state.pan_deg, show.fixture_states[chosen[0]].pan_deg);
}

TEST_F(DemoChase, WritesCoverOnlyTheChosenFootprints) {
    const std::vector<std::size_t> chosen = numbered("201, 102");  // rig order: 102 first
    ASSERT_EQ(chosen, (std::vector<std::size_t>{1, 15}));          // 201 after 101-107 and the profiles 111-118
    const std::vector<ChaseLook> at = looks(Chase::figure8, chosen, 1.0);
    const std::vector<FootprintWrite> writes = chase_writes(show.rig, chosen, at);
    // 102: a Profile 1200 Extended (32 slots) at 1.9; 201: a Spot 60 (8 slots) at 2.1.
    ASSERT_EQ(writes.size(), 2u);
    EXPECT_EQ(writes[0].fixture, 1u);
    EXPECT_EQ(writes[0].universe, 1);
    EXPECT_EQ(writes[0].slot, 9);
    EXPECT_EQ(writes[0].values.size(), 32u);
    EXPECT_EQ(writes[1].fixture, 15u);
    EXPECT_EQ(writes[1].universe, 2);
    EXPECT_EQ(writes[1].slot, 1);
    EXPECT_EQ(writes[1].values.size(), 8u);

    // Applied to universes holding a marker, only those slots change, and they decode to the looks.
    std::vector<Universe> universes(2);
    for (Universe& u : universes) u.slots.fill(0xAA);
    for (const FootprintWrite& w : writes)
        for (std::size_t i = 0; i < w.values.size(); ++i) {
            ASSERT_LE(w.values[i], 255u);
            universes[static_cast<std::size_t>(w.universe - 1)].slots[static_cast<std::size_t>(w.slot - 1) + i] =
                static_cast<std::uint8_t>(w.values[i]);
        }
    for (int u = 1; u <= 2; ++u)
        for (int s = 1; s <= kSlotsPerUniverse; ++s) {
            const bool written = (u == 1 && s >= 9 && s <= 40) || (u == 2 && s <= 8);
            const std::uint8_t slot = universes[static_cast<std::size_t>(u - 1)].slots[static_cast<std::size_t>(s - 1)];
            if (!written) {
                EXPECT_EQ(slot, 0xAA) << u << "." << s;
            }
        }
    for (std::size_t k = 0; k < chosen.size(); ++k) {
        const Fixture& f = show.rig.fixtures[chosen[k]];
        const FixtureType& type = show.rig.types[f.type];
        const DmxMode& mode = *type.find_mode(f.mode);
        const std::span<const std::uint8_t> footprint(universes[static_cast<std::size_t>(f.universe - 1)].slots.data() +
                                                          (f.address - 1),
                                                      static_cast<std::size_t>(mode.footprint));
        const FixtureState d = decode(type, mode, footprint);
        const float step = mode.channels[0].fine ? 0.01f : 540.0f / 255.0f / 2.0f + 1e-3f;
        EXPECT_NEAR(d.pan_deg, at[k].state.pan_deg, step) << f.number;
        EXPECT_NEAR(d.tilt_deg, at[k].state.tilt_deg, step) << f.number;
        EXPECT_EQ(d.dimmer, 1.0f) << f.number;
        EXPECT_EQ(d.shutter, ShutterMode::open) << f.number;
        EXPECT_EQ(d.gobos[0].slot, show.fixture_states[chosen[k]].gobos[0].slot) << f.number;  // the base look
    }
}

TEST(Chase, LongFootprintsAreSplitIntoRequests) {
    FixtureType big;
    DmxMode mode;
    mode.name = "Pixels";
    mode.footprint = 300;
    DmxChannel dimmer;
    dimmer.attribute = Attribute::Dimmer;
    dimmer.coarse = 299;
    dimmer.ranges = {DmxRange{0, 255, RangeKind::linear, 0.0f, 1.0f, 0}};
    mode.channels.push_back(dimmer);
    big.modes.push_back(mode);
    big.dimmer_curve = DimmerCurve::linear;
    Rig rig;
    rig.types.push_back(big);
    rig.fixtures.push_back(Fixture{1, "Big", 0, "Pixels", 2, 200, {}, {}});
    const std::vector<FixtureState> base(1);
    const std::vector<std::size_t> chosen{0};
    const std::vector<FootprintWrite> writes =
        chase_writes(rig, chosen, chase_looks(Chase::gobo, rig, base, chosen, 0.0));
    ASSERT_EQ(writes.size(), 3u);
    EXPECT_EQ(writes[0].slot, 200);
    EXPECT_EQ(writes[0].values.size(), 123u);
    EXPECT_EQ(writes[1].slot, 323);
    EXPECT_EQ(writes[1].values.size(), 123u);
    EXPECT_EQ(writes[2].slot, 446);
    EXPECT_EQ(writes[2].values.size(), 54u);
    EXPECT_EQ(writes[2].values.back(), 255);  // the dimmer, on the footprint's last slot
    for (const FootprintWrite& w : writes) EXPECT_EQ(w.universe, 2);
    EXPECT_EQ(chase_writes(rig, chosen, chase_looks(Chase::gobo, rig, base, chosen, 0.0), 100).size(), 3u);
    EXPECT_EQ(chase_writes(rig, chosen, chase_looks(Chase::gobo, rig, base, chosen, 0.0), 300).size(), 1u);
}

}  // namespace
}  // namespace previs::control
