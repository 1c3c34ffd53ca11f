// The cue session on an injected clock: when edits are due for an autosave, what record puts into
// a new cue (tracking and cue-only), the recorded cue becoming the active one so the look stays,
// update, delete, renumber, and the list following a rig change.
#include <gtest/gtest.h>

#include "previs/core/cue_session.hpp"

namespace previs {
namespace {

using namespace std::chrono_literals;

const ParamSet kDimmer = param_bit(Param::Dimmer);
const ParamSet kPan = param_bit(Param::Pan);

CueSession::Time at(std::chrono::duration<double> t) {
    return CueSession::Time{} + std::chrono::duration_cast<CueSession::Time::duration>(t) + 1000s;
}

FixtureState state(float pan, float dimmer) {
    FixtureState s;
    s.pan_deg = pan;
    s.dimmer = dimmer;
    return s;
}

// Cue 1 puts fixture 0 at dimmer 0.5 and pan 10 in 3 s; fixture 1 is left alone.
CueList one_cue(CueMode mode) {
    CueList list;
    list.mode = mode;
    Cue cue;
    cue.number = CueNumber::whole(1);
    cue.fixtures = {{0, kDimmer | kPan, state(10, 0.5f)}};
    list.cues.push_back(cue);
    return list;
}

// What the window does each frame: playback's output at t held on the stage.
PlaybackState play(Stage& stage, const Playback& playback, const CueList& list, double t, CueSession::Time now) {
    PlaybackState output = playback.state(list, stage.base(), t);
    stage.hold(Source::playback, output.params, output.values, now);
    return output;
}

TEST(AutosaveClock, DueFiveSecondsAfterTheFirstChangeOrAtOnceWhenUrgent) {
    AutosaveClock clock;
    EXPECT_FALSE(clock.due(at(100s)));
    clock.changed(at(1s));
    clock.changed(at(3s));  // a later keystroke does not push the autosave back
    EXPECT_TRUE(clock.dirty());
    EXPECT_FALSE(clock.due(at(5.9s)));
    EXPECT_TRUE(clock.due(at(6s)));
    clock.autosaved();
    EXPECT_FALSE(clock.due(at(60s)));
    EXPECT_TRUE(clock.dirty());
    EXPECT_FALSE(clock.pending());
    clock.changed(at(61s), AutosaveClock::Urgency::now);
    EXPECT_TRUE(clock.due(at(61s)));
    clock.autosave_failed(at(61s));  // tried again after the delay, not every frame
    EXPECT_FALSE(clock.due(at(65.9s)));
    EXPECT_TRUE(clock.due(at(66s)));
    clock.saved();
    EXPECT_FALSE(clock.dirty());
    EXPECT_FALSE(clock.due(at(100s)));
}

TEST(CueSession, ALabelEditIsDueAfterFiveSecondsARecordAtOnce) {
    CueSession session(one_cue(CueMode::tracking));
    CueDetails details = details_of(session.list().cues[0]);
    session.set_details(0, details, at(1s));  // nothing changed: no edit
    EXPECT_FALSE(session.autosave().dirty());
    details.label = "warm";
    session.set_details(0, details, at(1s));
    EXPECT_EQ(session.list().cues[0].label, "warm");
    EXPECT_FALSE(session.autosave().due(at(5.9s)));
    EXPECT_TRUE(session.autosave().due(at(6s)));
    session.autosave().autosaved();

    Stage stage(std::vector<FixtureState>(2));
    Playback playback;
    stage.set(Source::programmer, 1, kDimmer, state(0, 0.8f), at(7s));
    const PlaybackState output = play(stage, playback, session.list(), 7, at(7s));
    ASSERT_EQ(session.record(std::nullopt, stage, playback, output, at(7s), 7), 1u);
    EXPECT_TRUE(session.autosave().due(at(7s)));
}

// Tracking records only what the programmer changes from the look before the new cue; cue-only
// records the whole look: playback's output with the programmer on top.
TEST(CueSession, RecordInTrackingAndCueOnly) {
    for (const CueMode mode : {CueMode::tracking, CueMode::cue_only}) {
        SCOPED_TRACE(mode == CueMode::tracking ? "tracking" : "cue-only");
        CueSession session(one_cue(mode));
        Stage stage(std::vector<FixtureState>(2));
        Playback playback;
        playback.go_to(CueNumber::whole(1), 0);
        const PlaybackState output = play(stage, playback, session.list(), 10, at(10s));
        // Fixture 0's dimmer as cue 1 has it, fixture 1 brought up.
        stage.set(Source::programmer, 0, kDimmer, state(0, 0.5f), at(11s));
        stage.set(Source::programmer, 1, kDimmer, state(0, 0.8f), at(11s));
        const auto index = session.record(CueNumber::parse("1.5"), stage, playback, output, at(11s), 11);
        ASSERT_TRUE(index) << index.error().message;
        ASSERT_EQ(*index, 1u);
        const Cue& recorded = session.list().cues[1];
        EXPECT_EQ(recorded.number.text(), "1.5");
        if (mode == CueMode::tracking) {
            ASSERT_EQ(recorded.fixtures.size(), 1u);
            EXPECT_EQ(recorded.fixtures[0].fixture, 1u);
            EXPECT_EQ(recorded.fixtures[0].params, kDimmer);
            EXPECT_EQ(recorded.fixtures[0].values.dimmer, 0.8f);
        } else {
            ASSERT_EQ(recorded.fixtures.size(), 2u);
            EXPECT_EQ(recorded.fixtures[0].fixture, 0u);
            EXPECT_EQ(recorded.fixtures[0].params, kDimmer | kPan);
            EXPECT_EQ(recorded.fixtures[0].values.pan_deg, 10.0f);
            EXPECT_EQ(recorded.fixtures[0].values.dimmer, 0.5f);
            EXPECT_EQ(recorded.fixtures[1].params, kDimmer);
            EXPECT_EQ(recorded.fixtures[1].values.dimmer, 0.8f);
        }
        EXPECT_EQ(stage.held(Source::programmer, 0), ParamSet{});
        EXPECT_EQ(stage.held(Source::programmer, 1), ParamSet{});
    }
}

// After record the programmer is empty and the new cue plays back: the very next frame shows the
// look that was on stage when it was recorded, not cue 1's.
TEST(CueSession, TheRecordedCueBecomesActiveSoTheLookStays) {
    CueSession session(one_cue(CueMode::tracking));
    Stage stage(std::vector<FixtureState>(2));
    Playback playback;
    playback.go(0);
    PlaybackState output = play(stage, playback, session.list(), 10, at(10s));
    stage.set(Source::programmer, 0, kDimmer, state(0, 1.0f), at(10s));
    stage.set(Source::programmer, 1, kPan | kDimmer, state(-30, 0.6f), at(10s));
    const std::vector<FixtureState> before = stage.resolve(at(10s));
    ASSERT_EQ(session.record(std::nullopt, stage, playback, output, at(10s), 10), 1u);
    output = play(stage, playback, session.list(), 10.02, at(10.02s));
    EXPECT_EQ(output.current, 1u);
    EXPECT_TRUE(output.running.empty());
    EXPECT_EQ(stage.resolve(at(10.02s)), before);
    // BACK from it returns to cue 1, as from any cue of the list.
    playback.back(20);
    EXPECT_EQ(play(stage, playback, session.list(), 25, at(25s)).current, 0u);
    EXPECT_EQ(stage.resolve(0, at(25s)).dimmer, 0.5f);
}

TEST(CueSession, RecordRefusesAnEmptyProgrammerAndATakenNumber) {
    CueSession session(one_cue(CueMode::tracking));
    Stage stage(std::vector<FixtureState>(2));
    Playback playback;
    const PlaybackState output = play(stage, playback, session.list(), 1, at(1s));
    const auto empty = session.record(std::nullopt, stage, playback, output, at(1s), 1);
    ASSERT_FALSE(empty);
    EXPECT_EQ(empty.error().message, "the programmer is empty");
    stage.set(Source::programmer, 0, kDimmer, state(0, 0.3f), at(1s));
    const auto taken = session.record(CueNumber::whole(1), stage, playback, output, at(1s), 1);
    ASSERT_FALSE(taken);
    EXPECT_EQ(taken.error().message, "cue 1 exists");
    EXPECT_EQ(session.list().cues.size(), 1u);
    EXPECT_EQ(stage.held(Source::programmer, 0), kDimmer);  // nothing half-done
    EXPECT_FALSE(session.autosave().dirty());
    EXPECT_EQ(playback.state(session.list(), stage.base(), 2).current, std::nullopt);
}

TEST(CueSession, UpdateDeleteRenumber) {
    CueSession session(one_cue(CueMode::tracking));
    Stage stage(std::vector<FixtureState>(2));
    const auto nothing = session.update(0, stage, at(1s));
    ASSERT_FALSE(nothing);
    EXPECT_EQ(nothing.error().message, "the programmer is empty");
    EXPECT_FALSE(session.autosave().dirty());

    stage.set(Source::programmer, 1, kDimmer, state(0, 0.9f), at(1s));
    ASSERT_TRUE(session.update(0, stage, at(1s)));
    ASSERT_EQ(session.list().cues[0].fixtures.size(), 2u);
    EXPECT_EQ(session.list().cues[0].fixtures[1].values.dimmer, 0.9f);
    EXPECT_EQ(stage.held(Source::programmer, 1), ParamSet{});
    EXPECT_TRUE(session.autosave().due(at(1s)));
    session.autosave().autosaved();

    stage.set(Source::programmer, 0, kDimmer, state(0, 0.1f), at(2s));
    Playback playback;
    ASSERT_EQ(session.record(std::nullopt, stage, playback, play(stage, playback, session.list(), 2, at(2s)), at(2s),
                             2),
              1u);
    session.autosave().autosaved();
    EXPECT_EQ(session.renumber(1, CueNumber::whole(2), at(3s)), 1u);  // its own number: no edit
    EXPECT_FALSE(session.autosave().pending());
    const auto taken = session.renumber(1, CueNumber::whole(1), at(3s));
    ASSERT_FALSE(taken);
    EXPECT_EQ(taken.error().message, "cue 1 exists");
    EXPECT_EQ(session.renumber(1, *CueNumber::parse("0.5"), at(3s)), 0u);
    EXPECT_TRUE(session.autosave().due(at(3s)));
    session.autosave().autosaved();
    session.remove(0, at(4s));
    ASSERT_EQ(session.list().cues.size(), 1u);
    EXPECT_EQ(session.list().cues[0].number.text(), "1");
    EXPECT_TRUE(session.autosave().due(at(4s)));
}

TEST(CueSession, ModeAndMoveInBlackWaitForTheClock) {
    CueSession session(one_cue(CueMode::tracking));
    session.set_mode(CueMode::tracking, at(1s));
    EXPECT_FALSE(session.autosave().dirty());
    session.set_mode(CueMode::cue_only, at(1s));
    session.set_move_in_black(true, at(2s));
    EXPECT_EQ(session.list().mode, CueMode::cue_only);
    EXPECT_TRUE(session.list().move_in_black);
    EXPECT_FALSE(session.autosave().due(at(5.9s)));
    EXPECT_TRUE(session.autosave().due(at(6s)));
}

// A fixture inserted first moves every index on (the file, by fixture number, stays the same);
// then fixtures are deleted and their values dropped, which is an edit.
TEST(CueSession, TheListFollowsARigChange) {
    CueList list = one_cue(CueMode::tracking);
    list.cues[0].fixtures.push_back({1, kDimmer, state(0, 0.7f)});
    CueSession session(list);
    const std::vector<std::optional<std::size_t>> moved{std::nullopt, 0, 1};
    session.rig_changed(moved, at(1s));  // only indices moved: the file is the same
    EXPECT_FALSE(session.autosave().dirty());
    ASSERT_EQ(session.list().cues[0].fixtures.size(), 2u);
    EXPECT_EQ(session.list().cues[0].fixtures[0].fixture, 1u);
    EXPECT_EQ(session.list().cues[0].fixtures[1].fixture, 2u);

    const std::vector<std::optional<std::size_t>> deleted{2, std::nullopt};  // fixtures 0 and 1 gone
    session.rig_changed(deleted, at(2s));
    ASSERT_EQ(session.list().cues[0].fixtures.size(), 1u);
    EXPECT_EQ(session.list().cues[0].fixtures[0].fixture, 0u);
    EXPECT_EQ(session.list().cues[0].fixtures[0].values.dimmer, 0.7f);
    EXPECT_TRUE(session.autosave().due(at(2s)));
}

}  // namespace
}  // namespace previs
