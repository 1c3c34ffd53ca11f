// The window's command line: what each line means, and the exact one line a bad one gets.
#include <gtest/gtest.h>

#include "previs/core/command_line.hpp"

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

}  // namespace
}  // namespace previs
