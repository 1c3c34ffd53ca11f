// The effects engine at literal times: phase spread over the members' order, blocks, groups and
// wings, the waveforms (square's duty, steps, wheel steps wrapping), shapes in degrees and in metres,
// direction, fades in and out, a cell member, and members following a rig edit.
#include <gtest/gtest.h>

#include <vector>

#include "previs/core/aim.hpp"
#include "previs/core/effect.hpp"
#include "previs/core/preset.hpp"

namespace previs {
namespace {

// `n` heads in a row 2 m up, each at dimmer 0.5 and pan 0, tilt 0 in the look. The type has a gobo
// wheel of three gobos past the open slot and three cells.
struct Heads {
    Rig rig;
    std::vector<FixtureState> states;
};
Heads heads(int n) {
    Heads h;
    FixtureType type;
    type.name = "Head";
    Wheel gobos;
    gobos.slots.resize(4);
    type.gobo_wheels.push_back(gobos);
    type.cells.resize(3);
    h.rig.types.push_back(type);
    for (int i = 0; i < n; ++i) {
        Fixture f;
        f.number = 101 + i;
        f.mode = "Basic";
        f.position = {float(i), 0.0f, 2.0f};
        h.rig.fixtures.push_back(f);
    }
    FixtureState base;
    base.dimmer = 0.5f;
    h.states.assign(std::size_t(n), base);
    return h;
}

std::vector<CellRef> members(int n) {
    std::vector<CellRef> m;
    for (int i = 0; i < n; ++i) m.push_back({std::size_t(i), std::nullopt});
    return m;
}

Effect dimmer_wave(Waveform w, int n) {
    Effect e;
    e.param = Param::Dimmer;
    e.waveform = w;
    e.size = 0.5f;
    e.rate_hz = 1.0;
    e.spread_deg = 360.0;
    e.members = members(n);
    return e;
}

// Every member's dimmer with `e` started at 0, at t.
std::vector<float> dimmers(const Effect& e, int n, double t, std::optional<double> stop = std::nullopt) {
    Heads h = heads(n);
    apply_effect(h.rig, {e, 0.0, stop, std::nullopt}, {t, std::nullopt}, h.states);
    std::vector<float> out;
    for (const FixtureState& s : h.states) out.push_back(s.dimmer);
    return out;
}

void expect_near(const std::vector<float>& got, const std::vector<float>& want) {
    ASSERT_EQ(got.size(), want.size());
    for (std::size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], want[i], 1e-5f) << "member " << i;
}

TEST(Effect, SpreadLagsEachMemberBehindTheOneBefore) {
    // 360 over four members: a quarter period each. Sine about 0.5 with size 0.5.
    const Effect e = dimmer_wave(Waveform::sine, 4);
    expect_near(dimmers(e, 4, 0.0), {0.5f, 0.0f, 0.5f, 1.0f});
    expect_near(dimmers(e, 4, 0.25), {1.0f, 0.5f, 0.0f, 0.5f});
    expect_near(dimmers(e, 4, 1.0), {0.5f, 0.0f, 0.5f, 1.0f});  // a period later, the same
    EXPECT_EQ(member_offset_deg(e, 3, 4), 270.0);
}

TEST(Effect, BlocksGroupsAndWings) {
    Effect e = dimmer_wave(Waveform::square, 4);  // duty 0.5: 1 for the first half period, then 0
    e.blocks = 2;                                 // 1 2 | 3 4 share: half a period apart
    expect_near(dimmers(e, 4, 0.1), {1.0f, 1.0f, 0.0f, 0.0f});
    e.blocks = 1;
    e.groups = 2;  // every second member shares
    expect_near(dimmers(e, 4, 0.1), {1.0f, 0.0f, 1.0f, 0.0f});
    e.groups = 0;
    e.wings = 2;  // 1 2 | 2 1: the second wing mirrored
    expect_near(dimmers(e, 4, 0.1), {1.0f, 0.0f, 0.0f, 1.0f});

    // Six members in two wings of three: offsets 0, 120, 240 | 240, 120, 0 on a ramp from 0 to 1.
    Effect ramp = dimmer_wave(Waveform::ramp_up, 6);
    ramp.wings = 2;
    expect_near(dimmers(ramp, 6, 0.0), {0.0f, 0.666667f, 0.333333f, 0.333333f, 0.666667f, 0.0f});
    EXPECT_EQ(member_offset_deg(ramp, 3, 6), 240.0);

    // Blocks of two within wings: 8 members, wings 2, blocks 2: slots 0 0 1 1 | 1 1 0 0.
    Effect both = dimmer_wave(Waveform::square, 8);
    both.wings = 2;
    both.blocks = 2;
    expect_near(dimmers(both, 8, 0.1), {1.0f, 1.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 1.0f});
}

TEST(Effect, SquareDutyAndTriangle) {
    Effect e = dimmer_wave(Waveform::square, 1);
    e.duty = 0.25f;
    expect_near(dimmers(e, 1, 0.2), {1.0f});
    expect_near(dimmers(e, 1, 0.3), {0.0f});
    expect_near(dimmers(e, 1, 1.2), {1.0f});
    Effect tri = dimmer_wave(Waveform::triangle, 1);
    expect_near(dimmers(tri, 1, 0.125), {0.75f});
    expect_near(dimmers(tri, 1, 0.5), {0.5f});
    expect_near(dimmers(tri, 1, 0.75), {0.0f});
}

TEST(Effect, StepsAreAbsoluteValues) {
    Effect e = dimmer_wave(Waveform::steps, 1);
    e.steps = {0.0f, 1.0f, 0.25f};  // a third of a second each at 1 Hz
    expect_near(dimmers(e, 1, 0.0), {0.0f});
    expect_near(dimmers(e, 1, 0.34), {1.0f});
    expect_near(dimmers(e, 1, 0.7), {0.25f});
    expect_near(dimmers(e, 1, 1.0), {0.0f});
}

TEST(Effect, WheelStepsWrapRoundTheSlotsPastOpen) {
    Heads h = heads(1);
    Effect e;
    e.param = Param::Gobo1;
    e.waveform = Waveform::steps;
    e.steps = {1, 2, 3, 4, 5};  // the wheel has three gobos: 4 and 5 come round as 1 and 2
    e.rate_hz = 0.2;            // a second a step
    e.members = members(1);
    std::vector<int> slots;
    for (double t : {0.5, 1.5, 2.5, 3.5, 4.5}) {
        std::vector<FixtureState> s = h.states;
        apply_effect(h.rig, {e, 0.0, std::nullopt, std::nullopt}, {t, std::nullopt}, s);
        slots.push_back(s[0].gobos[0].slot);
    }
    EXPECT_EQ(slots, (std::vector<int>{1, 2, 3, 1, 2}));
}

TEST(Effect, ValuesAreClampedToTheRange) {
    Effect e = dimmer_wave(Waveform::sine, 1);
    e.size = 2.0f;
    expect_near(dimmers(e, 1, 0.25), {1.0f});
    expect_near(dimmers(e, 1, 0.75), {0.0f});
}

TEST(Effect, FadesInAndOut) {
    Effect e = dimmer_wave(Waveform::sine, 1);
    e.size = 0.4f;
    e.rate_hz = 0.25;
    e.fade_in_s = 2.0;
    e.fade_out_s = 1.0;
    expect_near(dimmers(e, 1, 0.0), {0.5f});  // nothing yet
    expect_near(dimmers(e, 1, 1.0), {0.7f});  // the crest, half faded in: 0.5 + 0.5 * 0.4
    expect_near(dimmers(e, 1, 5.0), {0.9f});  // in whole
    // Stopped at 5: half faded out at 5.5, where the wave is at sin(135 deg).
    expect_near(dimmers(e, 1, 5.5, 5.0), {0.5f + 0.5f * 0.4f * 0.70710677f});
    expect_near(dimmers(e, 1, 6.0, 5.0), {0.5f});
    EXPECT_TRUE(effect_ended({e, 0.0, 5.0, std::nullopt}, 6.0));
    EXPECT_FALSE(effect_ended({e, 0.0, 5.0, std::nullopt}, 5.9));
    // Without a fade out it stops at once.
    e.fade_out_s = 0.0;
    expect_near(dimmers(e, 1, 5.0, 5.0), {0.5f});
}

TEST(Effect, DirectionReverseAndBounce) {
    Effect e = dimmer_wave(Waveform::ramp_up, 1);
    e.direction = Direction::reverse;
    expect_near(dimmers(e, 1, 0.25), {0.75f});  // the ramp runs down: phase 0.75
    e.direction = Direction::bounce;
    expect_near(dimmers(e, 1, 0.25), {0.25f});  // forward over the first period
    expect_near(dimmers(e, 1, 1.25), {0.75f});  // back over the second: phase 0.75
}

TEST(Effect, AStillsPhaseShowsTheEffectWhole) {
    Effect e = dimmer_wave(Waveform::sine, 4);
    e.fade_in_s = 10.0;
    Heads h = heads(4);
    apply_effect(h.rig, {e, 3.0, std::nullopt, std::nullopt}, {3.0, 0.25}, h.states);
    EXPECT_NEAR(h.states[0].dimmer, 1.0f, 1e-5f);  // phase 0.25 of member 1, fade complete
    EXPECT_NEAR(h.states[2].dimmer, 0.0f, 1e-5f);
}

TEST(Effect, CircleInDegrees) {
    Heads h = heads(4);
    Effect e;
    e.shape = Shape::circle;
    e.size = 20.0f;
    e.height = 10.0f;
    e.spread_deg = 360.0;
    e.members = members(4);
    apply_effect(h.rig, {e, 0.0, std::nullopt, std::nullopt}, {0.0, std::nullopt}, h.states);
    EXPECT_NEAR(h.states[0].pan_deg, 0.0f, 1e-4f);  // the top of the circle
    EXPECT_NEAR(h.states[0].tilt_deg, 10.0f, 1e-4f);
    EXPECT_NEAR(h.states[1].pan_deg, -20.0f, 1e-4f);  // a quarter behind
    EXPECT_NEAR(h.states[1].tilt_deg, 0.0f, 1e-4f);
    EXPECT_NEAR(h.states[2].tilt_deg, -10.0f, 1e-4f);
    EXPECT_EQ(h.states[0].dimmer, 0.5f);  // the rest stays
    EXPECT_EQ(e.params(), param_bit(Param::Pan) | param_bit(Param::Tilt));
}

TEST(Effect, FigureEightAndLineInDegrees) {
    Heads h = heads(1);
    Effect e;
    e.shape = Shape::figure8;
    e.size = 25.0f;
    e.height = 12.0f;
    e.rate_hz = 0.25;
    e.members = members(1);
    std::vector<FixtureState> s = h.states;
    apply_effect(h.rig, {e, 0.0, std::nullopt, std::nullopt}, {0.5, std::nullopt}, s);
    EXPECT_NEAR(s[0].pan_deg, 17.6777f, 1e-3f);  // 25 sin 45, 12 sin 90
    EXPECT_NEAR(s[0].tilt_deg, 12.0f, 1e-3f);
    e.shape = Shape::line;
    e.height.reset();  // a line's height is 0 unless given
    s = h.states;
    apply_effect(h.rig, {e, 0.0, std::nullopt, std::nullopt}, {1.0, std::nullopt}, s);
    EXPECT_NEAR(s[0].pan_deg, 25.0f, 1e-3f);
    EXPECT_NEAR(s[0].tilt_deg, 0.0f, 1e-3f);
}

TEST(Effect, MetresAimEachMemberAtThePoint) {
    Heads h = heads(2);
    Effect e;
    e.shape = Shape::line;
    e.space = ShapeSpace::metres;
    e.around = {0.0f, 3.0f, 0.0f};
    e.size = 1.0f;
    e.rate_hz = 1.0;
    e.members = members(2);
    apply_effect(h.rig, {e, 0.0, std::nullopt, std::nullopt}, {0.25, std::nullopt}, h.states);
    // At a quarter period both aim at (1, 3, 0), 101 from (0, 0, 2) and 102 from (1, 0, 2).
    for (std::size_t i = 0; i < 2; ++i) {
        const auto want = aim_at(h.rig.fixtures[i], h.rig.types[0], {1.0f, 3.0f, 0.0f}, {0.0f, 0.0f});
        ASSERT_TRUE(want);
        EXPECT_EQ(h.states[i].pan_deg, want->pan_deg) << i;
        EXPECT_EQ(h.states[i].tilt_deg, want->tilt_deg) << i;
    }
    EXPECT_NE(h.states[0].pan_deg, h.states[1].pan_deg);
}

// A shape around a position preset: in metres each member goes round the point the preset gives
// it (its own, else the one for all), in degrees round the preset's pan and tilt; without the
// preset, round `around` and the underlying value.
TEST(Effect, AShapeGoesRoundAPositionPreset) {
    Heads h = heads(2);
    Preset focus{.feature = Feature::position, .number = 3, .point = glm::vec3(0.0f, 3.0f, 0.0f)};
    focus.fixtures = {{1, PresetValue{.point = glm::vec3(2.0f, 1.0f, 0.0f)}}};
    const std::vector<Preset> presets{focus};
    Effect e;
    e.shape = Shape::line;
    e.space = ShapeSpace::metres;
    e.around = {9.0f, 9.0f, 0.0f};
    e.around_preset = 3;
    e.size = 1.0f;
    e.rate_hz = 1.0;
    e.members = members(2);
    const auto aimed_at = [&](const std::vector<FixtureState>& s, std::size_t i, glm::vec3 point) {
        const auto want = aim_at(h.rig.fixtures[i], h.rig.types[0], point, {0.0f, 0.0f});
        ASSERT_TRUE(want);
        EXPECT_EQ(s[i].pan_deg, want->pan_deg) << i;
        EXPECT_EQ(s[i].tilt_deg, want->tilt_deg) << i;
    };
    std::vector<FixtureState> s = h.states;
    apply_effect(h.rig, {e, 0.0, std::nullopt, std::nullopt}, {0.25, std::nullopt}, s, {}, &presets);
    aimed_at(s, 0, {1.0f, 3.0f, 0.0f});  // the point for all, 1 m along X at a quarter period
    aimed_at(s, 1, {3.0f, 1.0f, 0.0f});  // its own
    const std::vector<Preset> none;
    s = h.states;
    apply_effect(h.rig, {e, 0.0, std::nullopt, std::nullopt}, {0.25, std::nullopt}, s, {}, &none);
    aimed_at(s, 0, {10.0f, 9.0f, 0.0f});
    aimed_at(s, 1, {10.0f, 9.0f, 0.0f});

    Preset values{.feature = Feature::position, .number = 3};
    FixtureState at{};
    at.pan_deg = 10.0f;
    at.tilt_deg = 20.0f;
    values.types = {{0, PresetValue{.params = param_bit(Param::Pan) | param_bit(Param::Tilt), .values = at}}};
    const std::vector<Preset> in_degrees{values};
    e.shape = Shape::circle;
    e.space = ShapeSpace::degrees;
    e.size = 5.0f;
    s = h.states;
    apply_effect(h.rig, {e, 0.0, std::nullopt, std::nullopt}, {0.0, std::nullopt}, s, {}, &in_degrees);
    for (std::size_t i = 0; i < 2; ++i) {
        EXPECT_FLOAT_EQ(s[i].pan_deg, 10.0f) << i;   // sin 0
        EXPECT_FLOAT_EQ(s[i].tilt_deg, 25.0f) << i;  // 20 + 5 cos 0
    }
}

TEST(Effect, ACellMemberMovesItsCell) {
    Heads h = heads(1);
    Effect e = dimmer_wave(Waveform::square, 0);
    e.members = {{0, 1}};  // 101.2
    e.size = 1.0f;         // the cell at full 1: 1 + 1, clamped
    apply_effect(h.rig, {e, 0.0, std::nullopt, std::nullopt}, {0.75, std::nullopt}, h.states);
    ASSERT_EQ(h.states[0].cells.size(), 3u);
    EXPECT_EQ(h.states[0].cells[0].dimmer, 1.0f);
    EXPECT_EQ(h.states[0].cells[1].dimmer, 0.0f);  // the low half: 1 - 1
    EXPECT_EQ(h.states[0].dimmer, 0.5f);           // the fixture's own stays
}

TEST(Effect, HeldParamsAreMarked) {
    Heads h = heads(2);
    Effect e = dimmer_wave(Waveform::sine, 0);
    e.members = {{1, std::nullopt}};
    std::vector<ParamSet> held(2);
    apply_effect(h.rig, {e, 0.0, std::nullopt, std::nullopt}, {0.0, std::nullopt}, h.states, held);
    EXPECT_EQ(held[0], ParamSet{});
    EXPECT_EQ(held[1], param_bit(Param::Dimmer));
}

TEST(Effect, MembersFollowARigEdit) {
    Effect e;
    e.members = {{2, std::nullopt}, {0, 1}, {1, std::nullopt}};
    // Fixture 1 is gone; 2 is now 0, 0 is now 1.
    const std::vector<std::optional<std::size_t>> previous{2, 0};
    EXPECT_TRUE(remap_effect_members(e, previous));
    EXPECT_EQ(e.members, (std::vector<CellRef>{{0, std::nullopt}, {1, 1}}));  // the order kept
}

TEST(Effect, NamesRoundTrip) {
    for (const Waveform w : {Waveform::sine, Waveform::triangle, Waveform::square, Waveform::ramp_up,
                             Waveform::ramp_down, Waveform::steps})
        EXPECT_EQ(parse_waveform(waveform_name(w)), w);
    EXPECT_EQ(parse_shape("figure8"), Shape::figure8);
    EXPECT_EQ(parse_direction("bounce"), Direction::bounce);
    EXPECT_EQ(parse_waveform("Sine"), std::nullopt);
    EXPECT_TRUE(waves_param(Param::Zoom));
    EXPECT_FALSE(waves_param(Param::Gobo1));
    EXPECT_TRUE(steps_param(Param::Gobo1));
    EXPECT_TRUE(steps_param(Param::Color));
    EXPECT_FALSE(steps_param(Param::Shutter1));
}

}  // namespace
}  // namespace previs
