// The command line carried out on a show session built here: selections in the order typed,
// values, fans with literal degrees, aim along a line giving aim_at's pan and tilt at literal
// points, cue verbs changing playback, each change one undo step, and a refused line changing
// nothing.
#include <gtest/gtest.h>

#include <chrono>

#include "previs/core/aim.hpp"
#include "previs/core/command_run.hpp"
#include "rig_builders.hpp"

namespace previs {
namespace {

using namespace std::chrono_literals;

const Stage::Time kT0 = Stage::Time{} + 1000s;

// Four spots, 101-104, hung 2 m apart along X at 6 m, with a colour wheel (open, Red, Blue) and a
// gobo wheel (open, Star); and a PAR, 201, that neither pans nor tilts and has a fixed beam.
Show four_spots_and_a_par() {
    Show show;
    FixtureType spot = test::make_type("Spot", {{"Basic", 16}});
    const auto slot = [](std::string name, std::string gobo, glm::vec3 color) {
        WheelSlot s;
        s.name = std::move(name);
        s.gobo = std::move(gobo);
        s.color = color;
        return s;
    };
    spot.color_wheel =
        Wheel{"Colour", {slot("Open", "", {1, 1, 1}), slot("Red", "", {1, 0, 0}), slot("Blue", "", {0, 0, 1})}};
    spot.gobo_wheels = {Wheel{"Gobo", {slot("Open", "", {1, 1, 1}), slot("Star", "star", {1, 1, 1})}}};
    FixtureType par = test::make_type("PAR", {{"4ch", 4}});
    par.pan_range_deg = par.tilt_range_deg = 0.0f;
    par.zoom_min_deg = par.zoom_max_deg = 25.0f;
    show.rig.types = {spot, par};
    for (int k = 0; k < 4; ++k) {
        Fixture f = test::fixture(101 + k, "Spot " + std::to_string(k + 1), "Basic", 1, 1 + 16 * k);
        f.position = {-3.0f + 2.0f * float(k), 0.0f, 6.0f};
        show.rig.fixtures.push_back(f);
    }
    Fixture p = test::fixture(201, "PAR", "4ch", 1, 101, 1);
    p.position = {0.0f, -2.0f, 5.0f};
    show.rig.fixtures.push_back(p);
    show.fixture_states.resize(show.rig.fixtures.size());
    return show;
}

// One command line after another on one session, at the show clock t.
struct Programmer {
    ShowSession session{four_spots_and_a_par(), CueList{}, {}, kT0};
    std::vector<CellRef> selection;
    double t = 0.0;
    Stage::Time now = kT0;

    Result<std::string> run(std::string_view text) {
        const auto line = parse_command(text);
        if (!line) return std::unexpected(line.error());
        const Frame frame = session.frame({.time_s = t, .now = now});
        CommandContext context{
            .session = session, .selection = selection, .output = frame.playback, .t = t, .now = now};
        return run_command(*line, context);
    }
    std::string ok(std::string_view text) {
        const auto done = run(text);
        EXPECT_TRUE(done) << text << ": " << done.error().message;
        return done ? *done : std::string();
    }
    std::string refused(std::string_view text) {
        const auto done = run(text);
        EXPECT_FALSE(done) << text << ": " << *done;
        return done ? std::string() : done.error().message;
    }
    const FixtureState programmer(std::size_t i) const { return session.stage().resolve(i, now); }
    ParamSet held(std::size_t i) const { return session.stage().held(Source::programmer, i); }
};

std::vector<CellRef> whole(std::initializer_list<std::size_t> fixtures) {
    std::vector<CellRef> out;
    for (const std::size_t i : fixtures) out.push_back({i, std::nullopt});
    return out;
}

TEST(CommandRun, TheSelectionKeepsTheOrderItWasTypedIn) {
    Programmer p;
    EXPECT_EQ(p.ok("104 thru 101"), "selected 4 fixtures");
    EXPECT_EQ(p.selection, whole({3, 2, 1, 0}));
    EXPECT_EQ(p.ok("101 + 103 - 201 + 102"), "selected 3 fixtures");  // 201 was never in it
    EXPECT_EQ(p.selection, whole({0, 2, 1}));
    EXPECT_EQ(p.ok("101 thru 104 - 102"), "selected 3 fixtures");
    EXPECT_EQ(p.selection, whole({0, 2, 3}));
    EXPECT_EQ(p.ok("+ 201 + 101"), "selected 4 fixtures");  // 101 keeps its place
    EXPECT_EQ(p.selection, whole({0, 2, 3, 4}));
    EXPECT_EQ(p.ok("- 103"), "selected 3 fixtures");
    EXPECT_EQ(p.selection, whole({0, 3, 4}));
    EXPECT_EQ(p.ok("select 102-103, 101"), "selected 3 fixtures");
    EXPECT_EQ(p.selection, whole({1, 2, 0}));
    EXPECT_EQ(p.ok("201"), "selected 1 fixture");
}

TEST(CommandRun, ARefusedSelectionChangesNothing) {
    Programmer p;
    p.ok("101 thru 102");
    EXPECT_EQ(p.refused("101 thru 106"), "select: no fixtures 105-106 in the rig");
    EXPECT_EQ(p.refused("group 2"), "select: no group 2");
    EXPECT_EQ(p.refused("301.2"), "select: no fixture 301 in the rig");
    EXPECT_EQ(p.refused("101.2"), "select: fixture 101 has no cells");
    // A line whose command is refused keeps the selection it had, and the programmer.
    EXPECT_EQ(p.refused("103 thru 104 pan 300"), "pan: 300 is out of range [-270, 270] for fixture 103");
    EXPECT_EQ(p.selection, whole({0, 1}));
    for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(p.held(i), ParamSet{}) << i;
}

TEST(CommandRun, ValuesGoIntoTheProgrammer) {
    Programmer p;
    EXPECT_EQ(p.ok("101 thru 102 at 50 pan 30 tilt -20 colour red gobo star zoom 20"),
              "set Dimmer, Pan, Tilt, Color, Gobo1, Zoom on 2 fixtures");
    for (const std::size_t i : {0u, 1u}) {
        const FixtureState s = p.programmer(i);
        EXPECT_FLOAT_EQ(s.dimmer, 0.5f);
        EXPECT_FLOAT_EQ(s.pan_deg, 30.0f);
        EXPECT_FLOAT_EQ(s.tilt_deg, -20.0f);
        EXPECT_EQ(s.color_slot, 1);
        EXPECT_EQ(s.color, glm::vec3(1, 0, 0));
        EXPECT_EQ(s.gobos[0].slot, 1);
        EXPECT_FLOAT_EQ(s.zoom_deg, 20.0f);
    }
    EXPECT_EQ(p.held(2), ParamSet{});
    EXPECT_EQ(p.ok("102 at full colour 0.5,0.25,1"), "set Dimmer, Color on 1 fixture");
    EXPECT_FLOAT_EQ(p.programmer(1).dimmer, 1.0f);
    EXPECT_EQ(p.programmer(1).color, glm::vec3(0.5f, 0.25f, 1.0f));
    EXPECT_EQ(p.programmer(1).color_slot, 0);
    EXPECT_EQ(p.ok("at out"), "set Dimmer on 1 fixture");
    EXPECT_FLOAT_EQ(p.programmer(1).dimmer, 0.0f);
    // The PAR has no pan: a mixed selection pans the spots; the PAR alone is refused.
    EXPECT_EQ(p.ok("104 + 201 pan -45"), "set Pan on 1 fixture");
    EXPECT_FLOAT_EQ(p.programmer(3).pan_deg, -45.0f);
    EXPECT_FALSE(p.held(4).test(std::size_t(Param::Pan)));
    EXPECT_EQ(p.refused("201 pan 10"), "pan: no selected fixture has pan");
    EXPECT_EQ(p.refused("201 gobo Star"), "gobo: no selected fixture has a slot \"Star\"");
    EXPECT_EQ(p.refused("101 colour green"), "colour: no selected fixture has a colour slot \"green\"");
    EXPECT_EQ(p.refused("101 zoom 40"), "zoom: 40 is out of range [8, 36] for fixture 101");
    EXPECT_EQ(p.ok("clear"), "cleared the programmer");
    for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(p.held(i), ParamSet{}) << i;
    p.selection.clear();
    EXPECT_EQ(p.refused("at 50"), "at: nothing is selected (select first, as in \"101 thru 104 at 50\")");
}

TEST(CommandRun, FansFollowTheSelectionsOrder) {
    Programmer p;
    EXPECT_EQ(p.ok("101 thru 104 fan pan -30 30"), "fanned Pan -30..30 over 4 members");
    const float linear[] = {-30.0f, -10.0f, 10.0f, 30.0f};
    for (std::size_t i = 0; i < 4; ++i) EXPECT_FLOAT_EQ(p.programmer(i).pan_deg, linear[i]) << i;
    p.ok("104 thru 101 fan pan -30 30");  // the other way round
    for (std::size_t i = 0; i < 4; ++i) EXPECT_FLOAT_EQ(p.programmer(i).pan_deg, linear[3 - i]) << i;
    p.ok("101 thru 104 fan tilt 0 60 centre");
    const float centre[] = {60.0f, 20.0f, 20.0f, 60.0f};
    for (std::size_t i = 0; i < 4; ++i) EXPECT_FLOAT_EQ(p.programmer(i).tilt_deg, centre[i]) << i;
    p.ok("fan dimmer 20 100 mirror");
    const float mirror[] = {0.2f, 1.0f, 1.0f, 0.2f};
    for (std::size_t i = 0; i < 4; ++i) EXPECT_FLOAT_EQ(p.programmer(i).dimmer, mirror[i]) << i;
    EXPECT_EQ(p.refused("fan pan -300 300"), "fan pan: -300 is out of range [-270, 270] for fixture 101");
}

TEST(CommandRun, AimPutsEachFixtureOnItsPoint) {
    Programmer p;
    const Show& show = p.session.show();
    EXPECT_EQ(p.ok("101 thru 104 aim line -3,0,0 3,0,0"), "aimed 4 fixtures along -3,0,0 3,0,0");
    const glm::vec3 line[] = {{-3, 0, 0}, {-1, 0, 0}, {1, 0, 0}, {3, 0, 0}};
    for (std::size_t i = 0; i < 4; ++i) {
        const auto expected = aim_at(show.rig.fixtures[i], show.rig.types[0], line[i], {0.0f, 0.0f});
        ASSERT_TRUE(expected);
        EXPECT_FLOAT_EQ(p.programmer(i).pan_deg, expected->pan_deg) << i;
        EXPECT_FLOAT_EQ(p.programmer(i).tilt_deg, expected->tilt_deg) << i;
    }
    // Each spot sits straight above its point: every one points straight down.
    for (std::size_t i = 0; i < 4; ++i) EXPECT_NEAR(p.programmer(i).tilt_deg, 0.0f, 1e-3f) << i;
    p.ok("aim at 0,2,1");
    for (std::size_t i = 0; i < 4; ++i) {
        const auto expected = aim_at(show.rig.fixtures[i], show.rig.types[0], {0, 2, 1}, {0.0f, 0.0f});
        EXPECT_FLOAT_EQ(p.programmer(i).pan_deg, expected->pan_deg) << i;
        EXPECT_FLOAT_EQ(p.programmer(i).tilt_deg, expected->tilt_deg) << i;
    }
    // Over a 4 x 2 m area: a 2 x 2 grid, each point at the centre of its cell, row by row.
    EXPECT_EQ(p.ok("aim area -2,-1,0 2,1,0"), "aimed 4 fixtures over -2,-1,0 2,1,0");
    const glm::vec3 area[] = {{-1, -0.5f, 0}, {1, -0.5f, 0}, {-1, 0.5f, 0}, {1, 0.5f, 0}};
    for (std::size_t i = 0; i < 4; ++i) {
        const auto expected = aim_at(show.rig.fixtures[i], show.rig.types[0], area[i], {p.programmer(i).pan_deg, 0.0f});
        EXPECT_NEAR(p.programmer(i).tilt_deg, expected->tilt_deg, 1e-3f) << i;
    }
    EXPECT_EQ(p.ok("+ 201 aim under"), "aimed 4 fixtures each at the floor under it");  // the PAR keeps its own
    for (std::size_t i = 0; i < 4; ++i) EXPECT_NEAR(p.programmer(i).tilt_deg, 0.0f, 1e-3f) << i;
    EXPECT_EQ(p.refused("201 aim at 0,0,0"), "aim: no selected fixture pans or tilts");
}

// A gobo's shake and spin, the shutter and the hazer's words as a cue file's values give them: a
// slot without shake does not shake, a rotation does not spin, a spin turns from 0.
TEST(CommandRun, WheelTurnsShakesAndTheShutter) {
    Programmer p;
    EXPECT_EQ(p.ok("101 thru 102 gobo 1 shake 2 gobo spin -4 strobe 12"),
              "set Gobo1, Gobo1Pos, Shutter1 on 2 fixtures");
    for (std::size_t i = 0; i < 2; ++i) {
        const FixtureState s = p.programmer(i);
        EXPECT_EQ(s.gobos[0].slot, 1);
        EXPECT_EQ(s.gobos[0].shake_hz, 2.0f);
        EXPECT_EQ(s.gobos[0].rotation_deg, 0.0f);
        EXPECT_EQ(s.gobos[0].spin_rpm, -4.0f);
        EXPECT_EQ(s.shutter, ShutterMode::strobe);
        EXPECT_EQ(s.strobe_hz, 12.0f);
    }
    p.ok("gobo Star gobo rotate 30 shutter closed");
    const FixtureState s = p.programmer(1);
    EXPECT_EQ(s.gobos[0].shake_hz, 0.0f);
    EXPECT_EQ(s.gobos[0].rotation_deg, 30.0f);
    EXPECT_EQ(s.gobos[0].spin_rpm, 0.0f);
    EXPECT_EQ(s.shutter, ShutterMode::closed);
    EXPECT_EQ(s.strobe_hz, 0.0f);
    EXPECT_EQ(p.refused("gobo2 1"), "gobo2: no selected fixture has a slot 1");
    EXPECT_EQ(p.refused("prism spin 3"), "prism rotation: no selected fixture has a prism wheel");
    EXPECT_EQ(p.refused("haze 50 fan 20"), "haze: no selected fixture is a hazer");
    EXPECT_EQ(p.programmer(1), s);  // a refused line changes nothing
}

// An effect around a position preset needs the preset: refused without it, started with it.
TEST(CommandRun, AnEffectAroundAPresetNeedsThePreset) {
    Programmer p;
    EXPECT_EQ(p.refused("101 thru 104 effect circle size 0.5 metres around preset 2"),
              "effect: no position preset 2 in the show");
    p.ok("101 thru 104 aim at 0,2,0");
    p.ok("store position 2");
    EXPECT_EQ(p.ok("effect circle size 0.5 metres around preset 2"), "started effect 1 on 4 members");
    ASSERT_EQ(p.session.programmer_effects().size(), 1u);
    EXPECT_EQ(p.session.programmer_effects()[0].effect.around_preset, 2);
}

TEST(CommandRun, CueVerbsDrivePlayback) {
    Programmer p;
    EXPECT_EQ(p.refused("record"), "record: the programmer is empty");
    p.ok("101 at full");
    EXPECT_EQ(p.ok("record"), "recorded cue 1 (fade 3)");
    EXPECT_EQ(p.held(0), ParamSet{});  // recording releases the programmer
    p.ok("102 at 50");
    EXPECT_EQ(p.ok("record cue 5 fade 2 follow 4 colour delay 1 label swing"),
              "recorded cue 5 (fade 2, follow 4, colour fade 2 delay 1, label \"swing\")");
    ASSERT_EQ(p.session.cues().list().cues.size(), 2u);
    const Cue& five = p.session.cues().list().cues[1];
    EXPECT_EQ(five.number, CueNumber::whole(5));
    EXPECT_EQ(five.timing, (Timing{2.0, 0.0}));
    EXPECT_EQ(five.follow_s, 4.0);
    EXPECT_EQ(five.group_timing[std::size_t(ParamGroup::color)], (Timing{2.0, 1.0}));
    EXPECT_FALSE(five.group_timing[std::size_t(ParamGroup::position)]);
    EXPECT_EQ(five.label, "swing");
    // A cue's times changed later: the group's time keeps its own fade; one undo step.
    EXPECT_EQ(p.ok("cue 5 fade 3 follow off stop effect 2"),
              "cue 5: fade 3, colour fade 2 delay 1, stop effect 2, label \"swing\"");
    EXPECT_FALSE(p.session.cues().list().cues[1].follow_s);
    EXPECT_EQ(p.session.cues().list().cues[1].stop_effects, std::vector{2});
    EXPECT_EQ(p.refused("cue 7 fade 1"), "cue: no cue 7");
    p.session.undo(p.now);
    EXPECT_EQ(p.session.cues().list().cues[1].follow_s, 4.0);
    p.t = 10.0;
    EXPECT_EQ(p.ok("goto 1"), "goto: cue 1");
    EXPECT_EQ(p.refused("goto 3"), "goto: no cue 3");
    p.t = 20.0;
    EXPECT_EQ(p.ok("go"), "go: cue 5");
    p.t = 30.0;
    EXPECT_EQ(p.ok("back"), "back: cue 1");
    p.ok("103 at 30");
    p.t = 40.0;
    EXPECT_EQ(p.ok("update"), "updated cue 1");
    EXPECT_EQ(p.session.cues().list().cues[0].fixtures.size(), 2u);
    EXPECT_EQ(p.ok("release"), "released playback");
    p.t = 50.0;
    const Frame frame = p.session.frame({.time_s = p.t, .now = p.now});
    EXPECT_FALSE(frame.playback.current);
    EXPECT_EQ(p.refused("update"), "update: no cue is current (go to one first)");
}

TEST(CommandRun, EachChangeIsOneUndoStep) {
    Programmer p;
    p.ok("101 thru 104 fan pan -30 30");
    p.ok("at 50");
    p.session.undo(p.now);  // the level goes, the fan stays
    EXPECT_FALSE(p.held(0).test(std::size_t(Param::Dimmer)));
    EXPECT_FLOAT_EQ(p.programmer(3).pan_deg, 30.0f);
    p.session.undo(p.now);
    EXPECT_EQ(p.held(3), ParamSet{});
}

TEST(CommandRun, TheWindowsVerbsGoToTheWindowWithTheLinesSelection) {
    Programmer p;
    const auto line = parse_command("103 thru 101 hang -3,-1.5,6.4 3,-1.5,6.4");
    ASSERT_TRUE(line);
    const Frame frame = p.session.frame({.time_s = 0.0, .now = p.now});
    CommandContext context{.session = p.session, .selection = p.selection, .output = frame.playback, .now = p.now};
    std::vector<CellRef> given;
    const auto done =
        run_command(*line, context, [&](const Command& c, std::span<const CellRef> selection) -> Result<std::string> {
            EXPECT_TRUE(std::holds_alternative<HangCommand>(c));
            given.assign(selection.begin(), selection.end());
            return std::string("hung");
        });
    ASSERT_TRUE(done);
    EXPECT_EQ(*done, "hung");
    EXPECT_EQ(given, whole({2, 1, 0}));
    EXPECT_EQ(p.selection, whole({2, 1, 0}));
    EXPECT_EQ(run_command(*parse_command("save"), context).error().message,
              "this command needs the window (patch, hang, save, undo, redo, import, export)");
}

}  // namespace
}  // namespace previs
