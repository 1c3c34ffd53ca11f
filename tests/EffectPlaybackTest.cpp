// Effects in cues and in the programmer: a cue starts an effect and a later one stops it (fading
// out), tracking carries it through the cues between while a cue-only list runs only its cue's, a
// release ends every one at once; the frame step applies them (the programmer's on top), record
// moves the programmer's into the new cue, and a replay's moment t equals its frame k exactly.
#include <gtest/gtest.h>

#include <vector>

#include "previs/core/frame_step.hpp"
#include "previs/core/show_session.hpp"

namespace previs {
namespace {

// Four heads in a row, each at dimmer 0.5, pan 0 and tilt 0 in the look.
Show four_heads() {
    Show show;
    FixtureType type;
    type.name = "Head";
    type.dimmer_curve = DimmerCurve::linear;
    show.rig.types.push_back(type);
    for (int i = 0; i < 4; ++i) {
        Fixture f;
        f.number = 101 + i;
        f.name = "Head " + std::to_string(101 + i);
        f.position = {float(i), 0.0f, 5.0f};
        show.rig.fixtures.push_back(f);
    }
    FixtureState base;
    base.dimmer = 0.5f;
    show.fixture_states.assign(4, base);
    return show;
}

std::vector<CellRef> all_four() { return {{0, {}}, {1, {}}, {2, {}}, {3, {}}}; }

// Effect 1: a square on the dimmer of all four, 1 Hz, spread 360 (a quarter period apart): each
// head is at 1 for its first half period, then at 0.
Effect chase() {
    Effect e;
    e.number = 1;
    e.param = Param::Dimmer;
    e.waveform = Waveform::square;
    e.size = 0.5f;
    e.spread_deg = 360.0;
    e.fade_out_s = 1.0;
    e.members = all_four();
    return e;
}

Cue cue(int n) {
    Cue c;
    c.number = CueNumber::whole(n);
    c.timing = {0.0, 0.0};
    return c;
}

// Cue 1 starts effect 1; cue 2 records a pan on head 101 and says nothing of it; cue 3 stops it.
CueList three_cues(CueMode mode) {
    CueList list;
    list.mode = mode;
    list.cues = {cue(1), cue(2), cue(3)};
    list.cues[0].effects = {chase()};
    FixtureState panned;
    panned.pan_deg = 30.0f;
    list.cues[1].fixtures = {{0, param_bit(Param::Pan), panned}};
    list.cues[2].stop_effects = {1};
    return list;
}

const std::vector<PlaybackEvent> kGoes{{0.0, PlaybackAction::go, {}},
                                       {10.0, PlaybackAction::go, {}},
                                       {20.0, PlaybackAction::go, {}}};

PlaybackState at(const CueList& list, double t, std::span<const PlaybackEvent> events = kGoes) {
    return evaluate_playback(list, events, four_heads().fixture_states, t);
}

TEST(EffectPlayback, ACueStartsAndALaterCueStops) {
    const CueList list = three_cues(CueMode::tracking);
    EXPECT_TRUE(at(list, -1.0).effects.empty());
    PlaybackState s = at(list, 5.0);
    ASSERT_EQ(s.effects.size(), 1u);
    EXPECT_EQ(s.effects[0].effect.number, 1);
    EXPECT_EQ(s.effects[0].start_s, 0.0);
    EXPECT_EQ(s.effects[0].cue, 0u);
    EXPECT_EQ(s.effects[0].stop_s, std::nullopt);
    s = at(list, 15.0);  // tracking: cue 2 carries it on, from its start
    ASSERT_EQ(s.effects.size(), 1u);
    EXPECT_EQ(s.effects[0].start_s, 0.0);
    s = at(list, 20.5);  // cue 3 stopped it at 20: a second's fade out
    ASSERT_EQ(s.effects.size(), 1u);
    EXPECT_EQ(s.effects[0].stop_s, 20.0);
    EXPECT_TRUE(at(list, 21.0).effects.empty());
}

TEST(EffectPlayback, CueOnlyRunsOnlyItsCuesEffects) {
    const CueList list = three_cues(CueMode::cue_only);
    EXPECT_EQ(at(list, 5.0).effects.size(), 1u);
    const PlaybackState s = at(list, 10.5);  // cue 2 has none of its own: stopped at 10
    ASSERT_EQ(s.effects.size(), 1u);
    EXPECT_EQ(s.effects[0].stop_s, 10.0);
    EXPECT_TRUE(at(list, 11.0).effects.empty());
}

TEST(EffectPlayback, GotoAndBackFollowTheList) {
    const CueList list = three_cues(CueMode::tracking);
    // GOTO 2 at 0: tracking, cue 2 runs what cue 1 started, from the GOTO.
    const std::vector<PlaybackEvent> go_to{{3.0, PlaybackAction::go_to, CueNumber::whole(2)}};
    PlaybackState s = at(list, 4.0, go_to);
    ASSERT_EQ(s.effects.size(), 1u);
    EXPECT_EQ(s.effects[0].start_s, 3.0);
    // GOTO 3 then BACK to 2: the effect starts again at the back.
    const std::vector<PlaybackEvent> back{{0.0, PlaybackAction::go_to, CueNumber::whole(3)},
                                          {2.0, PlaybackAction::back, {}}};
    EXPECT_TRUE(at(list, 1.0, back).effects.empty());
    s = at(list, 2.5, back);
    ASSERT_EQ(s.effects.size(), 1u);
    EXPECT_EQ(s.effects[0].start_s, 2.0);
}

TEST(EffectPlayback, ReleaseEndsEveryEffectAtOnce) {
    const CueList list = three_cues(CueMode::tracking);
    const std::vector<PlaybackEvent> events{{0.0, PlaybackAction::go, {}}, {4.0, PlaybackAction::release, {}}};
    EXPECT_EQ(at(list, 3.9, events).effects.size(), 1u);
    EXPECT_TRUE(at(list, 4.0, events).effects.empty());
    // One fading out (cue 3 stopped it at 20, a second's fade) ends at the release too.
    std::vector<PlaybackEvent> later(kGoes);
    later.push_back({20.4, PlaybackAction::release, {}});
    EXPECT_EQ(at(list, 20.3, later).effects.size(), 1u);
    EXPECT_TRUE(at(list, 20.4, later).effects.empty());
}

std::vector<float> dimmers(const Frame& f) {
    std::vector<float> d;
    for (const FixtureState& s : f.targets) d.push_back(s.dimmer);
    return d;
}

TEST(EffectPlayback, TheFrameStepAppliesTheCuesEffects) {
    const Show show = four_heads();
    const CueList list = three_cues(CueMode::tracking);
    FrameStep step(show, {}, Playback(kGoes));
    // At 0.1 s head 101 is 0.1 of a period in, 102 and 103 (a quarter and a half behind) low.
    EXPECT_EQ(dimmers(step.step(show, list, {.time_s = 0.1, .instant = true})),
              (std::vector<float>{1.0f, 0.0f, 0.0f, 1.0f}));
    const Frame later = step.step(show, list, {.time_s = 10.3, .instant = true});
    EXPECT_EQ(dimmers(later), (std::vector<float>{1.0f, 1.0f, 0.0f, 0.0f}));
    EXPECT_EQ(later.targets[0].pan_deg, 30.0f);                     // cue 2's own value
    EXPECT_EQ(later.playback.params[1], param_bit(Param::Dimmer));  // playback holds what the effect moves
    // Half faded out at 20.5 (101 and 104 low, 102 and 103 high): halfway from the look's 0.5.
    EXPECT_EQ(dimmers(step.step(show, list, {.time_s = 20.5, .instant = true})),
              (std::vector<float>{0.25f, 0.75f, 0.75f, 0.25f}));
    EXPECT_EQ(dimmers(step.step(show, list, {.time_s = 21.0, .instant = true})),
              (std::vector<float>{0.5f, 0.5f, 0.5f, 0.5f}));
}

TEST(EffectPlayback, TheProgrammersEffectsRunOnTop) {
    const Show show = four_heads();
    const CueList list = three_cues(CueMode::tracking);
    FrameStep step(show, {}, Playback(kGoes));
    Effect pan;
    pan.number = 2;
    pan.shape = Shape::line;
    pan.size = 10.0f;
    pan.rate_hz = 0.5;
    pan.members = {{0, {}}};
    step.start_effect(pan, 10.0);
    // Half a second into the line's two-second period: the crest, on top of cue 2's pan 30.
    Frame f = step.step(show, list, {.time_s = 10.5, .instant = true});
    EXPECT_FLOAT_EQ(f.targets[0].pan_deg, 40.0f);
    EXPECT_EQ(f.targets[0].dimmer, 0.0f);  // and the cue's effect on the dimmer still (its low half)
    ASSERT_EQ(step.programmer_effects().size(), 1u);
    EXPECT_TRUE(step.stop_effect(2, 11.0));  // no fade out: gone at once
    EXPECT_FALSE(step.stop_effect(7, 11.0));
    f = step.step(show, list, {.time_s = 11.0, .instant = true});
    EXPECT_EQ(f.targets[0].pan_deg, 30.0f);
    EXPECT_TRUE(step.programmer_effects().empty());
}

TEST(EffectPlayback, StillsShowTheDocumentedPhase) {
    const Show show = four_heads();
    const CueList list = three_cues(CueMode::tracking);
    // Cue 2's still: the effect at phase 0 (the moment it starts), whatever the cue's times.
    StillState still = still_state(show, list, 1);
    std::vector<float> d;
    for (const FixtureState& s : still.states) d.push_back(s.dimmer);
    EXPECT_EQ(d, (std::vector<float>{1.0f, 0.0f, 0.0f, 1.0f}));
    still = still_state(show, list, 1, 0.5);
    d.clear();
    for (const FixtureState& s : still.states) d.push_back(s.dimmer);
    EXPECT_EQ(d, (std::vector<float>{0.0f, 1.0f, 1.0f, 0.0f}));
    // Cue 3 stops it: its end state has none.
    still = still_state(show, list, 2);
    EXPECT_EQ(still.states[0].dimmer, 0.5f);
}

TEST(EffectPlayback, ReplayAtTEqualsFrameK) {
    const Show show = four_heads();
    CueList list = three_cues(CueMode::tracking);
    list.cues[0].effects[0].shape = Shape::circle;  // the heads move too, at their speeds
    list.cues[0].effects[0].size = 40.0f;
    list.cues[0].effects[0].rate_hz = 0.7;
    Timeline timeline;
    timeline.events = kGoes;
    timeline.end_s = 25.0;
    const double fps = 30.0;
    FrameStep replay = FrameStep::replaying(show, list, timeline);
    Frame frame;
    const long long k = 400;  // 13.33 s: cue 2, the effect running
    for (long long i = 0; i <= k; ++i) frame = replay.step(show, list, {.time_s = replay_time(i, fps)});
    const Frame at_t = FrameStep::replayed(show, list, timeline, replay_time(k, fps), fps);
    EXPECT_EQ(at_t.states, frame.states);
    EXPECT_EQ(at_t.targets, frame.targets);
    ASSERT_EQ(at_t.spots.size(), frame.spots.size());
    for (std::size_t i = 0; i < frame.spots.size(); ++i) {
        EXPECT_EQ(at_t.spots[i].pan_deg, frame.spots[i].pan_deg);
        EXPECT_EQ(at_t.spots[i].tilt_deg, frame.spots[i].tilt_deg);
        EXPECT_EQ(at_t.spots[i].intensity, frame.spots[i].intensity);
    }
    EXPECT_NE(frame.targets[0].tilt_deg, 0.0f);  // the circle is on
}

struct NoStore : SessionStore {
    Result<void> save_show(const Show&) override { return {}; }
    Result<void> autosave_show(const Show&) override { return {}; }
    Result<void> save_cues(const CueList&, const Rig&) override { return {}; }
    Result<void> autosave_cues(const CueList&, const Rig&) override { return {}; }
};

TEST(EffectPlayback, RecordMovesTheProgrammersEffectsIntoTheCue) {
    const Stage::Time now{};
    ShowSession session(four_heads(), {}, {}, now);
    Effect e = chase();
    e.number = 5;
    session.start_effect(e, 1.0);
    Effect stopped = chase();
    stopped.number = 6;
    session.start_effect(stopped, 1.0);
    session.stop_effects(1.5);  // stopped ones are not recorded
    session.start_effect(e, 2.0);
    const Frame f = session.frame({.time_s = 2.0, .now = now});
    const auto index = session.record(std::nullopt, f.playback, now, 2.0);  // only effects: still a cue
    ASSERT_TRUE(index) << index.error().message;
    const Cue& recorded = session.cues().list().cues[*index];
    ASSERT_EQ(recorded.effects.size(), 1u);
    EXPECT_EQ(recorded.effects[0], e);
    EXPECT_TRUE(recorded.fixtures.empty());
    EXPECT_TRUE(session.programmer_effects().empty());
    // Playback runs it from the cue now, started at the record.
    const Frame next = session.frame({.time_s = 2.1, .now = now});
    ASSERT_EQ(next.playback.effects.size(), 1u);
    EXPECT_EQ(next.playback.effects[0].start_s, 2.0);
    EXPECT_EQ(next.targets[0].dimmer, 1.0f);
    // Nothing in the programmer: refused.
    EXPECT_EQ(session.record(std::nullopt, next.playback, now, 3.0).error().message, "the programmer is empty");
}

// UPDATE merges the programmer's effects into the cue as it merges values: one of the same number
// takes the place of the cue's, a new number joins it.
TEST(EffectPlayback, UpdateMergesTheProgrammersEffectsIntoTheCue) {
    const Stage::Time now{};
    ShowSession session(four_heads(), {}, {}, now);
    Effect first = chase();
    first.number = 5;
    session.start_effect(first, 1.0);
    const auto index = session.record(std::nullopt, session.frame({.time_s = 1.0, .now = now}).playback, now, 1.0);
    ASSERT_TRUE(index) << index.error().message;
    Effect faster = first;
    faster.rate_hz = 4.0;
    Effect other = chase();
    other.number = 7;
    session.start_effect(faster, 2.0);
    session.start_effect(other, 2.0);
    ASSERT_TRUE(session.update(*index, now));
    const Cue& updated = session.cues().list().cues[*index];
    ASSERT_EQ(updated.effects.size(), 2u);
    EXPECT_EQ(updated.effects[0], faster);
    EXPECT_EQ(updated.effects[1], other);
    EXPECT_TRUE(session.programmer_effects().empty());
    EXPECT_EQ(session.update(*index, now).error().message, "the programmer is empty");
}

}  // namespace
}  // namespace previs
