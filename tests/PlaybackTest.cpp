// Cues and their playback on a jumped clock: cue numbers, tracking and cue-only looks, fades at
// exact times, group times, discrete snaps, follows, BACK, GOTO, RELEASE, overlapping fades and
// move-in-black.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <utility>

#include "previs/core/cue.hpp"
#include "previs/core/playback.hpp"

namespace previs {
namespace {

CueNumber num(std::string_view text) { return CueNumber::parse(text).value(); }

// What a cue records of one fixture, scalar params only; others are set on the result.
CueFixture rec(std::size_t fixture, std::initializer_list<std::pair<Param, float>> values) {
    CueFixture cf;
    cf.fixture = fixture;
    for (const auto& [p, v] : values) {
        cf.params |= param_bit(p);
        switch (p) {
            case Param::Pan: cf.values.pan_deg = v; break;
            case Param::Tilt: cf.values.tilt_deg = v; break;
            case Param::Zoom: cf.values.zoom_deg = v; break;
            case Param::Dimmer: cf.values.dimmer = v; break;
            default: ADD_FAILURE() << "rec() takes scalar params only";
        }
    }
    return cf;
}

Cue cue(std::string_view number, Timing timing, std::vector<CueFixture> fixtures) {
    Cue c;
    c.number = num(number);
    c.timing = timing;
    c.fixtures = std::move(fixtures);
    return c;
}

ParamSet params(std::initializer_list<Param> ps) {
    ParamSet set;
    for (Param p : ps) set |= param_bit(p);
    return set;
}

void expect_same(const PlaybackState& a, const PlaybackState& b) {
    EXPECT_EQ(a.current, b.current);
    EXPECT_EQ(a.follow_at_s, b.follow_at_s);
    ASSERT_EQ(a.params.size(), b.params.size());
    ASSERT_EQ(a.values.size(), b.values.size());
    for (std::size_t f = 0; f < a.values.size(); ++f) {
        EXPECT_EQ(a.params[f], b.params[f]) << "fixture " << f;
        for (std::size_t p = 0; p < kParamCount; ++p)
            EXPECT_TRUE(same_param(static_cast<Param>(p), a.values[f], b.values[f]))
                << "fixture " << f << " " << param_name(static_cast<Param>(p));
    }
    ASSERT_EQ(a.running.size(), b.running.size());
    for (std::size_t i = 0; i < a.running.size(); ++i) {
        EXPECT_EQ(a.running[i].cue, b.running[i].cue);
        EXPECT_EQ(a.running[i].progress, b.running[i].progress);
    }
}

const Param kPan = Param::Pan;
const Param kDim = Param::Dimmer;

TEST(CueNumber, ParsesAndPrints) {
    EXPECT_EQ(num("1").thousandths, 1000);
    EXPECT_EQ(num("1.5").thousandths, 1500);
    EXPECT_EQ(num("12.125").thousandths, 12125);
    EXPECT_EQ(num("0.5").thousandths, 500);
    EXPECT_EQ(num("2.100").thousandths, 2100);
    EXPECT_EQ(num("0").thousandths, 0);
    EXPECT_EQ(num("1").text(), "1");
    EXPECT_EQ(num("1.5").text(), "1.5");
    EXPECT_EQ(num("12.125").text(), "12.125");
    EXPECT_EQ(num("0.5").text(), "0.5");
    EXPECT_EQ(num("2.100").text(), "2.1");
    EXPECT_EQ(num("3.05").text(), "3.05");
    EXPECT_EQ(num("3.005").text(), "3.005");
    EXPECT_EQ(CueNumber::whole(7).text(), "7");
    EXPECT_EQ(CueNumber{12340}.text(), "12.34");
}

TEST(CueNumber, OrdersAsDecimals) {
    EXPECT_LT(num("0.5"), num("1"));
    EXPECT_LT(num("1"), num("1.5"));
    EXPECT_LT(num("1.5"), num("1.55"));
    EXPECT_LT(num("1.55"), num("2"));
    EXPECT_LT(num("9.999"), num("10"));
    EXPECT_EQ(num("1.5"), num("1.50"));
    EXPECT_EQ(num("4"), CueNumber::whole(4));
}

TEST(CueNumber, RejectsBadInputs) {
    for (const char* bad : {"",   "-1", "+1", "1.2345", "1e3", "1E3",  " 1",       "1 ",   "1. 5", "a",
                            "1a", "1.", ".5", "1.2.3",  "1,5", "-0.5", "99999999", "0x10", "inf",  "nan"})
        EXPECT_EQ(CueNumber::parse(bad), std::nullopt) << '"' << bad << '"';
    EXPECT_NE(CueNumber::parse("2147483.647"), std::nullopt);  // the largest that fits
    EXPECT_EQ(CueNumber::parse("2147483.648"), std::nullopt);
}

TEST(CueList, FindsByNumber) {
    CueList list;
    list.cues = {cue("1", {}, {}), cue("1.5", {}, {}), cue("3", {}, {})};
    EXPECT_EQ(list.find(num("1")), 0u);
    EXPECT_EQ(list.find(num("1.5")), 1u);
    EXPECT_EQ(list.find(num("3")), 2u);
    EXPECT_EQ(list.find(num("2")), std::nullopt);
    EXPECT_EQ(list.find(num("4")), std::nullopt);
}

TEST(Cue, DurationIsTheLongestGroup) {
    Cue c = cue("1", {3.0, 0.5}, {});
    EXPECT_EQ(c.duration_s(), 3.5);
    c.group_timing[static_cast<std::size_t>(ParamGroup::intensity)] = Timing{1.0, 5.0};
    EXPECT_EQ(c.duration_s(), 6.0);
    c.group_timing[static_cast<std::size_t>(ParamGroup::beam)] = Timing{7.0, 0.0};
    EXPECT_EQ(c.duration_s(), 7.0);
    EXPECT_EQ(c.timing_of(ParamGroup::color).fade_s, 3.0);
    EXPECT_EQ(c.timing_of(ParamGroup::intensity).delay_s, 5.0);
}

CueList three_cues(CueMode mode) {
    CueList list;
    list.mode = mode;
    list.cues = {
        cue("1", {}, {rec(0, {{kPan, 10}, {kDim, 1}})}),
        cue("2", {}, {rec(0, {{Param::Tilt, 20}}), rec(1, {{kDim, 0.5f}})}),
        cue("3", {}, {rec(0, {{kPan, 30}})}),
    };
    return list;
}

TEST(CueLook, TrackingCarriesTheLatestValueForward) {
    std::vector<FixtureState> base(2);
    base[1].dimmer = 0.25f;
    base[0].zoom_deg = 12;
    const CueList list = three_cues(CueMode::tracking);
    const Look look = cue_look(list, 2, base);
    ASSERT_EQ(look.params.size(), 2u);
    EXPECT_EQ(look.params[0], params({kPan, Param::Tilt, kDim}));
    EXPECT_EQ(look.values[0].pan_deg, 30.0f);
    EXPECT_EQ(look.values[0].tilt_deg, 20.0f);
    EXPECT_EQ(look.values[0].dimmer, 1.0f);
    EXPECT_EQ(look.values[0].zoom_deg, 12.0f);  // never recorded: not held, the base's value
    EXPECT_EQ(look.params[1], params({kDim}));
    EXPECT_EQ(look.values[1].dimmer, 0.5f);
    const Look first = cue_look(list, 0, base);
    EXPECT_EQ(first.params[1], ParamSet{});
    EXPECT_EQ(first.values[1].dimmer, 0.25f);
    EXPECT_EQ(look.moved_in_black[0], ParamSet{});
}

TEST(CueLook, CueOnlyHoldsJustTheCue) {
    std::vector<FixtureState> base(2);
    base[1].dimmer = 0.25f;
    const CueList list = three_cues(CueMode::cue_only);
    const Look look = cue_look(list, 2, base);
    EXPECT_EQ(look.params[0], params({kPan}));
    EXPECT_EQ(look.values[0].pan_deg, 30.0f);
    EXPECT_EQ(look.values[0].tilt_deg, 0.0f);
    EXPECT_EQ(look.values[0].dimmer, 0.0f);
    EXPECT_EQ(look.params[1], ParamSet{});
    EXPECT_EQ(look.values[1].dimmer, 0.25f);
    const Look second = cue_look(list, 1, base);
    EXPECT_EQ(second.params[0], params({Param::Tilt}));
    EXPECT_EQ(second.values[0].pan_deg, 0.0f);
}

TEST(CueLook, SeveralAtOnceMatchOneByOne) {
    const std::vector<FixtureState> base(2);
    const CueList list = three_cues(CueMode::tracking);
    const std::vector<std::size_t> which{2, 0, 2};
    const std::vector<Look> looks = cue_looks(list, which, base);
    ASSERT_EQ(looks.size(), 3u);
    for (std::size_t i = 0; i < which.size(); ++i) {
        const Look one = cue_look(list, which[i], base);
        EXPECT_EQ(looks[i].params, one.params);
        EXPECT_EQ(looks[i].values[0].pan_deg, one.values[0].pan_deg);
    }
}

// Fixture 0 goes dark in cue 2 and comes back lit at pan 90 in cue 3; fixture 1 stays lit in
// cue 2 while cue 3 moves it; fixture 2 is dark in both cues 2 and 3.
CueList dark_in_two(bool move_in_black) {
    CueList list;
    list.move_in_black = move_in_black;
    Cue two = cue("2", {4.0, 0.0}, {rec(0, {{kDim, 0}}), rec(2, {{kDim, 0}})});
    two.group_timing[static_cast<std::size_t>(ParamGroup::intensity)] = Timing{2.0, 1.0};
    Cue three = cue("3", {0.0, 0.0},
                    {rec(0, {{kDim, 1}, {kPan, 90}, {Param::Zoom, 15}}), rec(1, {{kPan, 45}}), rec(2, {{kPan, 60}})});
    three.fixtures[0].params |= param_bit(Param::Shutter1);
    three.fixtures[0].values.shutter = ShutterMode::strobe;
    list.cues = {
        cue("1", {0.0, 0.0}, {rec(0, {{kDim, 1}, {kPan, 10}}), rec(1, {{kDim, 1}}), rec(2, {{kDim, 1}})}),
        two,
        three,
    };
    return list;
}

TEST(CueLook, MoveInBlackPresetsTheNextCue) {
    const std::vector<FixtureState> base(3);
    const Look look = cue_look(dark_in_two(true), 1, base);
    EXPECT_EQ(look.values[0].pan_deg, 90.0f);
    EXPECT_EQ(look.values[0].zoom_deg, 15.0f);
    EXPECT_EQ(look.values[0].dimmer, 0.0f);
    EXPECT_EQ(look.values[0].shutter, ShutterMode::open);  // intensity is not preset
    EXPECT_EQ(look.params[0], params({kDim, kPan, Param::Zoom}));
    EXPECT_EQ(look.moved_in_black[0], params({kPan, Param::Zoom}));
    EXPECT_EQ(look.values[1].pan_deg, 0.0f);  // lit in cue 2: moves in cue 3
    EXPECT_EQ(look.moved_in_black[1], ParamSet{});
    EXPECT_EQ(look.values[2].pan_deg, 0.0f);  // dark in cue 3 too: nothing to prepare
    EXPECT_EQ(look.moved_in_black[2], ParamSet{});

    const Look off = cue_look(dark_in_two(false), 1, base);
    EXPECT_EQ(off.values[0].pan_deg, 10.0f);
    EXPECT_EQ(off.moved_in_black[0], ParamSet{});
    // The last cue has no next cue to prepare.
    EXPECT_EQ(cue_look(dark_in_two(true), 2, base).moved_in_black[0], ParamSet{});
}

TEST(Playback, FadesAtExactTimesAfterTheDelay) {
    std::vector<FixtureState> base(1);
    base[0].pan_deg = 20;  // newly held params fade from the base
    CueList list;
    list.cues = {cue("1", {4.0, 1.0}, {rec(0, {{kDim, 1}, {kPan, 80}})})};
    Playback pb;
    pb.go(10);

    PlaybackState s = pb.state(list, base, 9.5);
    EXPECT_EQ(s.current, std::nullopt);
    EXPECT_EQ(s.params[0], ParamSet{});
    EXPECT_EQ(s.values[0].pan_deg, 20.0f);

    s = pb.state(list, base, 10);
    EXPECT_EQ(s.current, 0u);
    EXPECT_EQ(s.params[0], params({kDim, kPan}));
    EXPECT_EQ(s.values[0].dimmer, 0.0f);
    EXPECT_EQ(s.values[0].pan_deg, 20.0f);
    ASSERT_EQ(s.running.size(), 1u);
    EXPECT_EQ(s.running[0].cue, 0u);
    EXPECT_EQ(s.running[0].progress, 0.0);

    s = pb.state(list, base, 11);  // the delay
    EXPECT_EQ(s.values[0].dimmer, 0.0f);
    EXPECT_EQ(s.values[0].pan_deg, 20.0f);

    s = pb.state(list, base, 12);
    EXPECT_FLOAT_EQ(s.values[0].dimmer, 0.25f);
    EXPECT_FLOAT_EQ(s.values[0].pan_deg, 35.0f);

    s = pb.state(list, base, 13);
    EXPECT_FLOAT_EQ(s.values[0].dimmer, 0.5f);
    EXPECT_FLOAT_EQ(s.values[0].pan_deg, 50.0f);
    ASSERT_EQ(s.running.size(), 1u);
    EXPECT_DOUBLE_EQ(s.running[0].progress, 0.6);

    s = pb.state(list, base, 15);
    EXPECT_EQ(s.values[0].dimmer, 1.0f);
    EXPECT_EQ(s.values[0].pan_deg, 80.0f);
    EXPECT_TRUE(s.running.empty());
    EXPECT_EQ(pb.state(list, base, 100).values[0].pan_deg, 80.0f);
}

TEST(Playback, ZeroFadeJumpsAtTheDelay) {
    const std::vector<FixtureState> base(1);
    CueList list;
    list.cues = {cue("1", {0.0, 2.0}, {rec(0, {{kDim, 1}})})};
    Playback pb;
    pb.go(10);
    EXPECT_EQ(pb.state(list, base, 11.999).values[0].dimmer, 0.0f);
    EXPECT_EQ(pb.state(list, base, 12).values[0].dimmer, 1.0f);
}

TEST(Playback, GroupsFadeInTheirOwnTimes) {
    const std::vector<FixtureState> base(1);
    CueList list;
    Cue c = cue("1", {4.0, 0.0}, {rec(0, {{kDim, 1}, {kPan, 80}})});
    c.group_timing[static_cast<std::size_t>(ParamGroup::position)] = Timing{2.0, 0.0};
    list.cues = {c};
    Playback pb;
    pb.go(0);

    PlaybackState s = pb.state(list, base, 1);
    EXPECT_FLOAT_EQ(s.values[0].pan_deg, 40.0f);
    EXPECT_FLOAT_EQ(s.values[0].dimmer, 0.25f);
    s = pb.state(list, base, 2);
    EXPECT_EQ(s.values[0].pan_deg, 80.0f);
    EXPECT_FLOAT_EQ(s.values[0].dimmer, 0.5f);
    s = pb.state(list, base, 3);
    EXPECT_EQ(s.values[0].pan_deg, 80.0f);
    EXPECT_FLOAT_EQ(s.values[0].dimmer, 0.75f);
    ASSERT_EQ(s.running.size(), 1u);
    EXPECT_DOUBLE_EQ(s.running[0].progress, 0.75);  // over the longest group
    s = pb.state(list, base, 4);
    EXPECT_EQ(s.values[0].dimmer, 1.0f);
    EXPECT_TRUE(s.running.empty());
}

TEST(Playback, DiscretePartsSnapWhenTheirFadeStarts) {
    const std::vector<FixtureState> base(1);  // open gobo, white, no prism, shutter open
    CueFixture cf;
    cf.params = params({Param::Gobo1, Param::Gobo1Pos, Param::Color, Param::Prism1, Param::Shutter1});
    cf.values.gobos[0].slot = 2;
    cf.values.gobos[0].shake_hz = 3;
    cf.values.gobos[0].rotation_deg = 90;
    cf.values.color = {1, 0, 0};
    cf.values.color_slot = 3;
    cf.values.prism_slot = 1;
    cf.values.shutter = ShutterMode::strobe;
    cf.values.strobe_hz = 10;
    CueList list;
    Cue c = cue("1", {2.0, 1.0}, {cf});
    c.group_timing[static_cast<std::size_t>(ParamGroup::intensity)] = Timing{2.0, 1.5};  // Shutter1
    list.cues = {c};
    Playback pb;
    pb.go(10);

    PlaybackState s = pb.state(list, base, 10.999);
    EXPECT_EQ(s.values[0].gobos[0].slot, 0);
    EXPECT_EQ(s.values[0].gobos[0].shake_hz, 0.0f);
    EXPECT_EQ(s.values[0].color_slot, 0);
    EXPECT_EQ(s.values[0].prism_slot, 0);
    EXPECT_EQ(s.values[0].color, glm::vec3(1, 1, 1));

    s = pb.state(list, base, 11);
    EXPECT_EQ(s.values[0].gobos[0].slot, 2);
    EXPECT_EQ(s.values[0].gobos[0].shake_hz, 3.0f);
    EXPECT_EQ(s.values[0].color_slot, 3);
    EXPECT_EQ(s.values[0].prism_slot, 1);
    EXPECT_EQ(s.values[0].color, glm::vec3(1, 1, 1));  // rgb fades from here
    EXPECT_EQ(s.values[0].gobos[0].rotation_deg, 0.0f);
    EXPECT_EQ(s.values[0].shutter, ShutterMode::open);  // its own group's delay: 1.5 s
    EXPECT_EQ(s.values[0].strobe_hz, 0.0f);

    s = pb.state(list, base, 11.5);
    EXPECT_EQ(s.values[0].shutter, ShutterMode::strobe);
    EXPECT_EQ(s.values[0].strobe_hz, 10.0f);

    s = pb.state(list, base, 12);
    EXPECT_FLOAT_EQ(s.values[0].color.y, 0.5f);
    EXPECT_EQ(s.values[0].color.x, 1.0f);
    EXPECT_FLOAT_EQ(s.values[0].gobos[0].rotation_deg, 45.0f);

    s = pb.state(list, base, 13);
    EXPECT_EQ(s.values[0].color, glm::vec3(1, 0, 0));
    EXPECT_EQ(s.values[0].gobos[0].rotation_deg, 90.0f);
}

// Cue 1 follows on to 2 after 2 s, 2 to 3 after 3 s; cue 3 is the last, so its follow does nothing.
CueList follow_chain() {
    CueList list;
    list.cues = {
        cue("1", {1.0, 0.0}, {rec(0, {{kDim, 0.25f}})}),
        cue("2", {1.0, 0.0}, {rec(0, {{kDim, 0.5f}})}),
        cue("3", {1.0, 0.0}, {rec(0, {{kDim, 1}})}),
    };
    list.cues[0].follow_s = 2.0;
    list.cues[1].follow_s = 3.0;
    list.cues[2].follow_s = 1.0;
    return list;
}

TEST(Playback, FollowsChain) {
    const std::vector<FixtureState> base(1);
    const CueList list = follow_chain();
    Playback pb;
    pb.go(10);

    PlaybackState s = pb.state(list, base, 11.999);
    EXPECT_EQ(s.current, 0u);
    EXPECT_EQ(s.follow_at_s, 12.0);
    s = pb.state(list, base, 12);
    EXPECT_EQ(s.current, 1u);
    EXPECT_EQ(s.follow_at_s, 15.0);
    EXPECT_EQ(s.values[0].dimmer, 0.25f);
    ASSERT_EQ(s.running.size(), 1u);
    EXPECT_EQ(s.running[0].cue, 1u);
    s = pb.state(list, base, 12.5);
    EXPECT_FLOAT_EQ(s.values[0].dimmer, 0.375f);
    s = pb.state(list, base, 14.999);
    EXPECT_EQ(s.current, 1u);
    s = pb.state(list, base, 15);
    EXPECT_EQ(s.current, 2u);
    EXPECT_EQ(s.follow_at_s, std::nullopt);  // the last cue's follow does nothing
    s = pb.state(list, base, 100);
    EXPECT_EQ(s.current, 2u);
    EXPECT_EQ(s.values[0].dimmer, 1.0f);
    EXPECT_EQ(s.follow_at_s, std::nullopt);
}

TEST(Playback, ManualEventsCancelAPendingFollow) {
    const std::vector<FixtureState> base(1);
    const CueList list = follow_chain();
    {
        Playback pb;  // a manual GO at 11 takes cue 2 early; cue 1's follow at 12 is gone
        pb.go(10);
        pb.go(11);
        PlaybackState s = pb.state(list, base, 12);
        EXPECT_EQ(s.current, 1u);
        EXPECT_EQ(s.follow_at_s, 14.0);  // cue 2's own follow, from the manual GO
        EXPECT_EQ(pb.state(list, base, 13.999).current, 1u);
        EXPECT_EQ(pb.state(list, base, 14).current, 2u);
    }
    {
        Playback pb;  // a GO at the very time of the follow takes its place: one GO, not two
        pb.go(10);
        pb.go(12);
        EXPECT_EQ(pb.state(list, base, 12).current, 1u);
        EXPECT_EQ(pb.state(list, base, 14.999).current, 1u);
        EXPECT_EQ(pb.state(list, base, 15).current, 2u);
    }
    {
        Playback pb;  // GOTO follows on as a GO does; BACK cancels and does not follow
        pb.go_to(num("2"), 10);
        EXPECT_EQ(pb.state(list, base, 12).follow_at_s, 13.0);
        pb.back(11);
        PlaybackState s = pb.state(list, base, 20);
        EXPECT_EQ(s.current, 0u);
        EXPECT_EQ(s.follow_at_s, std::nullopt);
    }
    {
        Playback pb;  // RELEASE cancels
        pb.go(10);
        pb.release(11);
        PlaybackState s = pb.state(list, base, 20);
        EXPECT_EQ(s.current, std::nullopt);
        EXPECT_EQ(s.follow_at_s, std::nullopt);
    }
    {
        Playback pb;  // a BACK from the first cue does nothing, so it cancels nothing either
        pb.go(10);
        pb.back(11);
        EXPECT_EQ(pb.state(list, base, 12).current, 1u);
    }
}

TEST(Playback, BackFadesInTheBackTimeWithoutDelay) {
    const std::vector<FixtureState> base(1);
    CueList list;
    list.back_fade_s = 2.0;
    list.cues = {
        cue("1", {0.0, 5.0}, {rec(0, {{kDim, 0.5f}})}),
        cue("2", {3.0, 2.0}, {rec(0, {{kDim, 1}})}),
    };
    Playback pb;
    pb.back(0);  // from nothing: nothing happens
    EXPECT_EQ(pb.state(list, base, 1).current, std::nullopt);
    pb.go(1);
    pb.go(10);
    EXPECT_EQ(pb.state(list, base, 15).values[0].dimmer, 1.0f);
    pb.back(20);

    PlaybackState s = pb.state(list, base, 20);
    EXPECT_EQ(s.current, 0u);
    EXPECT_EQ(s.values[0].dimmer, 1.0f);
    s = pb.state(list, base, 21);
    EXPECT_FLOAT_EQ(s.values[0].dimmer, 0.75f);
    ASSERT_EQ(s.running.size(), 1u);
    EXPECT_EQ(s.running[0].cue, 0u);
    EXPECT_DOUBLE_EQ(s.running[0].progress, 0.5);
    s = pb.state(list, base, 22);
    EXPECT_EQ(s.values[0].dimmer, 0.5f);
    EXPECT_TRUE(s.running.empty());

    pb.back(30);  // from the first cue: nothing happens
    s = pb.state(list, base, 31);
    EXPECT_EQ(s.current, 0u);
    EXPECT_EQ(s.values[0].dimmer, 0.5f);
    EXPECT_TRUE(s.running.empty());
}

TEST(Playback, GoToJumpsEitherWayWithTheCuesOwnTimes) {
    const std::vector<FixtureState> base(1);
    CueList list;
    list.cues = {
        cue("1", {2.0, 0.0}, {rec(0, {{kDim, 0.25f}})}),
        cue("2", {2.0, 0.0}, {rec(0, {{kDim, 0.5f}})}),
        cue("3", {4.0, 0.0}, {rec(0, {{kDim, 1}})}),
    };
    Playback pb;
    pb.go_to(num("3"), 0);
    PlaybackState s = pb.state(list, base, 1);
    EXPECT_EQ(s.current, 2u);
    EXPECT_FLOAT_EQ(s.values[0].dimmer, 0.25f);

    pb.go_to(num("1"), 10);  // backwards, in cue 1's own 2 s
    s = pb.state(list, base, 11);
    EXPECT_EQ(s.current, 0u);
    EXPECT_FLOAT_EQ(s.values[0].dimmer, 0.625f);
    EXPECT_EQ(pb.state(list, base, 12).values[0].dimmer, 0.25f);

    pb.go_to(num("7"), 20);    // unknown: ignored
    pb.go_to(num("1.5"), 21);  // unknown: ignored
    s = pb.state(list, base, 22);
    EXPECT_EQ(s.current, 0u);
    EXPECT_EQ(s.values[0].dimmer, 0.25f);
    EXPECT_TRUE(s.running.empty());

    pb.go(30);  // GO goes on from where GOTO left
    EXPECT_EQ(pb.state(list, base, 30).current, 1u);
}

// A jump (what record does) shows the cue at once whatever its times; what the cue does not
// change goes on fading as it was.
TEST(Playback, JumpToShowsTheCueAtOnce) {
    const std::vector<FixtureState> base(1);
    CueList list;
    list.cues = {
        cue("1", {10.0, 0.0}, {rec(0, {{kDim, 0.25f}, {kPan, 40}})}),
        cue("2", {4.0, 1.0}, {rec(0, {{kDim, 1}, {kPan, 40}})}),
        cue("3", {2.0, 0.0}, {rec(0, {{kDim, 0.5f}})}),
    };
    list.cues[1].follow_s = 6.0;
    Playback pb;
    pb.go(0);
    pb.jump_to(num("2"), 5);
    PlaybackState s = pb.state(list, base, 5);
    EXPECT_EQ(s.current, 1u);
    EXPECT_EQ(s.values[0].dimmer, 1.0f);
    EXPECT_EQ(s.values[0].pan_deg, 20.0f);  // cue 1's fade, halfway
    ASSERT_EQ(s.running.size(), 1u);        // cue 1's, not the jump
    EXPECT_EQ(s.running[0].cue, 0u);
    EXPECT_EQ(s.follow_at_s, 11.0);  // a jump follows like a GOTO
    EXPECT_EQ(pb.state(list, base, 7.5).values[0].pan_deg, 30.0f);
    s = pb.state(list, base, 11);
    EXPECT_EQ(s.current, 2u);
    EXPECT_EQ(s.values[0].dimmer, 1.0f);  // cue 3's own fade starts
    pb.jump_to(num("9"), 20);             // unknown: ignored
    EXPECT_EQ(pb.state(list, base, 20).current, 2u);
}

TEST(Playback, ReleaseLetsGoOfEverythingAtOnce) {
    std::vector<FixtureState> base(2);
    base[1].dimmer = 0.125f;
    CueList list;
    list.cues = {
        cue("1", {2.0, 0.0}, {rec(0, {{kDim, 1}, {kPan, 40}}), rec(1, {{kDim, 1}})}),
        cue("2", {10.0, 0.0}, {rec(0, {{kDim, 0.5f}})}),
    };
    Playback pb;
    pb.go(0);
    pb.go(5);
    pb.release(6);  // during cue 2's fade

    PlaybackState s = pb.state(list, base, 6);
    EXPECT_EQ(s.current, std::nullopt);
    EXPECT_EQ(s.params[0], ParamSet{});
    EXPECT_EQ(s.params[1], ParamSet{});
    EXPECT_EQ(s.values[0].dimmer, 0.0f);
    EXPECT_EQ(s.values[0].pan_deg, 0.0f);
    EXPECT_EQ(s.values[1].dimmer, 0.125f);
    EXPECT_TRUE(s.running.empty());
    EXPECT_FLOAT_EQ(pb.state(list, base, 5.5).values[0].dimmer, 0.975f);  // before it, still fading

    pb.go(10);  // from nothing again: the first cue, fading from the base
    s = pb.state(list, base, 11);
    EXPECT_EQ(s.current, 0u);
    EXPECT_FLOAT_EQ(s.values[0].dimmer, 0.5f);
    EXPECT_FLOAT_EQ(s.values[0].pan_deg, 20.0f);
    EXPECT_FLOAT_EQ(s.values[1].dimmer, 0.5625f);
}

TEST(Playback, GoPastTheLastCueDoesNothing) {
    const std::vector<FixtureState> base(1);
    CueList list;
    list.cues = {cue("1", {0.0, 0.0}, {rec(0, {{kDim, 1}})})};
    Playback pb;
    pb.go(0);
    pb.go(1);
    const PlaybackState s = pb.state(list, base, 2);
    EXPECT_EQ(s.current, 0u);
    EXPECT_EQ(s.values[0].dimmer, 1.0f);
    EXPECT_EQ(Playback{}.state(CueList{}, base, 0).current, std::nullopt);
    Playback empty;
    empty.go(0);
    EXPECT_EQ(empty.state(CueList{}, base, 1).current, std::nullopt);
}

TEST(Playback, CueOnlyDropsWhatTheNextCueDoesNotHold) {
    std::vector<FixtureState> base(1);
    base[0].pan_deg = 5;
    CueList list;
    list.mode = CueMode::cue_only;
    list.cues = {
        cue("1", {0.0, 0.0}, {rec(0, {{kDim, 1}, {kPan, 80}})}),
        cue("2", {4.0, 0.0}, {rec(0, {{kDim, 0.5f}})}),
    };
    Playback pb;
    pb.go(0);
    pb.go(10);
    const PlaybackState s = pb.state(list, base, 10);
    EXPECT_EQ(s.params[0], params({kDim}));
    EXPECT_EQ(s.values[0].pan_deg, 5.0f);  // at once: what is underneath shows
    EXPECT_EQ(s.values[0].dimmer, 1.0f);
}

// Cue 1 fades pan and dimmer in 8 s; cue 2, gone to halfway, changes only the dimmer, in 2 s.
TEST(Playback, SeveralCuesFadeAtOnce) {
    const std::vector<FixtureState> base(1);
    CueList list;
    list.cues = {
        cue("1", {8.0, 0.0}, {rec(0, {{kDim, 1}, {kPan, 80}})}),
        cue("2", {2.0, 0.0}, {rec(0, {{kDim, 0.5f}})}),
    };
    Playback pb;
    pb.go(0);
    pb.go(4);

    PlaybackState s = pb.state(list, base, 4);
    EXPECT_EQ(s.current, 1u);
    EXPECT_FLOAT_EQ(s.values[0].pan_deg, 40.0f);
    EXPECT_FLOAT_EQ(s.values[0].dimmer, 0.5f);  // cue 2 starts from where cue 1 had got to
    ASSERT_EQ(s.running.size(), 2u);
    EXPECT_EQ(s.running[0].cue, 0u);
    EXPECT_DOUBLE_EQ(s.running[0].progress, 0.5);
    EXPECT_EQ(s.running[1].cue, 1u);
    EXPECT_DOUBLE_EQ(s.running[1].progress, 0.0);

    s = pb.state(list, base, 5);
    EXPECT_FLOAT_EQ(s.values[0].pan_deg, 50.0f);  // cue 1's pan fade runs on
    // Halfway from cue 1's moving dimmer (0.625 at t = 5) to cue 2's 0.5.
    EXPECT_FLOAT_EQ(s.values[0].dimmer, 0.5625f);
    ASSERT_EQ(s.running.size(), 2u);
    EXPECT_DOUBLE_EQ(s.running[0].progress, 0.625);
    EXPECT_DOUBLE_EQ(s.running[1].progress, 0.5);

    s = pb.state(list, base, 6);  // cue 2 complete, cue 1 not
    EXPECT_FLOAT_EQ(s.values[0].pan_deg, 60.0f);
    EXPECT_EQ(s.values[0].dimmer, 0.5f);
    ASSERT_EQ(s.running.size(), 1u);
    EXPECT_EQ(s.running[0].cue, 0u);

    s = pb.state(list, base, 7);
    EXPECT_FLOAT_EQ(s.values[0].pan_deg, 70.0f);
    EXPECT_EQ(s.values[0].dimmer, 0.5f);

    s = pb.state(list, base, 8);
    EXPECT_EQ(s.values[0].pan_deg, 80.0f);
    EXPECT_EQ(s.values[0].dimmer, 0.5f);
    EXPECT_EQ(s.params[0], params({kDim, kPan}));
    EXPECT_TRUE(s.running.empty());
}

TEST(Playback, MovesInBlackOnceTheIntensityFadeIsComplete) {
    const std::vector<FixtureState> base(3);
    const CueList list = dark_in_two(true);
    Playback pb;
    pb.go(0);
    pb.go(10);  // cue 2: intensity 1 s delay + 2 s fade, then position in 4 s from t = 13

    PlaybackState s = pb.state(list, base, 12);
    EXPECT_FLOAT_EQ(s.values[0].dimmer, 0.5f);
    EXPECT_EQ(s.values[0].pan_deg, 10.0f);
    s = pb.state(list, base, 13);
    EXPECT_EQ(s.values[0].dimmer, 0.0f);
    EXPECT_EQ(s.values[0].pan_deg, 10.0f);
    s = pb.state(list, base, 15);
    EXPECT_EQ(s.values[0].dimmer, 0.0f);
    EXPECT_FLOAT_EQ(s.values[0].pan_deg, 50.0f);
    EXPECT_FLOAT_EQ(s.values[0].zoom_deg, 20.0f);  // beam too, in cue 2's beam fade (4 s)
    s = pb.state(list, base, 16);
    ASSERT_EQ(s.running.size(), 1u);
    EXPECT_EQ(s.running[0].cue, 1u);
    EXPECT_DOUBLE_EQ(s.running[0].progress, 6.0 / 7.0);  // the move is part of cue 2
    s = pb.state(list, base, 17);
    EXPECT_EQ(s.values[0].dimmer, 0.0f);
    EXPECT_EQ(s.values[0].pan_deg, 90.0f);
    EXPECT_EQ(s.values[1].pan_deg, 0.0f);
    EXPECT_TRUE(s.running.empty());

    pb.go(20);  // cue 3 only brings the intensity up: the head is already there
    s = pb.state(list, base, 20);
    EXPECT_EQ(s.values[0].dimmer, 1.0f);
    EXPECT_EQ(s.values[0].pan_deg, 90.0f);
    EXPECT_EQ(s.values[0].shutter, ShutterMode::strobe);
    EXPECT_EQ(s.values[1].pan_deg, 45.0f);

    Playback off;  // without move-in-black the head stays where cue 1 put it
    off.go(0);
    off.go(10);
    EXPECT_EQ(off.state(dark_in_two(false), base, 17).values[0].pan_deg, 10.0f);
}

TEST(Playback, IsAPureFunctionOfItsInputs) {
    const std::vector<FixtureState> base(3);
    const CueList list = dark_in_two(true);
    Playback pb;
    pb.go(0);
    pb.go(10);
    for (double t : {0.0, 10.0, 12.5, 15.0, 30.0}) expect_same(pb.state(list, base, t), pb.state(list, base, t));

    Playback later = pb;  // events after t change nothing at t
    later.go(16);
    later.back(17);
    later.release(18);
    for (double t : {0.0, 10.0, 12.5, 15.0, 15.999}) expect_same(pb.state(list, base, t), later.state(list, base, t));
    EXPECT_EQ(later.state(list, base, 18).current, std::nullopt);
}

// Overlapping GOs and a BACK: while several fade, each steps from the one before; once all are
// complete the output is exactly the last cue's look.
TEST(Playback, OverlappingHistoriesEndOnTheLastLook) {
    const std::vector<FixtureState> base(2);
    CueList list;
    for (int k = 1; k <= 6; ++k) {
        const float x = static_cast<float>(k);
        list.cues.push_back(cue(std::to_string(k), {3.0, 0.0},
                                {rec(0, {{kPan, 10 * x}, {kDim, 0.125f * x}}), rec(1, {{Param::Tilt, 5 * x}})}));
    }
    Playback pb;
    double t = 0;
    for (int i = 0; i < 5; ++i) pb.go(t += 0.5);
    pb.back(t += 0.5);
    pb.go(t += 0.5);
    pb.go(t += 0.5);  // cue 6 at t = 4
    PlaybackState s = pb.state(list, base, 4.0 + 3.0);
    EXPECT_EQ(s.current, 5u);
    EXPECT_EQ(s.values[0].pan_deg, 60.0f);
    EXPECT_EQ(s.values[0].dimmer, 0.75f);
    EXPECT_EQ(s.values[1].tilt_deg, 30.0f);
    EXPECT_TRUE(s.running.empty());
    // At 5.5 the BACK to cue 4 (pan 40, 3 .. 4 s) is complete; cue 5 (3.5 s) is 2/3 of the way
    // from 40 to 50, and cue 6 (4 s) halfway from there to 60.
    s = pb.state(list, base, 5.5);
    EXPECT_NEAR(s.values[0].pan_deg, 0.5 * (40.0 + 20.0 / 3.0) + 30.0, 1e-4);
    ASSERT_EQ(s.running.size(), 2u);
    EXPECT_EQ(s.running[0].cue, 4u);
    EXPECT_EQ(s.running[1].cue, 5u);
}

// The semantics read literally: every transition from the first applied in turn at t, no
// shortcut. No follows (the logs below have none). Pan, Tilt, Dimmer, Color and Gobo1 only.
std::vector<FixtureState> reference(const CueList& list, std::span<const PlaybackEvent> events,
                                    std::span<const FixtureState> base, double t) {
    std::vector<FixtureState> out(base.begin(), base.end());
    std::optional<Look> prev;
    constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
    std::size_t current = kNone;  // not an optional: GCC 12 warns of it as maybe uninitialized
    for (const PlaybackEvent& e : events) {
        if (e.time_s > t) break;
        std::optional<std::size_t> to;
        bool back = false, jump = false;
        switch (e.action) {
            case PlaybackAction::go:
                if (current == kNone ? !list.cues.empty() : current + 1 < list.cues.size())
                    to = current == kNone ? 0 : current + 1;
                break;
            case PlaybackAction::back:
                if (current != kNone && current > 0) to = current - 1, back = true;
                break;
            case PlaybackAction::go_to: to = list.find(e.cue); break;
            case PlaybackAction::jump_to: to = list.find(e.cue), jump = true; break;
            case PlaybackAction::release:
                out.assign(base.begin(), base.end());
                prev.reset();
                current = kNone;
                continue;
        }
        if (!to) continue;
        current = *to;
        const Cue& cue = list.cues[*to];
        Look look = cue_look(list, *to, base);
        for (std::size_t f = 0; f < base.size(); ++f) {
            for (Param p : {kPan, Param::Tilt, kDim, Param::Color, Param::Gobo1}) {
                const auto i = static_cast<std::size_t>(p);
                const bool before = prev && prev->params[f].test(i);
                if (!look.params[f].test(i)) {
                    if (before) copy_param(p, base[f], out[f]);
                    continue;
                }
                if (before && same_param(p, look.values[f], prev->values[f])) continue;
                Timing timing = cue.timing_of(param_group(p));
                if (jump) timing = {0.0, 0.0};
                else if (back) timing = {list.back_fade_s, 0.0};
                else if (look.moved_in_black[f].test(i))
                    timing = {timing.fade_s, cue.timing_of(ParamGroup::intensity).end_s()};
                const double begin = e.time_s + timing.delay_s;
                if (t < begin) continue;
                const float k =
                    timing.fade_s <= 0 ? 1.0f : static_cast<float>(std::min(1.0, (t - begin) / timing.fade_s));
                const FixtureState& v = look.values[f];
                FixtureState& o = out[f];
                switch (p) {
                    case Param::Pan: o.pan_deg += (v.pan_deg - o.pan_deg) * k; break;
                    case Param::Tilt: o.tilt_deg += (v.tilt_deg - o.tilt_deg) * k; break;
                    case Param::Dimmer: o.dimmer += (v.dimmer - o.dimmer) * k; break;
                    case Param::Color:
                        o.color += (v.color - o.color) * k;
                        o.color_slot = v.color_slot;
                        break;
                    default: o.gobos[0].slot = v.gobos[0].slot; break;
                }
            }
        }
        prev = std::move(look);
    }
    return out;
}

// A small deterministic generator, so that the logs are the same with every standard library.
struct Lcg {
    std::uint32_t state = 12345;
    std::uint32_t next() { return state = state * 1664525u + 1013904223u; }
    int below(int n) { return static_cast<int>((next() >> 8) % static_cast<std::uint32_t>(n)); }
    double uniform(double lo, double hi) { return lo + (hi - lo) * (next() >> 8) / double(1u << 24); }
};

CueList random_list(Lcg& rng, CueMode mode, bool move_in_black) {
    CueList list;
    list.mode = mode;
    list.move_in_black = move_in_black;
    list.back_fade_s = 1.5;
    for (int k = 1; k <= 6; ++k) {
        Cue c = cue(std::to_string(k), {rng.uniform(0, 4), rng.below(2) ? rng.uniform(0, 2) : 0.0}, {});
        auto& groups = c.group_timing;
        if (rng.below(2)) groups[static_cast<std::size_t>(ParamGroup::position)] = Timing{rng.uniform(0, 6), 0.5};
        if (rng.below(2)) groups[static_cast<std::size_t>(ParamGroup::intensity)] = Timing{rng.uniform(0, 3), 0};
        for (std::size_t f = 0; f < 4; ++f) {
            if (rng.below(4) == 0) continue;
            CueFixture cf;
            cf.fixture = f;
            for (Param p : {kPan, Param::Tilt, kDim, Param::Color, Param::Gobo1})
                if (rng.below(2)) cf.params |= param_bit(p);
            cf.values.pan_deg = static_cast<float>(rng.below(360));
            cf.values.tilt_deg = static_cast<float>(rng.below(180));
            cf.values.dimmer = rng.below(3) == 0 ? 0.0f : static_cast<float>(rng.uniform(0, 1));
            cf.values.color = {static_cast<float>(rng.uniform(0, 1)), 1.0f, static_cast<float>(rng.uniform(0, 1))};
            cf.values.color_slot = rng.below(4);
            cf.values.gobos[0].slot = rng.below(5);
            if (cf.params.any()) c.fixtures.push_back(cf);
        }
        list.cues.push_back(std::move(c));
    }
    return list;
}

// Starting from the latest settled transition changes nothing: the output everywhere on a fine
// grid of times matches the literal reading, for overlapping GOs, BACKs, GOTOs and RELEASEs.
TEST(Playback, AgreesWithEveryTransitionSteppedFromTheFirst) {
    Lcg rng;
    std::vector<FixtureState> base(4);
    base[2].pan_deg = 33;
    base[3].dimmer = 0.5f;
    for (const auto& [mode, mib] : {std::pair{CueMode::tracking, false}, std::pair{CueMode::tracking, true},
                                    std::pair{CueMode::cue_only, false}, std::pair{CueMode::cue_only, true}}) {
        const CueList list = random_list(rng, mode, mib);
        std::vector<PlaybackEvent> events;
        double at = 0;
        for (int i = 0; i < 40; ++i) {
            at += rng.uniform(0.2, 3.0);
            const int a = rng.below(20);
            if (a < 10) events.push_back({at, PlaybackAction::go, {}});
            else if (a < 13) events.push_back({at, PlaybackAction::back, {}});
            else if (a < 18) events.push_back({at, PlaybackAction::go_to, CueNumber::whole(1 + rng.below(7))});
            else if (a < 19) events.push_back({at, PlaybackAction::jump_to, CueNumber::whole(1 + rng.below(7))});
            else events.push_back({at, PlaybackAction::release, {}});
        }
        for (double t = 0; t < at + 10; t += 0.25) {
            const PlaybackState s = evaluate_playback(list, events, base, t);
            const std::vector<FixtureState> r = reference(list, events, base, t);
            for (std::size_t f = 0; f < base.size(); ++f) {
                SCOPED_TRACE(testing::Message() << "t = " << t << ", fixture " << f << ", mib " << mib);
                EXPECT_NEAR(s.values[f].pan_deg, r[f].pan_deg, 1e-3);
                EXPECT_NEAR(s.values[f].tilt_deg, r[f].tilt_deg, 1e-3);
                EXPECT_NEAR(s.values[f].dimmer, r[f].dimmer, 1e-5);
                EXPECT_NEAR(s.values[f].color.x, r[f].color.x, 1e-5);
                EXPECT_NEAR(s.values[f].color.z, r[f].color.z, 1e-5);
                EXPECT_EQ(s.values[f].color_slot, r[f].color_slot);
                EXPECT_EQ(s.values[f].gobos[0].slot, r[f].gobos[0].slot);
            }
        }
    }
}

}  // namespace
}  // namespace previs
