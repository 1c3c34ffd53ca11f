// Editing cue lists (record, update, renumber) and the timelines of replays and stills.
#include <gtest/gtest.h>

#include "previs/core/cue_edit.hpp"
#include "previs/core/timeline.hpp"

namespace previs {
namespace {

using namespace std::chrono_literals;

const ParamSet kPan = param_bit(Param::Pan);
const ParamSet kDimmer = param_bit(Param::Dimmer);

CueFixture values(std::size_t fixture, ParamSet params, float pan, float dimmer) {
    FixtureState s;
    s.pan_deg = pan;
    s.dimmer = dimmer;
    return {fixture, params, s};
}

Cue cue(int number, double fade, std::vector<CueFixture> fixtures = {}) {
    Cue c;
    c.number = CueNumber::whole(number);
    c.timing = {fade, 0.0};
    c.fixtures = std::move(fixtures);
    return c;
}

TEST(CueEdit, TrackingRecordsOnlyWhatChanges) {
    const std::vector<FixtureState> base(2);
    CueList list;
    const std::vector<CueFixture> first{values(0, kPan | kDimmer, 10, 1), values(1, kDimmer, 0, 0.5f)};
    ASSERT_EQ(record_cue(list, CueNumber::whole(1), first, base), 0u);
    EXPECT_EQ(list.cues[0].fixtures.size(), 2u);
    // The programmer now holds fixture 0 with pan 10 (as cue 1) and dimmer 0.2 (a change).
    const std::vector<CueFixture> second{values(0, kPan | kDimmer, 10, 0.2f), values(1, kDimmer, 0, 0.5f)};
    ASSERT_EQ(record_cue(list, CueNumber::whole(2), second, base), 1u);
    ASSERT_EQ(list.cues[1].fixtures.size(), 1u);
    EXPECT_EQ(list.cues[1].fixtures[0].fixture, 0u);
    EXPECT_EQ(list.cues[1].fixtures[0].params, kDimmer);
    EXPECT_EQ(list.cues[1].fixtures[0].values.dimmer, 0.2f);
    // Cue-only keeps everything.
    list.mode = CueMode::cue_only;
    ASSERT_EQ(record_cue(list, CueNumber::whole(3), second, base), 2u);
    EXPECT_EQ(list.cues[2].fixtures.size(), 2u);
    EXPECT_EQ(list.cues[2].fixtures[0].params, kPan | kDimmer);
}

TEST(CueEdit, RecordBetweenCuesAndRefuseAnExistingNumber) {
    const std::vector<FixtureState> base(1);
    CueList list;
    list.cues = {cue(1, 3), cue(2, 3)};
    EXPECT_EQ(next_cue_number(list).text(), "3");
    const std::vector<CueFixture> v{values(0, kDimmer, 0, 1)};
    const auto half = CueNumber::parse("1.5");
    ASSERT_TRUE(half);
    EXPECT_EQ(record_cue(list, *half, v, base), 1u);
    EXPECT_EQ(list.cues[1].number.text(), "1.5");
    const auto again = record_cue(list, CueNumber::whole(2), v, base);
    ASSERT_FALSE(again);
    EXPECT_EQ(again.error().message, "cue 2 exists");
    EXPECT_EQ(list.cues.size(), 3u);
    EXPECT_EQ(next_cue_number(CueList{}).text(), "1");
}

TEST(CueEdit, UpdateMergesAndRenumberKeepsOrder) {
    CueList list;
    list.cues = {cue(1, 3, {values(1, kPan, 5, 0)}), cue(2, 3), cue(3, 3)};
    const std::vector<CueFixture> v{values(0, kDimmer, 0, 0.7f), values(1, kDimmer, 0, 0.3f)};
    update_cue(list, 0, v);
    ASSERT_EQ(list.cues[0].fixtures.size(), 2u);
    EXPECT_EQ(list.cues[0].fixtures[0].fixture, 0u);  // kept sorted by fixture
    EXPECT_EQ(list.cues[0].fixtures[1].params, kPan | kDimmer);
    EXPECT_EQ(list.cues[0].fixtures[1].values.pan_deg, 5.0f);
    EXPECT_EQ(list.cues[0].fixtures[1].values.dimmer, 0.3f);

    EXPECT_EQ(renumber_cue(list, 0, CueNumber::whole(4)), 2u);
    EXPECT_EQ(list.cues[0].number.text(), "2");
    EXPECT_EQ(list.cues[2].number.text(), "4");
    const auto taken = renumber_cue(list, 0, CueNumber::whole(3));
    ASSERT_FALSE(taken);
    EXPECT_EQ(taken.error().message, "cue 3 exists");
}

TEST(CueEdit, HeldValuesAreTheProgrammersOwn) {
    Stage stage(std::vector<FixtureState>(3));
    const Stage::Time now = Stage::Time{} + 10s;
    FixtureState s;
    s.dimmer = 0.4f;
    stage.set(Source::programmer, 2, kDimmer, s, now);
    stage.set(Source::network, 0, kDimmer, s, now);
    const std::vector<CueFixture> held = held_values(stage, Source::programmer, now);
    ASSERT_EQ(held.size(), 1u);
    EXPECT_EQ(held[0].fixture, 2u);
    EXPECT_EQ(held[0].params, kDimmer);
    EXPECT_EQ(held[0].values.dimmer, 0.4f);
}

TEST(Timeline, ReplayWaitsForEachCueAndHolds) {
    CueList list;
    list.cues = {cue(1, 2), cue(2, 4), cue(3, 1)};
    list.cues[1].timing.delay_s = 1;  // cue 2 completes 5 s after its GO
    const Timeline t = replay_timeline(list, 0, 2, 0.5);
    ASSERT_EQ(t.events.size(), 3u);
    EXPECT_EQ(t.events[0].action, PlaybackAction::go_to);
    EXPECT_EQ(t.events[0].cue, CueNumber::whole(1));
    EXPECT_DOUBLE_EQ(t.events[0].time_s, 0.0);
    EXPECT_DOUBLE_EQ(t.events[1].time_s, 2.5);
    EXPECT_DOUBLE_EQ(t.events[2].time_s, 8.0);
    EXPECT_DOUBLE_EQ(t.end_s, 9.5);
    EXPECT_EQ(t.starts_after, std::nullopt);
    // From cue 2: cue 1's end state at once, then a GO, as a run from the top has it when 2 starts.
    const Timeline middle = replay_timeline(list, 1, 1, 0.0);
    ASSERT_EQ(middle.events.size(), 2u);
    EXPECT_EQ(middle.events[0].action, PlaybackAction::jump_to);
    EXPECT_EQ(middle.events[0].cue, CueNumber::whole(1));
    EXPECT_EQ(middle.events[1].action, PlaybackAction::go);
    EXPECT_DOUBLE_EQ(middle.events[1].time_s, 0.0);
    EXPECT_EQ(middle.starts_after, CueNumber::whole(1));
    EXPECT_DOUBLE_EQ(middle.clock_s, 2.0);  // when cue 2 GOes in a run from the top with hold 0
    EXPECT_DOUBLE_EQ(t.clock_s, 0.0);
    EXPECT_DOUBLE_EQ(middle.end_s, 5.0);
}

TEST(Timeline, FollowsGoByThemselves) {
    CueList list;
    list.cues = {cue(1, 2), cue(2, 4), cue(3, 1)};
    list.cues[0].follow_s = 1.0;
    list.cues[2].follow_s = 0.5;  // on the last cue: the replay ends when it would leave
    const Timeline t = replay_timeline(list, 0, 2, 1.0);
    ASSERT_EQ(t.events.size(), 2u);  // cue 2 comes by the follow, cue 3 by a GO
    EXPECT_DOUBLE_EQ(t.events[1].time_s, 1.0 + 4.0 + 1.0);
    EXPECT_DOUBLE_EQ(t.end_s, 6.5);
}

TEST(Timeline, StillIsTheCompleteCueWithoutFollows) {
    CueList list;
    list.cues = {cue(1, 2), cue(2, 4)};
    list.cues[0].follow_s = 1.0;
    list.cues[0].group_timing[std::size_t(ParamGroup::color)] = Timing{6.0, 1.0};
    const StillMoment m = still_moment(list, 0);
    EXPECT_FALSE(m.list.cues[0].follow_s);
    ASSERT_EQ(m.events.size(), 1u);
    EXPECT_EQ(m.events[0].cue, CueNumber::whole(1));
    EXPECT_DOUBLE_EQ(m.time_s, 7.0);
    list.move_in_black = true;  // a move in black starts once the intensity fade (2 s) is complete
    EXPECT_DOUBLE_EQ(still_moment(list, 0).time_s, 8.0);
}

}  // namespace
}  // namespace previs
