// A light focused by hand (manual_focus.hpp): a dimmer-only PAR's pan and tilt are its look's,
// within its yoke's travel, given to a selection at once; a moving head's channels point it, so it
// is refused; the session's stage follows a focus, and undo takes it back.
#include <gtest/gtest.h>

#include <chrono>
#include <vector>

#include "previs/core/manual_focus.hpp"
#include "previs/core/show_session.hpp"
#include "rig_builders.hpp"

namespace previs {
namespace {

using namespace std::chrono_literals;
using test::dimmer_type;
using test::fixture;

const ShowSession::Time kT0 = ShowSession::Time{} + 1000s;

// A PAR on one dimmer channel in a yoke of the built-in par's travel.
FixtureType par_type() {
    FixtureType t = dimmer_type();
    t.name = "PAR";
    t.pan_range_deg = kHandFocusPanRangeDeg;
    t.tilt_range_deg = kHandFocusTiltRangeDeg;
    return t;
}

// A moving head whose mode "2ch" drives pan and tilt.
FixtureType head_type() {
    FixtureType t;
    t.name = "Head";
    DmxMode mode;
    mode.name = "2ch";
    mode.footprint = 2;
    DmxChannel pan, tilt;
    pan.attribute = Attribute::Pan;
    pan.ranges = {{0, 255, RangeKind::linear, -270, 270, 0}};
    tilt.attribute = Attribute::Tilt;
    tilt.coarse = 1;
    tilt.ranges = {{0, 255, RangeKind::linear, -135, 135, 0}};
    mode.channels = {pan, tilt};
    t.modes.push_back(mode);
    return t;
}

// PARs 101 and 102, head 201.
Show rig() {
    Show show;
    show.rig.types = {par_type(), head_type()};
    show.rig.fixtures = {fixture(101, "PAR 1", "1ch", 1, 1), fixture(102, "PAR 2", "1ch", 1, 2),
                         fixture(201, "Head 1", "2ch", 1, 3, 1)};
    show.type_refs = {{"par", "par"}, {"head", "head.json"}};
    show.fixture_states.resize(3);
    return show;
}

TEST(ManualFocus, ALightWithoutPanAndTiltChannelsInAYokeIsFocusedByHand) {
    EXPECT_TRUE(focused_by_hand(par_type(), par_type().modes[0]));
    EXPECT_FALSE(focused_by_hand(head_type(), head_type().modes[0]));
    FixtureType box = par_type();  // no yoke: a hazer's travel is 0
    box.pan_range_deg = box.tilt_range_deg = 0.0f;
    EXPECT_FALSE(focused_by_hand(box, box.modes[0]));
}

TEST(ManualFocus, EverySelectedLightTakesTheFocusAndNothingElseChanges) {
    const Show show = rig();
    const std::vector<std::size_t> both{0, 1};
    const auto tilted = plan_focus(show, both, {.tilt_deg = -30.0f});
    ASSERT_TRUE(tilted) << tilted.error().message;
    ASSERT_EQ(tilted->size(), 3u);
    EXPECT_EQ((*tilted)[0].tilt_deg, -30.0f);
    EXPECT_EQ((*tilted)[1].tilt_deg, -30.0f);
    EXPECT_EQ((*tilted)[0].pan_deg, 0.0f);
    EXPECT_EQ((*tilted)[2].tilt_deg, 0.0f);
    const std::vector<std::size_t> second{1};
    const auto panned = plan_focus(show, second, {.pan_deg = 180.0f, .tilt_deg = 135.0f});  // the travel's ends
    ASSERT_TRUE(panned) << panned.error().message;
    EXPECT_EQ((*panned)[1].pan_deg, 180.0f);
    EXPECT_EQ((*panned)[1].tilt_deg, 135.0f);
    EXPECT_EQ((*panned)[0].pan_deg, 0.0f);
}

TEST(ManualFocus, OutOfTheTravelOrAMovingHeadIsRefusedWhole) {
    const Show show = rig();
    const std::vector<std::size_t> both{0, 1};
    auto r = plan_focus(show, both, {.tilt_deg = -150.0f});
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().message, "focus tilt: -150 is out of fixture 101 \"PAR 1\"'s travel [-135, 135]");
    r = plan_focus(show, both, {.pan_deg = 180.5f});
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().message, "focus pan: 180.5 is out of fixture 101 \"PAR 1\"'s travel [-180, 180]");
    const std::vector<std::size_t> with_head{0, 2};
    r = plan_focus(show, with_head, {.pan_deg = 10.0f});
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().message,
              "focus: fixture 201 \"Head 1\" is not focused by hand (its DMX mode \"2ch\" drives its pan and tilt)");
}

// The focus reaches the stage (the frame's targets and, stepped instantly, the heads), and is an
// undo step of its own.
TEST(ManualFocus, TheSessionsStageFollowsAndUndoTakesItBack) {
    ShowSession session(rig(), {}, {}, kT0);
    const std::vector<std::size_t> first{0};
    auto looks = plan_focus(session.show(), first, {.pan_deg = 45.0f, .tilt_deg = -30.0f});
    ASSERT_TRUE(looks);
    session.set_looks(std::move(*looks), kT0 + 1s);
    EXPECT_EQ(session.show().fixture_states[0].tilt_deg, -30.0f);
    EXPECT_TRUE(session.show_clock().dirty());
    Frame frame = session.frame({.time_s = 0.0, .now = kT0 + 1s, .instant = true});
    EXPECT_EQ(frame.targets[0].pan_deg, 45.0f);
    EXPECT_EQ(frame.states[0].tilt_deg, -30.0f);
    EXPECT_EQ(frame.states[1].tilt_deg, 0.0f);
    session.commit(kT0 + 2s);
    session.undo(kT0 + 3s);
    EXPECT_EQ(session.show().fixture_states[0].tilt_deg, 0.0f);
    frame = session.frame({.time_s = 0.1, .now = kT0 + 3s, .instant = true});
    EXPECT_EQ(frame.targets[0].tilt_deg, 0.0f);
}

}  // namespace
}  // namespace previs
