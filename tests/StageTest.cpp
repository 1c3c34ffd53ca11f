// The stage merge: latest change takes precedence per parameter, the programmer on top, the show's
// look underneath, and the network's silence timeout holding or releasing - all on a jumped clock.
#include <gtest/gtest.h>

#include "previs/core/param.hpp"
#include "previs/core/rig_motion.hpp"
#include "previs/core/stage.hpp"

namespace previs {
namespace {

using namespace std::chrono_literals;

Stage::Time at(std::chrono::duration<double> t) {
    return Stage::Time{} + std::chrono::duration_cast<Stage::Clock::duration>(t) + 1000s;
}

FixtureState with_dimmer(float d) {
    FixtureState s;
    s.dimmer = d;
    return s;
}

const ParamSet kDimmer = param_bit(Param::Dimmer);

Stage two_fixtures(StageSettings settings = {}) {
    std::vector<FixtureState> base(2);
    base[0].dimmer = 0.1f;
    base[1].dimmer = 0.2f;
    return Stage(base, settings);
}

TEST(Param, NamesRoundTripAndAreGdtf) {
    for (std::size_t i = 0; i < kParamCount; ++i) {
        const Param p = static_cast<Param>(i);
        EXPECT_EQ(parse_param(param_name(p)), p);
    }
    EXPECT_EQ(param_name(Param::Gobo1Pos), "Gobo1Pos");
    EXPECT_EQ(parse_param("Shutter1"), Param::Shutter1);
    EXPECT_EQ(parse_param("pan"), std::nullopt);
    EXPECT_EQ(param_group(Param::Tilt), ParamGroup::position);
    EXPECT_EQ(param_group(Param::Color), ParamGroup::color);
    EXPECT_EQ(param_group(Param::Gobo2), ParamGroup::beam);
    EXPECT_EQ(param_group(Param::Shutter1), ParamGroup::intensity);
    // A hazer's output and fan are timed with the light.
    EXPECT_EQ(parse_param("Haze1"), Param::Haze1);
    EXPECT_EQ(param_name(Param::Fan1), "Fan1");
    EXPECT_EQ(param_group(Param::Haze1), ParamGroup::intensity);
    EXPECT_EQ(param_group(Param::Fan1), ParamGroup::intensity);
}

TEST(Param, HazerOutputAndFanAreTheirOwnParameters) {
    FixtureState from;
    from.haze_output = 0.6f;
    from.fan = 0.5f;
    FixtureState to;
    copy_param(Param::Haze1, from, to);
    EXPECT_EQ(to.haze_output, 0.6f);
    EXPECT_EQ(to.fan, 0.0f);
    EXPECT_TRUE(same_param(Param::Haze1, from, to));
    EXPECT_FALSE(same_param(Param::Fan1, from, to));
    copy_param(Param::Fan1, from, to);
    EXPECT_EQ(to, from);
}

TEST(Param, CopyMovesOnlyThatParameter) {
    FixtureState from;
    from.pan_deg = 30;
    from.tilt_deg = 40;
    from.gobos[1].slot = 3;
    from.gobos[1].rotation_deg = 45;
    from.color = {1, 0, 0};
    from.color_slot = 2;
    FixtureState to;
    copy_param(Param::Gobo2, from, to);
    EXPECT_EQ(to.gobos[1].slot, 3);
    EXPECT_EQ(to.gobos[1].rotation_deg, 0.0f);
    EXPECT_EQ(to.pan_deg, 0.0f);
    EXPECT_FALSE(same_param(Param::Gobo2Pos, from, to));
    EXPECT_TRUE(same_param(Param::Gobo2, from, to));
    copy_param(Param::Color, from, to);
    EXPECT_EQ(to.color, glm::vec3(1, 0, 0));
    EXPECT_EQ(to.color_slot, 2);
    EXPECT_TRUE(same_param(Param::Tilt, FixtureState{}, to));
}

TEST(Param, ModeParamsFollowTheChannels) {
    DmxMode mode;
    DmxChannel pan;
    pan.attribute = Attribute::Pan;
    DmxChannel cyan;
    cyan.attribute = Attribute::ColorSub_C;
    DmxChannel gobo;
    gobo.attribute = Attribute::Gobo1;
    gobo.ranges = {{0, 127, RangeKind::slot}, {128, 255, RangeKind::spin, -10, 10}};
    mode.channels = {pan, cyan, gobo};
    ParamSet expected =
        param_bit(Param::Pan) | param_bit(Param::Color) | param_bit(Param::Gobo1) | param_bit(Param::Gobo1Pos);
    EXPECT_EQ(mode_params(mode), expected);
    mode.channels[2].ranges.pop_back();  // no spin range: the wheel's rotation is not driven
    EXPECT_EQ(mode_params(mode), expected & ~param_bit(Param::Gobo1Pos));
}

TEST(Stage, NoSourceShowsTheBase) {
    const Stage stage = two_fixtures();
    EXPECT_EQ(stage.resolve(at(0s))[1].dimmer, 0.2f);
    EXPECT_EQ(stage.controller(0, Param::Dimmer, at(0s)), std::nullopt);
}

TEST(Stage, LatestChangeTakesPrecedencePerParameter) {
    Stage stage = two_fixtures();
    FixtureState cue = with_dimmer(0.5f);
    cue.pan_deg = 10;
    stage.set(Source::playback, 0, kDimmer | param_bit(Param::Pan), cue, at(1s));
    stage.set(Source::network, 0, kDimmer, with_dimmer(0.9f), at(2s));
    FixtureState s = stage.resolve(0, at(2s));
    EXPECT_EQ(s.dimmer, 0.9f);    // the network changed it last
    EXPECT_EQ(s.pan_deg, 10.0f);  // only playback holds pan
    EXPECT_EQ(stage.controller(0, Param::Pan, at(2s)), Source::playback);
    EXPECT_EQ(stage.resolve(1, at(2s)).dimmer, 0.2f);  // the other fixture is untouched

    // The console refreshes the same value: that is no change, so a later cue wins.
    stage.set(Source::playback, 0, kDimmer, with_dimmer(0.3f), at(3s));
    stage.set(Source::network, 0, kDimmer, with_dimmer(0.9f), at(3.5s));
    EXPECT_EQ(stage.resolve(0, at(3.5s)).dimmer, 0.3f);
    EXPECT_EQ(stage.controller(0, Param::Dimmer, at(3.5s)), Source::playback);
    // A real change on the console takes it back.
    stage.set(Source::network, 0, kDimmer, with_dimmer(0.8f), at(4s));
    EXPECT_EQ(stage.resolve(0, at(4s)).dimmer, 0.8f);
}

TEST(Stage, ProgrammerIsOnTopUntilReleased) {
    Stage stage = two_fixtures();
    stage.set(Source::programmer, 1, kDimmer, with_dimmer(0.6f), at(1s));
    stage.set(Source::network, 1, kDimmer, with_dimmer(1.0f), at(2s));
    EXPECT_EQ(stage.resolve(1, at(2s)).dimmer, 0.6f);
    EXPECT_EQ(stage.controller(1, Param::Dimmer, at(2s)), Source::programmer);
    stage.release(Source::programmer, 1);
    EXPECT_EQ(stage.resolve(1, at(2s)).dimmer, 1.0f);
    EXPECT_EQ(stage.held(Source::programmer, 1), ParamSet{});
    EXPECT_EQ(stage.held(Source::network, 1), kDimmer);
    stage.release(Source::network);
    EXPECT_EQ(stage.resolve(1, at(2s)).dimmer, 0.2f);
}

TEST(Stage, SilentNetworkHoldsByDefault) {
    Stage stage = two_fixtures();
    stage.set(Source::playback, 0, kDimmer, with_dimmer(0.5f), at(1s));
    stage.set(Source::network, 0, kDimmer, with_dimmer(0.9f), at(2s));
    EXPECT_FALSE(stage.silent(0, at(4.9s)));
    EXPECT_TRUE(stage.silent(0, at(5.1s)));
    EXPECT_FALSE(stage.silent(1, at(60s)));  // the network never held fixture 1
    EXPECT_EQ(stage.resolve(0, at(60s)).dimmer, 0.9f);
}

TEST(Stage, SilentNetworkReleasesWhenSetTo) {
    Stage stage = two_fixtures({.network_timeout = 3s, .on_silence = Silence::release});
    stage.set(Source::playback, 0, kDimmer, with_dimmer(0.5f), at(1s));
    stage.set(Source::network, 0, kDimmer, with_dimmer(0.9f), at(2s));
    stage.set(Source::network, 1, kDimmer, with_dimmer(0.7f), at(2s));
    EXPECT_EQ(stage.resolve(0, at(4.9s)).dimmer, 0.9f);
    EXPECT_EQ(stage.resolve(0, at(5.1s)).dimmer, 0.5f);  // playback underneath shows again
    EXPECT_EQ(stage.resolve(1, at(5.1s)).dimmer, 0.2f);  // nothing underneath: the base
    EXPECT_EQ(stage.controller(1, Param::Dimmer, at(5.1s)), std::nullopt);
    // Refreshes keep it alive: heard at 4 s, still on stage at 6.9 s.
    stage.set(Source::network, 1, kDimmer, with_dimmer(0.7f), at(4s));
    EXPECT_EQ(stage.resolve(1, at(6.9s)).dimmer, 0.7f);
    // A console coming back after the silence takes over again, even with the old value.
    stage.set(Source::playback, 0, kDimmer, with_dimmer(0.4f), at(8s));
    stage.set(Source::network, 0, kDimmer, with_dimmer(0.9f), at(9s));
    EXPECT_EQ(stage.resolve(0, at(9s)).dimmer, 0.9f);
}

TEST(Stage, ControllerOfEachParameterIsItsOwn) {
    Stage stage = two_fixtures();
    FixtureState s;
    s.gobos[0].slot = 2;
    s.pan_deg = 45;
    stage.set(Source::network, 0, param_bit(Param::Pan) | param_bit(Param::Gobo1), s, at(1s));
    FixtureState p;
    p.gobos[0].slot = 4;
    stage.set(Source::programmer, 0, param_bit(Param::Gobo1), p, at(0.5s));
    const FixtureState r = stage.resolve(0, at(2s));
    EXPECT_EQ(r.gobos[0].slot, 4);
    EXPECT_EQ(r.pan_deg, 45.0f);
    EXPECT_EQ(r.dimmer, 0.1f);
    EXPECT_EQ(stage.controller(0, Param::Gobo1, at(2s)), Source::programmer);
    EXPECT_EQ(stage.controller(0, Param::Pan, at(2s)), Source::network);
    EXPECT_EQ(source_name(Source::network), "network");
}

TEST(Stage, HoldSetsExactlyWhatIsGiven) {
    Stage stage = two_fixtures();
    FixtureState s = with_dimmer(0.5f);
    s.pan_deg = 20;
    const std::vector<ParamSet> both{kDimmer | param_bit(Param::Pan), kDimmer};
    stage.hold(Source::playback, both, std::vector<FixtureState>{s, s}, at(1s));
    EXPECT_EQ(stage.resolve(0, at(1s)).pan_deg, 20.0f);
    EXPECT_EQ(stage.resolve(1, at(1s)).pan_deg, 0.0f);
    EXPECT_EQ(stage.resolve(1, at(1s)).dimmer, 0.5f);
    const std::vector<ParamSet> dimmer_only{kDimmer, ParamSet{}};
    stage.hold(Source::playback, dimmer_only, std::vector<FixtureState>{s, s}, at(2s));
    EXPECT_EQ(stage.held(Source::playback, 0), kDimmer);  // pan let go
    EXPECT_EQ(stage.held(Source::playback, 1), ParamSet{});
    EXPECT_EQ(stage.resolve(1, at(2s)).dimmer, 0.2f);
}

// A fixture added before the two and the first deleted: the second keeps every source's values
// and times at its new index; the new one holds nothing and shows its own base.
TEST(Stage, RemapKeepsWhatEachSurvivingFixtureHolds) {
    Stage stage = two_fixtures();
    stage.set(Source::programmer, 1, kDimmer, with_dimmer(0.6f), at(1s));
    stage.set(Source::network, 1, param_bit(Param::Pan), FixtureState{.pan_deg = 30}, at(2s));
    stage.set(Source::playback, 1, param_bit(Param::Pan), FixtureState{.pan_deg = 10}, at(1s));
    stage.set(Source::programmer, 0, kDimmer, with_dimmer(0.9f), at(1s));
    const std::vector<std::optional<std::size_t>> previous{std::nullopt, 1};
    stage.remap({with_dimmer(0.3f), with_dimmer(0.4f)}, previous);
    ASSERT_EQ(stage.size(), 2u);
    EXPECT_EQ(stage.held(Source::programmer, 0), ParamSet{});
    EXPECT_EQ(stage.resolve(0, at(3s)), with_dimmer(0.3f));
    EXPECT_EQ(stage.held(Source::programmer, 1), kDimmer);
    EXPECT_EQ(stage.resolve(1, at(3s)).dimmer, 0.6f);
    EXPECT_EQ(stage.resolve(1, at(3s)).pan_deg, 30.0f);  // the network's later change still wins
    EXPECT_EQ(stage.controller(1, Param::Pan, at(3s)), Source::network);
    EXPECT_EQ(stage.base(1), with_dimmer(0.4f));
    // The network's silence is still counted from when it was heard.
    EXPECT_TRUE(stage.silent(1, at(5.1s)));
}

TEST(RigMotion, RemapKeepsTheHeadsWhereTheyAre) {
    Rig rig;
    FixtureType type;
    type.pan_speed_deg_s = type.tilt_speed_deg_s = 100.0f;
    rig.types.push_back(type);
    rig.fixtures.resize(2);
    std::vector<FixtureState> targets(2);
    RigMotion motion(targets);
    targets[1].pan_deg = 90;
    motion.step(rig, targets, 0.5f, false);
    EXPECT_EQ(motion.states(targets)[1].pan_deg, 50.0f);
    // Fixture 2 moves to index 0; a new fixture at index 1 starts at its own target.
    const std::vector<std::optional<std::size_t>> previous{1, std::nullopt};
    std::vector<FixtureState> after(2);
    after[0].pan_deg = 90;
    after[1].tilt_deg = -40;
    motion.remap(previous, after);
    EXPECT_EQ(motion.states(after)[0].pan_deg, 50.0f);
    EXPECT_EQ(motion.states(after)[1].tilt_deg, -40.0f);
    motion.step(rig, after, 0.5f, false);
    EXPECT_EQ(motion.states(after)[0].pan_deg, 90.0f);
}

}  // namespace
}  // namespace previs
