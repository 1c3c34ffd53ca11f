// The frame step every command draws through: literal universes and presses in, exact spots out;
// heads moving at their type's speeds; presses driving playback and universes the stage; the
// programmer through stage(); a rig change keeping what survives; and the configurations of the
// window, `serve` and `stills` giving the same spots for the same inputs.
#include <gtest/gtest.h>

#include <cmath>

#include "previs/control/modbus_protocol.hpp"
#include "previs/core/frame_step.hpp"
#include "previs/core/timeline.hpp"
#include "previs/io/cue_file.hpp"
#include "previs/io/show_file.hpp"

namespace previs::control {
namespace {

using namespace std::chrono_literals;

const Stage::Time kStart = Stage::Time{} + 1000s;
Stage::Time at(std::chrono::duration<double> t) {
    return kStart + std::chrono::duration_cast<Stage::Clock::duration>(t);
}

DmxChannel channel(Attribute a, int offset, std::vector<DmxRange> ranges) {
    DmxChannel c;
    c.attribute = a;
    c.coarse = offset;
    c.ranges = std::move(ranges);
    return c;
}

// A head whose DMX values are degrees and tenths: pan and tilt slot values are degrees (0..255),
// the dimmer 0..255 for 0..1, the shutter closed, open, or strobing at (value - 200) Hz.
// Pan 180 deg/s, tilt 90 deg/s; 20,000 lm.
FixtureType test_type() {
    FixtureType t;
    t.name = "Test head";
    t.pan_speed_deg_s = 180.0f;
    t.tilt_speed_deg_s = 90.0f;
    t.luminous_flux_lm = 20000.0f;
    t.dimmer_curve = DimmerCurve::linear;
    DmxMode mode;
    mode.name = "Basic";
    mode.footprint = 4;
    mode.channels = {channel(Attribute::Pan, 0, {{0, 255, RangeKind::linear, 0, 255, 0}}),
                     channel(Attribute::Tilt, 1, {{0, 255, RangeKind::linear, 0, 255, 0}}),
                     channel(Attribute::Dimmer, 2, {{0, 255, RangeKind::linear, 0, 1, 0}}),
                     channel(Attribute::Shutter1, 3,
                             {{0, 9, RangeKind::closed, 0, 0, 0},
                              {10, 199, RangeKind::open, 0, 0, 0},
                              {200, 255, RangeKind::strobe, 0, 55, 0}})};
    t.modes.push_back(mode);
    return t;
}

Fixture head(int number, int universe, glm::vec3 position) {
    Fixture f;
    f.number = number;
    f.name = "Head " + std::to_string(number);
    f.mode = "Basic";
    f.universe = universe;
    f.address = 1;
    f.position = position;
    return f;
}

// Head 101 in universe 1, head 102 in universe 2; both at dimmer 0.5, zoom 20 in the show's look.
Show two_heads() {
    Show show;
    show.rig.types.push_back(test_type());
    show.rig.fixtures = {head(101, 1, {-1, 0, 5}), head(102, 2, {1, 0, 5})};
    FixtureState base;
    base.dimmer = 0.5f;
    base.zoom_deg = 20.0f;
    show.fixture_states = {base, base};
    return show;
}

// Universe 1 with head 101's four slots, written at `written`.
std::vector<Universe> universe_one(std::uint8_t pan, std::uint8_t tilt, std::uint8_t dimmer, std::uint8_t shutter,
                                   Stage::Time written) {
    std::vector<Universe> universes(2);
    universes[0].slots[0] = pan;
    universes[0].slots[1] = tilt;
    universes[0].slots[2] = dimmer;
    universes[0].slots[3] = shutter;
    universes[0].updated = written;
    return universes;
}

// Cue 1: head 101 at dimmer 1, cut (fade 0).
CueList one_cue() {
    CueList list;
    Cue cue;
    cue.number = CueNumber::whole(1);
    cue.timing = {0.0, 0.0};
    FixtureState full;
    full.dimmer = 1.0f;
    cue.fixtures = {{0, param_bit(Param::Dimmer), full}};
    list.cues.push_back(cue);
    return list;
}

TEST(FrameStep, LiteralInputsGiveExactSpots) {
    const Show show = two_heads();
    FrameStep step(show);
    // Head 101: pan 90, tilt 30, dimmer 51/255 = 0.2, strobing at 10 Hz.
    const std::vector<Universe> universes = universe_one(90, 30, 51, 210, at(0s));
    const Frame frame = step.step(show, {}, {.universes = universes, .time_s = 0.0, .now = at(0s), .instant = true});
    ASSERT_EQ(frame.spots.size(), 2u);
    const Spot& a = frame.spots[0];
    EXPECT_EQ(a.name, "Head 101");
    EXPECT_EQ(a.position, glm::vec3(-1, 0, 5));
    EXPECT_EQ(a.pan_deg, 90.0f);
    EXPECT_EQ(a.tilt_deg, 30.0f);
    EXPECT_EQ(a.beam_angle_deg, 20.0f);
    // 20,000 lm in a 20 deg beam of the default type's 21.62 deg field (photometry.hpp; the figure
    // from PhotometryTest's independent integration).
    EXPECT_NEAR(a.candela, 213352.8f, 1.0f);
    // A 10 Hz strobe is open for its first 10 ms of every 100: over the frame's 1/30 s exposure
    // from t = 0 that is 10 ms of 33.3, 0.3 of the light.
    EXPECT_FLOAT_EQ(a.intensity, 0.2f * 0.3f);
    const Spot& b = frame.spots[1];  // universe 2 was never written: the show's look
    EXPECT_EQ(b.pan_deg, 0.0f);
    EXPECT_EQ(b.intensity, 0.5f);
    EXPECT_EQ(frame.targets[0].strobe_hz, 10.0f);
    EXPECT_EQ(frame.states, frame.targets);
    EXPECT_EQ(kFrameExposure_s, 1.0 / 30.0);
}

// Pan 180 deg/s and tilt 90 deg/s: a network change to pan 170, tilt 60 takes the head 90 and
// 45 degrees in 0.5 s, and is there by 1 s. The targets jump at once; the states follow.
TEST(FrameStep, HeadsMoveAtTheTypesSpeeds) {
    const Show show = two_heads();
    FrameStep step(show);
    const std::vector<Universe> universes = universe_one(170, 60, 255, 100, at(0s));
    Frame frame = step.step(show, {}, {.universes = universes, .time_s = 0.0, .now = at(0s)});
    EXPECT_EQ(frame.targets[0].pan_deg, 170.0f);
    EXPECT_EQ(frame.states[0].pan_deg, 0.0f);  // no time has passed yet
    frame = step.step(show, {}, {.universes = universes, .time_s = 0.25, .now = at(0.25s)});
    EXPECT_EQ(frame.spots[0].pan_deg, 45.0f);
    EXPECT_EQ(frame.spots[0].tilt_deg, 22.5f);
    frame = step.step(show, {}, {.universes = universes, .time_s = 0.5, .now = at(0.5s)});
    EXPECT_EQ(frame.spots[0].pan_deg, 90.0f);
    EXPECT_EQ(frame.spots[0].tilt_deg, 45.0f);
    EXPECT_EQ(frame.spots[0].intensity, 1.0f);  // the dimmer is not a move: at once
    frame = step.step(show, {}, {.universes = universes, .time_s = 1.0, .now = at(1s)});
    EXPECT_EQ(frame.spots[0].pan_deg, 170.0f);
    EXPECT_EQ(frame.spots[0].tilt_deg, 60.0f);
    // Instant moves jump.
    const std::vector<Universe> back = universe_one(0, 0, 255, 100, at(1.5s));
    frame = step.step(show, {}, {.universes = back, .time_s = 1.5, .now = at(1.5s), .instant = true});
    EXPECT_EQ(frame.spots[0].pan_deg, 0.0f);
}

TEST(FrameStep, PressesDrivePlaybackAndUniversesTheStage) {
    const Show show = two_heads();
    const CueList cues = one_cue();
    FrameStep step(show);
    const PlaybackPress go[] = {PlaybackPress::go};
    Frame frame = step.step(show, cues, {.presses = go, .time_s = 1.0, .now = at(1s)});
    EXPECT_EQ(frame.playback.current, 0u);
    EXPECT_EQ(frame.spots[0].intensity, 1.0f);
    EXPECT_EQ(step.stage().controller(0, Param::Dimmer, at(1s)), Source::playback);
    // The network's later change wins over the cue.
    const std::vector<Universe> universes = universe_one(0, 0, 51, 100, at(1.5s));
    frame = step.step(show, cues, {.universes = universes, .time_s = 2.0, .now = at(2s)});
    EXPECT_FLOAT_EQ(frame.spots[0].intensity, 0.2f);
    EXPECT_EQ(step.stage().controller(0, Param::Dimmer, at(2s)), Source::network);
    // SNAPSHOT is no playback event; RELEASE lets go of the cue (the network still holds 101).
    const Coil coils[] = {Coil::snapshot, Coil::release};
    const std::vector<PlaybackPress> snapshot_release = playback_presses(coils);
    EXPECT_EQ(snapshot_release, std::vector{PlaybackPress::release});
    frame = step.step(show, cues, {.presses = snapshot_release, .universes = universes, .time_s = 3.0, .now = at(3s)});
    EXPECT_EQ(frame.playback.current, std::nullopt);
    EXPECT_EQ(step.stage().held(Source::playback, 0), ParamSet{});
    EXPECT_FLOAT_EQ(frame.spots[0].intensity, 0.2f);
    // The panel's playback is the same playback.
    step.playback().go_to(CueNumber::whole(1), 4.0);
    frame = step.step(show, cues, {.universes = universes, .time_s = 4.0, .now = at(4s)});
    EXPECT_EQ(frame.playback.current, 0u);
    EXPECT_EQ(frame.spots[0].intensity, 1.0f);
}

// Cue 1 snaps head 101 to pan 90 (pan 180 deg/s). A replay at 10 fps shows the head on its way,
// as the window does: FrameStep::replayed at k / 10 is frame k of one step through the frames
// (0, 18, 36, ... degrees), while the still of the same moment has it there at once.
TEST(FrameStep, ReplayedHeadsMoveAsTheReplaysFrames) {
    const Show show = two_heads();
    CueList cues = one_cue();
    cues.cues[0].fixtures[0].params |= param_bit(Param::Pan);
    cues.cues[0].fixtures[0].values.pan_deg = 90.0f;
    const std::vector<PlaybackEvent> go = {{.time_s = 0.0, .action = PlaybackAction::go, .cue = {}}};
    Timeline timeline;
    timeline.events = go;
    FrameStep replay(show, {}, Playback(go));
    for (long long k = 0; k <= 6; ++k) {
        const double t = replay_time(k, 10.0);
        const Frame frame = replay.step(show, cues, {.time_s = t});
        EXPECT_EQ(FrameStep::replayed(show, cues, timeline, t, 10.0).spots, frame.spots) << "frame " << k;
        EXPECT_FLOAT_EQ(frame.spots[0].pan_deg, std::min(90.0f, 18.0f * float(k))) << "frame " << k;
    }
    EXPECT_EQ(FrameStep::at(show, cues, go, 0.2).spots[0].pan_deg, 90.0f);
    EXPECT_FLOAT_EQ(FrameStep::replayed(show, cues, timeline, 0.2, 10.0).spots[0].pan_deg, 36.0f);
}

// A replay from cue 2 starts where a run from the top is when cue 2 starts: cue 1's end state
// with head 101 settled at its pan 90 (not the show's look at pan 0), cue 2 then fading it to 30
// over 1 s, tracking cue 1's dimmer. Frame k of both runs agree, the heads moving alike.
TEST(FrameStep, AReplayFromACueStartsInThePreviousCuesEndState) {
    const Show show = two_heads();
    CueList cues = one_cue();
    cues.cues[0].fixtures[0].params |= param_bit(Param::Pan);
    cues.cues[0].fixtures[0].values.pan_deg = 90.0f;
    Cue second;
    second.number = CueNumber::whole(2);
    second.timing = {1.0, 0.0};
    FixtureState pan30;
    pan30.pan_deg = 30.0f;
    second.fixtures = {{0, param_bit(Param::Pan), pan30}};
    cues.cues.push_back(second);

    const Timeline top = replay_timeline(cues, 0, 1, 1.0);
    const Timeline from_2 = replay_timeline(cues, 1, 1, 1.0);
    const double go_2 = top.events.back().time_s;  // 1 s: cue 1 snaps, then holds 1 s
    ASSERT_DOUBLE_EQ(go_2, 1.0);
    const Frame first = FrameStep::replayed(show, cues, from_2, 0.0, 10.0);
    EXPECT_FLOAT_EQ(first.spots[0].pan_deg, 90.0f);
    EXPECT_FLOAT_EQ(first.spots[0].intensity, 1.0f);  // cue 1's dimmer, tracked
    for (long long k = 0; k <= 12; ++k) {
        const double t = replay_time(k, 10.0);
        EXPECT_EQ(FrameStep::replayed(show, cues, from_2, t, 10.0).spots,
                  FrameStep::replayed(show, cues, top, go_2 + t, 10.0).spots)
            << "frame " << k;
    }
    // The step a sequence makes its frames with is the same: advance and step agree with replayed.
    FrameStep replay = FrameStep::replaying(show, cues, from_2);
    replay.advance(show, cues, {.time_s = 0.0});
    EXPECT_EQ(replay.step(show, cues, {.time_s = 0.1}).spots, FrameStep::replayed(show, cues, from_2, 0.1, 10.0).spots);
}

// A hazer (30 % at full) at universe 1 address 5, beside head 101, in a show of 5 % haze: the
// network and cues bring its haze in, and the frame's air is the show's plus the hazer's.
TEST(FrameStep, HazeComesInFromTheNetworkAndFromCues) {
    Show show = two_heads();
    show.atmosphere.haze_percent = 5.0f;
    FixtureType hazer;
    hazer.name = "Test hazer";
    hazer.luminous_flux_lm = 0.0f;
    hazer.haze_percent = 30.0f;
    DmxMode mode;
    mode.name = "2-channel";
    mode.footprint = 2;
    mode.channels = {channel(Attribute::Haze1, 0, {{0, 255, RangeKind::linear, 0, 1, 0}}),
                     channel(Attribute::Fan1, 1, {{0, 255, RangeKind::linear, 0, 1, 0}})};
    hazer.modes.push_back(mode);
    show.rig.types.push_back(hazer);
    Fixture h = head(301, 1, {0, 3, 0.15f});
    h.type = 1;
    h.mode = "2-channel";
    h.address = 5;
    show.rig.fixtures.push_back(h);
    show.fixture_states.push_back(FixtureState{});
    ASSERT_TRUE(validate_patch(show.rig));

    FrameStep step(show);
    Frame frame = step.step(show, {}, {.time_s = 0.0, .now = at(0s)});
    EXPECT_EQ(frame.atmosphere.haze_percent, 5.0f);
    EXPECT_EQ(frame.spots[2].candela, 0.0f);
    // Output 255, fan 0: 5 + 30 x 1 x 0.5.
    std::vector<Universe> universes = universe_one(0, 0, 0, 100, at(1s));
    universes[0].slots[4] = 255;
    frame = step.step(show, {}, {.universes = universes, .time_s = 1.0, .now = at(1s)});
    EXPECT_FLOAT_EQ(frame.atmosphere.haze_percent, 20.0f);
    EXPECT_EQ(frame.atmosphere.anisotropy, show.atmosphere.anisotropy);

    // Cue 1 fades the hazer to output 1, fan 1 in its 2 s intensity fade: at 1 s half way,
    // 5 + 30 x 0.5 x 0.75.
    CueList cues;
    Cue cue;
    cue.number = CueNumber::whole(1);
    cue.timing = {4.0, 0.0};
    cue.group_timing[std::size_t(ParamGroup::intensity)] = Timing{2.0, 0.0};
    FixtureState full;
    full.haze_output = 1.0f;
    full.fan = 1.0f;
    cue.fixtures = {{2, param_bit(Param::Haze1) | param_bit(Param::Fan1), full}};
    cues.cues.push_back(cue);
    const PlaybackEvent go[] = {{0.0, PlaybackAction::go, {}}};
    EXPECT_FLOAT_EQ(FrameStep::at(show, cues, go, 1.0).atmosphere.haze_percent, 16.25f);
    EXPECT_FLOAT_EQ(FrameStep::at(show, cues, go, 2.0).atmosphere.haze_percent, 35.0f);
}

// What the panel sets through stage() is on top from the next step on.
TEST(FrameStep, TheProgrammerGoesThroughTheStage) {
    const Show show = two_heads();
    FrameStep step(show);
    const std::vector<Universe> universes = universe_one(0, 0, 255, 100, at(0s));
    step.step(show, {}, {.universes = universes, .time_s = 0.0, .now = at(0s)});
    FixtureState s = step.stage().resolve(0, at(0.1s));
    s.dimmer = 0.25f;
    step.stage().set(Source::programmer, 0, param_bit(Param::Dimmer), s, at(0.1s));
    const Frame frame = step.step(show, {}, {.universes = universes, .time_s = 0.2, .now = at(0.2s)});
    EXPECT_EQ(frame.spots[0].intensity, 0.25f);
}

// Head 101 deleted and head 103 added after 102: 102 keeps its programmer values and goes on
// moving from where its head had got to; 103 starts at its own look, held by nobody.
TEST(FrameStep, RigChangedKeepsWhatSurvives) {
    Show show = two_heads();
    FrameStep step(show);
    FixtureState s = show.fixture_states[1];
    s.pan_deg = 170;
    s.dimmer = 0.9f;
    step.stage().set(Source::programmer, 1, param_bit(Param::Pan) | param_bit(Param::Dimmer), s, at(0s));
    step.step(show, {}, {.time_s = 0.0, .now = at(0s)});
    Frame frame = step.step(show, {}, {.time_s = 0.5, .now = at(0.5s)});
    ASSERT_EQ(frame.spots[1].pan_deg, 90.0f);

    show.rig.fixtures = {show.rig.fixtures[1], head(103, 1, {3, 0, 5})};
    FixtureState look;
    look.dimmer = 0.75f;
    look.pan_deg = 10;
    show.fixture_states = {show.fixture_states[1], look};
    const std::vector<std::optional<std::size_t>> previous{1, std::nullopt};
    step.rig_changed(show, previous);
    frame = step.step(show, {}, {.time_s = 0.75, .now = at(0.75s)});
    ASSERT_EQ(frame.spots.size(), 2u);
    EXPECT_EQ(frame.spots[0].name, "Head 102");
    EXPECT_EQ(frame.spots[0].intensity, 0.9f);
    EXPECT_EQ(frame.spots[0].pan_deg, 135.0f);
    EXPECT_EQ(step.stage().held(Source::programmer, 0), param_bit(Param::Pan) | param_bit(Param::Dimmer));
    EXPECT_EQ(frame.spots[1].name, "Head 103");
    EXPECT_EQ(frame.spots[1].intensity, 0.75f);
    EXPECT_EQ(frame.spots[1].pan_deg, 10.0f);
    EXPECT_EQ(step.stage().held(Source::programmer, 1), ParamSet{});
}

// The demo's every cue as the three commands step it: the window (GOTO from the panel, heads
// moving, a frame every 1/44 s), `serve` (GO coils pressed at t = 0 until the cue) and `stills`
// (FrameStep::at, heads where playback puts them). Once the heads have arrived, the same spots.
TEST(FrameStep, WindowServeAndStillsGiveTheSameSpots) {
    auto show = io::load_show(PREVIS_SOURCE_DIR "/venues/demo/show.json");
    ASSERT_TRUE(show) << show.error().message;
    auto cues = io::load_cues(show->cues, show->rig);
    ASSERT_TRUE(cues) << cues.error().message;
    ASSERT_FALSE(cues->cues.empty());
    constexpr double kT = 10.0;  // every demo cue's fades are complete and its heads arrived
    for (std::size_t k = 0; k < cues->cues.size(); ++k) {
        SCOPED_TRACE("cue " + cues->cues[k].number.text());
        const StillMoment moment = still_moment(*cues, k);
        ASSERT_LT(moment.time_s, kT);
        const Frame still = FrameStep::at(*show, moment.list, moment.events, kT);

        FrameStep window(*show);
        window.playback().go_to(cues->cues[k].number, 0.0);
        FrameStep serve(*show);
        const std::vector<PlaybackPress> presses(k + 1, PlaybackPress::go);
        Frame in_window, served;
        for (int n = 0; n <= int(kT * 44); ++n) {
            const double t = n == int(kT * 44) ? kT : n / 44.0;
            const FrameInput in{.time_s = t, .now = at(std::chrono::duration<double>(t))};
            in_window = window.step(*show, moment.list, in);
            FrameInput pressed = in;
            if (n == 0) pressed.presses = presses;
            served = serve.step(*show, moment.list, pressed);
        }
        EXPECT_EQ(in_window.playback.current, k);
        EXPECT_EQ(served.playback.current, k);
        EXPECT_EQ(in_window.spots, still.spots);
        EXPECT_EQ(served.spots, still.spots);
    }
}

}  // namespace
}  // namespace previs::control
