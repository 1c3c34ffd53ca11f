// The command line's verbs as the window's help lists them: the same ones parse_command knows,
// in the order its refusals name them.
#include <gtest/gtest.h>

#include <string>

#include "previs/core/command_line.hpp"

namespace previs {
namespace {

TEST(CommandVerbs, TheHelpListsTheVerbsTheParserKnows) {
    std::string names;
    for (const CommandVerb& v : command_verbs()) {
        names += std::string(names.empty() ? "" : " ") + std::string(v.name);
        // Each is a verb: without its words it is refused for them, never as unknown.
        const auto parsed = parse_command(v.name);
        const std::string refusal = parsed ? std::string() : parsed.error().message;
        EXPECT_EQ(refusal.find("unknown command"), std::string::npos) << v.name;
        EXPECT_FALSE(v.does.empty()) << v.name;
    }
    EXPECT_EQ(
        names,
        "select at pan tilt colour gobo gobo2 zoom focus iris frost prism shutter strobe haze fan aim effect store "
        "record cue update go back goto release clear patch hang save undo redo import export");
    EXPECT_EQ(parse_command("jump").error().message,
              "unknown command \"jump\" (select, at, pan, tilt, colour, gobo, gobo2, zoom, focus, iris, frost, prism, "
              "shutter, strobe, haze, fan, aim, effect, store, record, cue, update, go, back, goto, release, clear, "
              "patch, hang, save, undo, redo, import, export)");
}

}  // namespace
}  // namespace previs
