// The window's command line: what each line means, and the exact one line a bad one gets.
#include <gtest/gtest.h>

#include "previs/core/command_line.hpp"
#include "previs/core/fixture_numbers.hpp"
#include "previs/core/text.hpp"

namespace previs {
namespace {

// The command of a line that has one.
Command parsed(std::string_view line) {
    auto command = parse_command(line);
    EXPECT_TRUE(command) << line << ": " << command.error().message;
    EXPECT_TRUE(command && command->command) << line;
    return command && command->command ? *command->command : Command{};
}

// The selection of a line.
SelectionExpr selected(std::string_view line) {
    auto command = parse_command(line);
    EXPECT_TRUE(command) << line << ": " << command.error().message;
    EXPECT_TRUE(command && command->selection) << line;
    return command && command->selection ? *command->selection : SelectionExpr{};
}

std::string refusal(std::string_view line) {
    auto command = parse_command(line);
    EXPECT_FALSE(command) << line;
    return command ? std::string() : command.error().message;
}

SelectionStep add(int first, int last) { return {false, FixtureRange{first, last}}; }
SelectionStep remove(int first, int last) { return {true, FixtureRange{first, last}}; }

const std::string kVerbList =
    "(select, at, pan, tilt, colour, gobo, gobo2, zoom, focus, iris, frost, prism, shutter, strobe, haze, fan, aim, "
    "effect, store, record, cue, update, go, back, goto, release, clear, patch, hang, save, undo, redo, import, "
    "export)";

TEST(CommandLine, Patch) {
    EXPECT_EQ(parsed("patch led_par"), Command(PatchCommand{.type = "led_par"}));
    EXPECT_EQ(parsed("  patch   led_par 4  "), Command(PatchCommand{.type = "led_par", .count = 4}));
    EXPECT_EQ(parsed("patch profile 2 at 3.101 number 301"),
              Command(PatchCommand{.type = "profile", .count = 2, .universe = 3, .address = 101, .number = 301}));
    EXPECT_EQ(parsed("patch par number 7"), Command(PatchCommand{.type = "par", .number = 7}));
    // A type file relative to the show's folder.
    EXPECT_EQ(parsed("patch fixtures/Robe@Spot.gdtf 8"),
              Command(PatchCommand{.type = "fixtures/Robe@Spot.gdtf", .count = 8}));
    EXPECT_EQ(parsed("patch qlc/Generic-Spot.qxf"), Command(PatchCommand{.type = "qlc/Generic-Spot.qxf"}));
}

TEST(CommandLine, SelectionsAsConsolesTypeThem) {
    EXPECT_EQ(selected("101 thru 108"), (SelectionExpr{false, {add(101, 108)}}));
    EXPECT_EQ(selected("108 thru 101"), (SelectionExpr{false, {add(108, 101)}}));
    EXPECT_EQ(selected("101 + 103 - 105"), (SelectionExpr{false, {add(101, 101), add(103, 103), remove(105, 105)}}));
    EXPECT_EQ(selected("101 thru 108 - 104"), (SelectionExpr{false, {add(101, 108), remove(104, 104)}}));
    EXPECT_EQ(selected("301.2"), (SelectionExpr{false, {{false, CellRange{301, 2, 2}}}}));
    EXPECT_EQ(selected("301.1-8 + 302.4"),
              (SelectionExpr{false, {{false, CellRange{301, 1, 8}}, {false, CellRange{302, 4, 4}}}}));
    EXPECT_EQ(selected("group 2"), (SelectionExpr{false, {{false, GroupSelection{2}}}}));
    EXPECT_EQ(selected("group 2 - 104"), (SelectionExpr{false, {{false, GroupSelection{2}}, remove(104, 104)}}));
    // The older lists, with or without "select", with or without spaces.
    EXPECT_EQ(selected("select 101-104, 201 "), (SelectionExpr{false, {add(101, 104), add(201, 201)}}));
    EXPECT_EQ(selected("101-104,201"), (SelectionExpr{false, {add(101, 104), add(201, 201)}}));
    EXPECT_EQ(selected("101+103-105"), (SelectionExpr{false, {add(101, 101), add(103, 105)}}));
    // + or - at the start: from the current selection.
    EXPECT_EQ(selected("+ 105"), (SelectionExpr{true, {add(105, 105)}}));
    EXPECT_EQ(selected("-103"), (SelectionExpr{true, {remove(103, 103)}}));
    EXPECT_EQ(selected("- 103 + 110 thru 112"), (SelectionExpr{true, {remove(103, 103), add(110, 112)}}));
    EXPECT_EQ(parse_command("101 thru 104"), (CommandLine{SelectionExpr{false, {add(101, 104)}}, std::nullopt}));
}

TEST(CommandLine, ASelectionAndWhatToDoWithItOnOneLine) {
    EXPECT_EQ(parse_command("101 thru 104 at 50"),
              (CommandLine{SelectionExpr{false, {add(101, 104)}},
                           ValuesCommand{{{.param = Param::Dimmer, .number = 0.5f}}}}));
    EXPECT_EQ(parse_command("101 thru 104 fan pan -30 30"),
              (CommandLine{SelectionExpr{false, {add(101, 104)}}, FanCommand{Param::Pan, -30.0f, 30.0f}}));
    EXPECT_EQ(parse_command("+ 105 tilt -20"),
              (CommandLine{SelectionExpr{true, {add(105, 105)}},
                           ValuesCommand{{{.param = Param::Tilt, .number = -20.0f}}}}));
    EXPECT_EQ(parse_command("group 1 effect circle size 20 rate 0.5 spread 360"),
              (CommandLine{SelectionExpr{false, {{false, GroupSelection{1}}}},
                           EffectCommand{{"circle", "size", "20", "rate", "0.5", "spread", "360"}}}));
    EXPECT_EQ(parse_command("101 thru 104 hang -3,-1.5,6.4 3,-1.5,6.4"),
              (CommandLine{SelectionExpr{false, {add(101, 104)}},
                           HangCommand{{-3.0f, -1.5f, 6.4f}, {3.0f, -1.5f, 6.4f}}}));
}

TEST(CommandLine, Values) {
    EXPECT_EQ(parsed("at 50"), Command(ValuesCommand{{{.param = Param::Dimmer, .number = 0.5f}}}));
    EXPECT_EQ(parsed("at full"), Command(ValuesCommand{{{.param = Param::Dimmer, .number = 1.0f}}}));
    EXPECT_EQ(parsed("at out"), Command(ValuesCommand{{{.param = Param::Dimmer, .number = 0.0f}}}));
    EXPECT_EQ(parsed("pan 30 tilt -20"), Command(ValuesCommand{{{.param = Param::Pan, .number = 30.0f},
                                                                {.param = Param::Tilt, .number = -20.0f}}}));
    EXPECT_EQ(parsed("colour red"), Command(ValuesCommand{{{.param = Param::Color, .slot_name = "red"}}}));
    EXPECT_EQ(parsed("color 3"), Command(ValuesCommand{{{.param = Param::Color, .slot = 3}}}));
    EXPECT_EQ(parsed("colour 1,0.5,0"),
              Command(ValuesCommand{{{.param = Param::Color, .rgb = glm::vec3(1.0f, 0.5f, 0.0f)}}}));
    EXPECT_EQ(parsed("gobo 3"), Command(ValuesCommand{{{.param = Param::Gobo1, .slot = 3}}}));
    EXPECT_EQ(parsed("gobo Star"), Command(ValuesCommand{{{.param = Param::Gobo1, .slot_name = "Star"}}}));
    EXPECT_EQ(parsed("zoom 20 focus 0.5 iris 0.8 frost 0.2 prism 1"),
              Command(ValuesCommand{{{.param = Param::Zoom, .number = 20.0f},
                                     {.param = Param::Focus1, .number = 0.5f},
                                     {.param = Param::Iris, .number = 0.8f},
                                     {.param = Param::Frost1, .number = 0.2f},
                                     {.param = Param::Prism1, .slot = 1}}}));
    EXPECT_EQ(parsed("gobo 3 shake 2.5 gobo2 Dots"),
              Command(ValuesCommand{
                  {{.param = Param::Gobo1, .slot = 3, .rate = 2.5f}, {.param = Param::Gobo2, .slot_name = "Dots"}}}));
    EXPECT_EQ(parsed("gobo rotate 30 gobo2 spin -4 prism spin 12"),
              Command(ValuesCommand{{{.param = Param::Gobo1Pos, .number = 30.0f},
                                     {.param = Param::Gobo2Pos, .rate = -4.0f},
                                     {.param = Param::Prism1Pos, .rate = 12.0f}}}));
    EXPECT_EQ(parsed("prism 1 prism rotate 30"),
              Command(
                  ValuesCommand{{{.param = Param::Prism1, .slot = 1}, {.param = Param::Prism1Pos, .number = 30.0f}}}));
    EXPECT_EQ(parsed("shutter closed"),
              Command(ValuesCommand{{{.param = Param::Shutter1, .mode = ShutterMode::closed}}}));
    EXPECT_EQ(parsed("strobe 12"),
              Command(ValuesCommand{{{.param = Param::Shutter1, .rate = 12.0f, .mode = ShutterMode::strobe}}}));
    EXPECT_EQ(parsed("haze 60 fan 50"), Command(ValuesCommand{{{.param = Param::Haze1, .number = 0.6f},
                                                               {.param = Param::Fan1, .number = 0.5f}}}));
    EXPECT_EQ(parsed("at 75 colour blue gobo 0"), Command(ValuesCommand{{{.param = Param::Dimmer, .number = 0.75f},
                                                                         {.param = Param::Color, .slot_name = "blue"},
                                                                         {.param = Param::Gobo1, .slot = 0}}}));
}

TEST(CommandLine, FansAndAim) {
    EXPECT_EQ(parsed("fan pan -30 30"), Command(FanCommand{Param::Pan, -30.0f, 30.0f, FanShape::linear}));
    EXPECT_EQ(parsed("fan pan -30 30 centre"), Command(FanCommand{Param::Pan, -30.0f, 30.0f, FanShape::centre}));
    EXPECT_EQ(parsed("fan tilt 10 40 mirror"), Command(FanCommand{Param::Tilt, 10.0f, 40.0f, FanShape::mirror}));
    EXPECT_EQ(parsed("fan dimmer 0 100"), Command(FanCommand{Param::Dimmer, 0.0f, 1.0f, FanShape::linear}));
    EXPECT_EQ(parsed("aim at 0,2,1"), Command(AimCommand{AimShape::point, {0.0f, 2.0f, 1.0f}}));
    EXPECT_EQ(parsed("aim line -3,0,0 3,0,0"), Command(AimCommand{AimShape::line, {-3.0f, 0, 0}, {3.0f, 0, 0}}));
    EXPECT_EQ(parsed("aim area -2,-1,0 2,1,0"),
              Command(AimCommand{AimShape::area, {-2.0f, -1.0f, 0}, {2.0f, 1.0f, 0}}));
    EXPECT_EQ(parsed("aim under"), Command(AimCommand{AimShape::under}));
}

TEST(CommandLine, PresetsGroupsAndEffects) {
    EXPECT_EQ(parsed("at position 3"), Command(PresetCommand{"position", 3}));
    EXPECT_EQ(parsed("at focus 12"), Command(PresetCommand{"focus", 12}));
    EXPECT_EQ(parsed("store colour 2"), Command(StorePresetCommand{"colour", 2}));
    EXPECT_EQ(parsed("store group 2"), Command(StoreGroupCommand{2}));
    EXPECT_EQ(parsed("effect circle size 20"), Command(EffectCommand{{"circle", "size", "20"}}));
}

TEST(CommandLine, Cues) {
    EXPECT_EQ(parsed("record"), Command(RecordCommand{}));
    EXPECT_EQ(parsed("record cue 5"), Command(RecordCommand{CueNumber::whole(5)}));
    EXPECT_EQ(parsed("record 5.5"), Command(RecordCommand{CueNumber{5500}}));
    // Times and a label: a group's fade and delay after its word, the label the rest of the line.
    CueEdit edit{.fade_s = 4.0, .delay_s = 0.5, .follow_s = std::optional(3.0)};
    edit.group_fade_s[std::size_t(ParamGroup::position)] = 3.0;
    edit.group_fade_s[std::size_t(ParamGroup::color)] = 4.0;
    edit.group_delay_s[std::size_t(ParamGroup::color)] = 1.0;
    edit.label = "gobo breakup: on the cyc";
    EXPECT_EQ(parsed("record cue 2 fade 4 delay 0.5 follow 3 position fade 3 colour fade 4 delay 1 label gobo breakup: "
                     "on the cyc  "),
              Command(RecordCommand{CueNumber::whole(2), edit}));
    EXPECT_EQ(parsed("record fade 0"), Command(RecordCommand{{}, CueEdit{.fade_s = 0.0}}));
    CueEdit later{.follow_s = std::optional<double>()};
    later.group_delay_s[std::size_t(ParamGroup::intensity)] = 0.5;
    EXPECT_EQ(parsed("cue 5.5 follow off intensity delay 0.5"), Command(CueCommand{CueNumber{5500}, later}));
    EXPECT_EQ(parsed("cue 3 label fade"), Command(CueCommand{CueNumber::whole(3), CueEdit{.label = "fade"}}));
    EXPECT_EQ(parsed("cue 6 stop effect 1,12"),
              Command(CueCommand{CueNumber::whole(6), CueEdit{.stop_effects = std::vector{1, 12}}}));
    EXPECT_EQ(parsed("update"), Command(UpdateCommand{}));
    EXPECT_EQ(parsed("go"), Command(GoCommand{}));
    EXPECT_EQ(parsed("back"), Command(BackCommand{}));
    EXPECT_EQ(parsed("goto 3"), Command(GotoCommand{CueNumber::whole(3)}));
    EXPECT_EQ(parsed("goto cue 3"), Command(GotoCommand{CueNumber::whole(3)}));
    EXPECT_EQ(parsed("release"), Command(ReleaseCommand{}));
    EXPECT_EQ(parsed("clear"), Command(ClearCommand{}));
}

TEST(CommandLine, HangBetweenTwoPoints) {
    EXPECT_EQ(parsed("hang -3,-1.5,6.4 3,-1.5,6.4"), Command(HangCommand{{-3.0f, -1.5f, 6.4f}, {3.0f, -1.5f, 6.4f}}));
}

TEST(CommandLine, SaveUndoRedo) {
    EXPECT_EQ(parsed("save"), Command(SaveCommand{}));
    EXPECT_EQ(parsed("undo"), Command(UndoCommand{}));
    EXPECT_EQ(parsed("redo"), Command(RedoCommand{}));
}

// "save camera NAME": the rest of the line is the name, spaces and all; without one, refused.
TEST(CommandLine, SaveCameraTakesTheRestOfTheLineAsItsName) {
    EXPECT_EQ(parsed("save camera balcony"), Command(SaveCommand{"balcony"}));
    EXPECT_EQ(parsed("save  camera  stage left wing "), Command(SaveCommand{"stage left wing"}));
    EXPECT_EQ(refusal("save camera"), "save camera: expected a camera name, as in \"save camera balcony\"");
    EXPECT_EQ(refusal("save camera   "), "save camera: expected a camera name, as in \"save camera balcony\"");
    EXPECT_EQ(refusal("save camera " + std::string(256, 'c')),
              "save camera: name: 256 bytes \"" + std::string(77, 'c') + "...\": at most 255");
    EXPECT_EQ(refusal("101 save camera x"), "\"save\" takes no selection (a line of its own)");
}

// A word in double quotes may hold spaces: a type file's path, a label.
TEST(CommandLine, QuotedWordsHoldSpaces) {
    EXPECT_EQ(parsed("patch \"My Types/Spot 575.gdtf\" 4"),
              Command(PatchCommand{.type = "My Types/Spot 575.gdtf", .count = 4}));
    EXPECT_EQ(parsed("import \"old scene.mvr\""), Command(ImportCommand{"old scene.mvr"}));
    EXPECT_EQ(parsed("cue 3 label \"a  b\""), Command(CueCommand{CueNumber::whole(3), CueEdit{.label = "a  b"}}));
    EXPECT_EQ(refusal("patch \"My Types/Spot.gdtf 4"), "command line: the quote at byte 7 is not closed");
}

TEST(CommandLine, ImportAndExportTakeTheRestOfTheLine) {
    EXPECT_EQ(parsed("import  plots/Light Plot.mvr "), Command(ImportCommand{"plots/Light Plot.mvr"}));
    EXPECT_EQ(parsed("export out.mvr"), Command(ExportCommand{"out.mvr"}));
}

TEST(CommandLine, Refusals) {
    EXPECT_EQ(refusal(""), "expected a command or a selection " + kVerbList);
    EXPECT_EQ(refusal("jump 3"), "unknown command \"jump\" " + kVerbList);
    EXPECT_EQ(refusal("import"), "import: expected an MVR file");
    EXPECT_EQ(refusal("export  "), "export: expected an MVR file");
    EXPECT_EQ(refusal("patch"), "patch: expected a fixture type");
    EXPECT_EQ(refusal("patch par 0"), "patch: expected a fixture count 1..1000, got \"0\"");
    EXPECT_EQ(refusal("patch par 1001"), "patch: expected a fixture count 1..1000, got \"1001\"");
    EXPECT_EQ(refusal("patch par 2x"), "patch: expected a fixture count 1..1000, got \"2x\"");
    EXPECT_EQ(refusal("patch par at 3"),
              "patch: expected UNIVERSE.ADDRESS (1..63999 . 1..512) after \"at\", got \"3\"");
    EXPECT_EQ(refusal("patch par at 1.513"),
              "patch: expected UNIVERSE.ADDRESS (1..63999 . 1..512) after \"at\", got \"1.513\"");
    EXPECT_EQ(refusal("patch par at"), "patch: expected a value after \"at\"");
    EXPECT_EQ(refusal("patch par number 0"), "patch: expected a fixture number 1..999999 after \"number\", got \"0\"");
    EXPECT_EQ(refusal("patch par 2 3"), "patch: unexpected \"3\"");
    EXPECT_EQ(refusal("select"),
              "select: expected a selection such as \"101 thru 108\" or \"101-104, 201\", got the end of the line");
    EXPECT_EQ(refusal("hang 0,0,6"), "hang: expected two points X,Y,Z X,Y,Z (metres), the truss's ends");
    EXPECT_EQ(refusal("hang 0,0 1,1,1"), "hang: expected a point X,Y,Z within 1000 m, got \"0,0\"");
    EXPECT_EQ(refusal("hang 0,0,6 1e9,0,6"), "hang: expected a point X,Y,Z within 1000 m, got \"1e9,0,6\"");
    EXPECT_EQ(refusal("hang 0,0,6 nan,0,6"), "hang: expected a point X,Y,Z within 1000 m, got \"nan,0,6\"");
    EXPECT_EQ(refusal("hang 0,0,6 1,1,1,"), "hang: expected a point X,Y,Z within 1000 m, got \"1,1,1,\"");
    EXPECT_EQ(refusal("save now"), "save: unexpected \"now\"");
}

// Each refusal names the word it could not take.
TEST(CommandLine, RefusalsOfTheProgrammersWords) {
    EXPECT_EQ(refusal("101 thru at 50"), "select: expected a fixture number after \"thru\", got \"at\"");
    EXPECT_EQ(refusal("101 thru"), "select: expected a fixture number after \"thru\", got the end of the line");
    EXPECT_EQ(refusal("101 +"), "select: expected a fixture number after \"+\", got the end of the line");
    EXPECT_EQ(refusal("101 - at 50"), "select: expected a fixture number after \"-\", got \"at\"");
    EXPECT_EQ(refusal("+"), "select: expected a fixture number after \"+\", got the end of the line");
    EXPECT_EQ(refusal("101-104 thru 108"),
              "select: \"thru\" must follow one fixture number, as in \"101 thru 108\", not \"101-104\"");
    EXPECT_EQ(refusal("group x"), "select: expected a group number after \"group\", got \"x\"");
    EXPECT_EQ(refusal("101.x at 50"), "select: expected a fixture number such as 101, 101-104 or 301.2, got \"101.x\"");
    EXPECT_EQ(refusal("1 thru 20000"), "select: \"1\" thru \"20000\" spans more than 10000 fixtures");
    EXPECT_EQ(refusal("select 101 at 50"), "select: unexpected \"at\"");
    EXPECT_EQ(refusal("101 go"), "\"go\" takes no selection (a line of its own)");
    EXPECT_EQ(refusal("101 thru 104 jump"), "unknown command \"jump\" " + kVerbList);
    EXPECT_EQ(refusal("at"),
              "at: expected a level 0..100, full or out, or a preset (intensity, position, colour, beam, focus) N, "
              "got the end of the line");
    EXPECT_EQ(refusal("at 150"),
              "at: expected a level 0..100, full or out, or a preset (intensity, position, colour, beam, focus) N, "
              "got \"150\"");
    EXPECT_EQ(refusal("pan thirty"), "pan: expected degrees, got \"thirty\"");
    EXPECT_EQ(refusal("pan 30 tilt"), "tilt: expected degrees, got the end of the line");
    EXPECT_EQ(refusal("pan 30 pan 40"), "\"pan\" given twice");
    EXPECT_EQ(refusal("pan 30 wobble 2"),
              "unexpected \"wobble\" (values: at, pan, tilt, colour, gobo, gobo2, prism, zoom, focus, iris, frost, "
              "shutter, strobe, haze)");
    EXPECT_EQ(refusal("zoom 0"), "zoom: expected a beam angle in degrees (0..180], got \"0\"");
    EXPECT_EQ(refusal("focus 2"), "focus: expected 0..1, got \"2\"");
    EXPECT_EQ(refusal("colour 1,2,0"),
              "colour: expected a slot name or number, or a filter R,G,B (0..1), got \"1,2,0\"");
    EXPECT_EQ(refusal("colour 1,0"), "colour: expected a slot name or number, or a filter R,G,B (0..1), got \"1,0\"");
    EXPECT_EQ(refusal("gobo"),
              "gobo: expected a slot name or number, rotate DEGREES or spin RPM, got the end of the line");
    EXPECT_EQ(refusal("gobo spin fast"), "gobo spin: expected rpm -1000..1000, got \"fast\"");
    EXPECT_EQ(refusal("prism rotate 800"), "prism rotate: expected degrees -720..720, got \"800\"");
    EXPECT_EQ(refusal("gobo2 3 shake"), "gobo2 shake: expected Hz 0..100, got the end of the line");
    EXPECT_EQ(refusal("prism 1 shake 2"),
              "unexpected \"shake\" (values: at, pan, tilt, colour, gobo, gobo2, prism, "
              "zoom, focus, iris, frost, shutter, strobe, haze)");
    EXPECT_EQ(refusal("shutter half"), "shutter: expected open or closed (strobe HZ for a strobe), got \"half\"");
    EXPECT_EQ(refusal("strobe 0"), "strobe: expected a rate in Hz (0..100], got \"0\"");
    EXPECT_EQ(refusal("shutter open strobe 4"), "\"strobe\" given twice");
    EXPECT_EQ(refusal("haze 60 fan"), "haze fan: expected a speed 0..100 %, got the end of the line");
    EXPECT_EQ(refusal("haze lots"), "haze: expected an output 0..100 %, full or out, got \"lots\"");
    EXPECT_EQ(refusal("fan wobble 1 2"),
              "fan: expected what to fan (pan, tilt, zoom, dimmer, focus, iris, frost), got \"wobble\"");
    EXPECT_EQ(refusal("fan pan -30"), "fan: expected two values FROM TO (pan degrees), got the end of the line");
    EXPECT_EQ(refusal("fan dimmer 0 200"), "fan: expected two values FROM TO (dimmer 0..100 %), got \"200\"");
    EXPECT_EQ(refusal("fan iris 0 x"), "fan: expected two values FROM TO (iris 0..1), got \"x\"");
    EXPECT_EQ(refusal("fan pan -30 30 wide"), "fan: expected a shape (centre, mirror), got \"wide\"");
    EXPECT_EQ(refusal("fan pan -30 30 centre now"), "fan: unexpected \"now\"");
    EXPECT_EQ(refusal("aim"),
              "aim: expected at X,Y,Z, line X,Y,Z X,Y,Z, area X,Y,Z X,Y,Z or under, got the end of the line");
    EXPECT_EQ(refusal("aim line 0,0,0"), "aim line: expected a point X,Y,Z within 1000 m, got the end of the line");
    EXPECT_EQ(refusal("aim at 0,2"), "aim at: expected a point X,Y,Z within 1000 m, got \"0,2\"");
    EXPECT_EQ(refusal("aim under 1,1,1"), "aim under: unexpected \"1,1,1\"");
    EXPECT_EQ(
        refusal("store"),
        "store: expected group N or a preset (intensity, position, colour, beam, focus) N, got the end of the line");
    EXPECT_EQ(refusal("store gobo 2"),
              "store: expected group N or a preset (intensity, position, colour, beam, focus) N, got \"gobo\"");
    EXPECT_EQ(refusal("store group 0"), "store: expected a group number 1..9999, got \"0\"");
    EXPECT_EQ(refusal("at position x"), "at: expected a preset number 1..9999, got \"x\"");
    EXPECT_EQ(refusal("at position 3 pan 20"), "at: unexpected \"pan\"");
    EXPECT_EQ(refusal("effect"), "effect: expected the effect's words, as in \"effect circle size 20 rate 0.5\"");
    EXPECT_EQ(refusal("record cue x"), "record: expected a cue number (1, 1.5, 12.25), got \"x\"");
    EXPECT_EQ(refusal("record cue"), "record: expected a cue number (1, 1.5, 12.25), got the end of the line");
    EXPECT_EQ(refusal("record 5 now"),
              "record: unexpected \"now\" (fade, delay, follow, position, colour, beam, intensity, stop, label)");
    EXPECT_EQ(refusal("record 5 stop 1"), "record: expected \"effect\" after \"stop\", got \"1\"");
    EXPECT_EQ(refusal("record 5 stop effect 1,1"),
              "record: expected effect numbers 1..9999 (stop effect 1,2), got \"1,1\"");
    EXPECT_EQ(refusal("record 5 stop effect 2,"),
              "record: expected effect numbers 1..9999 (stop effect 1,2), got \"2,\"");
    EXPECT_EQ(refusal("record 5 fade"), "record: expected seconds 0..86400 after \"fade\", got the end of the line");
    EXPECT_EQ(refusal("record 5 fade -1"), "record: expected seconds 0..86400 after \"fade\", got \"-1\"");
    EXPECT_EQ(refusal("record 5 fade 2 fade 3"), "record: \"fade\" given twice");
    EXPECT_EQ(refusal("record 5 colour fade 2 delay 1 delay 2"), "record: \"colour delay\" given twice");
    EXPECT_EQ(refusal("record 5 position 3"), "record: expected fade or delay after \"position\", got \"3\"");
    EXPECT_EQ(refusal("record 5 follow soon"),
              "record: expected seconds 0..86400 or off after \"follow\", got \"soon\"");
    EXPECT_EQ(refusal("record 5 label"), "record: expected a label after \"label\"");
    EXPECT_EQ(
        refusal("cue 5"),
        "cue: expected fade, delay, follow, position, colour, beam, intensity, stop or label after \"5\", got the "
        "end "
        "of the line");
    EXPECT_EQ(refusal("cue fade 3"), "cue: expected a cue number (1, 1.5, 12.25), got \"fade\"");
    EXPECT_EQ(refusal("101 cue 5 fade 3"), "\"cue\" takes no selection (a line of its own)");
    EXPECT_EQ(refusal("goto"), "goto: expected a cue number (1, 1.5, 12.25), got the end of the line");
    EXPECT_EQ(refusal("go 3"), "go: unexpected \"3\"");
    EXPECT_EQ(refusal("clear all"), "clear: unexpected \"all\"");
}

TEST(CommandLine, AKeywordGivenTwiceIsRefused) {
    EXPECT_EQ(refusal("patch led_par 1 at 1.1 at 2.1"), "patch: \"at\" given twice");
    EXPECT_EQ(refusal("patch led_par number 5 number 6"), "patch: \"number\" given twice");
    EXPECT_EQ(refusal("patch led_par at 1.1 number 5 at 1.1"), "patch: \"at\" given twice");
}

// A pasted line is bounded, and its refusal quotes an excerpt of it, not the whole.
TEST(CommandLine, LongLinesAndNamesAreRefusedWithAnExcerpt) {
    const std::string line = "patch " + std::string(100000, 'a') + " 1";
    EXPECT_EQ(refusal(line), "command line: 100008 bytes \"patch " + std::string(71, 'a') + "...\": at most 1024");
    EXPECT_EQ(refusal("patch " + std::string(256, 'b')),
              "patch: type: 256 bytes \"" + std::string(77, 'b') + "...\": at most 255");
    EXPECT_TRUE(parse_command("patch " + std::string(255, 'b')));
    std::string list = "select 1";
    for (int k = 0; k < 508; ++k) list += ",1";
    EXPECT_TRUE(parse_command(list));  // 1024 bytes in all
    EXPECT_FALSE(parse_command(list + ","));
    // Every quoted word is an excerpt: a long word gives a short message.
    EXPECT_LT(refusal(std::string(1000, 'j')).size(), 400u);  // with the list of verbs
    EXPECT_LT(refusal("patch par " + std::string(1000, '9')).size(), 200u);
    EXPECT_LT(refusal("hang " + std::string(1000, '9') + " 0,0,0").size(), 200u);
}

TEST(Text, ExcerptsCutAtACharacterBoundary) {
    EXPECT_EQ(excerpt("short", 10), "short");
    EXPECT_EQ(excerpt("abcdefghijk", 10), "abcdefg...");
    // "é" is two bytes: a cut inside it backs up to before it.
    EXPECT_EQ(excerpt("abcdef\xc3\xa9ghij", 10), "abcdef...");
    EXPECT_EQ(in_quotes(std::string(100, 'z')), "\"" + std::string(77, 'z') + "...\"");
    EXPECT_EQ(excerpt_words("--view: " + std::string(100, 'v') + " not in {lit, uv}", 10),
              "--view: vvvvvvv... not in {lit, uv}");
    EXPECT_EQ(excerpt_words("", 10), "");
    EXPECT_TRUE(check_name("name", std::string(255, 'n')));
    EXPECT_EQ(check_name("name", std::string(256, 'n')).error().message,
              "name: 256 bytes \"" + std::string(77, 'n') + "...\": at most 255");
}

Rig numbered_rig(std::initializer_list<int> numbers) {
    Rig rig;
    for (const int n : numbers) {
        Fixture f;
        f.number = n;
        rig.fixtures.push_back(f);
    }
    return rig;
}

TEST(SelectNumbered, TheFixturesNamedInRigOrder) {
    const Rig rig = numbered_rig({201, 101, 102, 103});
    EXPECT_EQ(*select_numbered(rig, "101-103, 201"), (std::vector<std::size_t>{0, 1, 2, 3}));
    EXPECT_EQ(*select_numbered(rig, " 102 "), (std::vector<std::size_t>{2}));
}

// As consoles answer an unknown channel: the selection is refused, naming what the rig lacks.
TEST(SelectNumbered, ANumberTheRigLacksIsRefused) {
    const Rig rig = numbered_rig({101, 102});
    EXPECT_EQ(select_numbered(rig, "99999").error().message, "no fixture 99999 in the rig");
    EXPECT_EQ(select_numbered(rig, "101-105, 7").error().message, "no fixtures 7, 103-105 in the rig");
    EXPECT_EQ(select_numbered(rig, "101-").error().message,
              "\"101-\" is not a list of fixture numbers such as \"101-104, 201\"");
    EXPECT_EQ(select_numbered(rig, " , ").error().message,
              "\" , \" is not a list of fixture numbers such as \"101-104, 201\"");
    EXPECT_EQ(select_numbered(rig, std::string(500, '5')).error().message,
              "\"" + std::string(77, '5') + "...\" is not a list of fixture numbers such as \"101-104, 201\"");
}

TEST(SelectNumbered, AListIsBoundedInAll) {
    std::string text;
    for (int k = 0; k < 10; ++k) text += "1-10000,";
    EXPECT_TRUE(parse_fixture_numbers(text));  // 100,000 numbers: the most a list holds
    EXPECT_FALSE(parse_fixture_numbers(text + "1-10"));
}

}  // namespace
}  // namespace previs
