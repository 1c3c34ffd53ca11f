// The window's command line: what each line means, and the exact one line a bad one gets.
#include <gtest/gtest.h>

#include "previs/core/command_line.hpp"
#include "previs/core/fixture_numbers.hpp"
#include "previs/core/text.hpp"

namespace previs {
namespace {

Command parsed(std::string_view line) {
    auto command = parse_command(line);
    EXPECT_TRUE(command) << line << ": " << command.error().message;
    return command ? *command : Command{};
}

std::string refusal(std::string_view line) {
    auto command = parse_command(line);
    EXPECT_FALSE(command) << line;
    return command ? std::string() : command.error().message;
}

TEST(CommandLine, Patch) {
    EXPECT_EQ(parsed("patch led_par"), Command(PatchCommand{.type = "led_par"}));
    EXPECT_EQ(parsed("  patch   led_par 4  "), Command(PatchCommand{.type = "led_par", .count = 4}));
    EXPECT_EQ(parsed("patch profile 2 at 3.101 number 301"),
              Command(PatchCommand{.type = "profile", .count = 2, .universe = 3, .address = 101, .number = 301}));
    EXPECT_EQ(parsed("patch par number 7"), Command(PatchCommand{.type = "par", .number = 7}));
}

TEST(CommandLine, SelectKeepsTheNumbersAsTyped) {
    EXPECT_EQ(parsed("select 101-104, 201 "), Command(SelectCommand{"101-104, 201"}));
}

TEST(CommandLine, HangBetweenTwoPoints) {
    EXPECT_EQ(parsed("hang -3,-1.5,6.4 3,-1.5,6.4"), Command(HangCommand{{-3.0f, -1.5f, 6.4f}, {3.0f, -1.5f, 6.4f}}));
}

TEST(CommandLine, SaveUndoRedo) {
    EXPECT_EQ(parsed("save"), Command(SaveCommand{}));
    EXPECT_EQ(parsed("undo"), Command(UndoCommand{}));
    EXPECT_EQ(parsed("redo"), Command(RedoCommand{}));
}

TEST(CommandLine, ImportAndExportTakeTheRestOfTheLine) {
    EXPECT_EQ(parsed("import  plots/Light Plot.mvr "), Command(ImportCommand{"plots/Light Plot.mvr"}));
    EXPECT_EQ(parsed("export out.mvr"), Command(ExportCommand{"out.mvr"}));
}

TEST(CommandLine, Refusals) {
    EXPECT_EQ(refusal(""), "expected a command (patch, select, hang, save, undo, redo, import, export)");
    EXPECT_EQ(refusal("jump 3"), "unknown command \"jump\" (patch, select, hang, save, undo, redo, import, export)");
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
    EXPECT_EQ(refusal("select"), "select: expected fixture numbers such as \"101-104, 201\"");
    EXPECT_EQ(refusal("hang 0,0,6"), "hang: expected two points X,Y,Z X,Y,Z (metres), the truss's ends");
    EXPECT_EQ(refusal("hang 0,0 1,1,1"), "hang: expected a point X,Y,Z within 1000 m, got \"0,0\"");
    EXPECT_EQ(refusal("hang 0,0,6 1e9,0,6"), "hang: expected a point X,Y,Z within 1000 m, got \"1e9,0,6\"");
    EXPECT_EQ(refusal("hang 0,0,6 nan,0,6"), "hang: expected a point X,Y,Z within 1000 m, got \"nan,0,6\"");
    EXPECT_EQ(refusal("hang 0,0,6 1,1,1,"), "hang: expected a point X,Y,Z within 1000 m, got \"1,1,1,\"");
    EXPECT_EQ(refusal("save now"), "save: unexpected \"now\"");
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
    EXPECT_TRUE(parse_command("select " + std::string(1017, '1')));  // 1024 bytes in all
    EXPECT_FALSE(parse_command("select " + std::string(1018, '1')));
    // Every quoted word is an excerpt: a long word gives a short message.
    EXPECT_LT(refusal(std::string(1000, 'j')).size(), 200u);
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
