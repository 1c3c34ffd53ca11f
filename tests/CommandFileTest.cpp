// previs::io: command files, the window's command lines kept one a line; comments and blank lines
// left out, a Windows line end taken, a line the command line refuses named by file and line. The
// demo's own (venues/demo/cues.commands) reads whole.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "previs/io/command_file.hpp"
#include "temp_dir_test.hpp"
#include "test_files.hpp"

namespace fs = std::filesystem;
using namespace previs;

namespace {

class CommandFileTest : public test::TempDirTest {
protected:
    CommandFileTest() : TempDirTest("previs-command-file-") {}
};

TEST_F(CommandFileTest, LinesInOrderWithoutCommentsOrBlankLines) {
    const fs::path file = dir() / "cues.commands";
    test::write_text(file, "# the warm wash\n101 thru 104 at 50\r\n\n   \n  # indented comment\nrecord cue 1 fade 3\n");
    const auto lines = io::read_command_file(file);
    ASSERT_TRUE(lines) << lines.error().message;
    EXPECT_EQ(*lines, (std::vector<std::string>{"101 thru 104 at 50", "record cue 1 fade 3"}));
}

TEST_F(CommandFileTest, ALineTheCommandLineRefusesIsNamedByFileAndLine) {
    const fs::path file = dir() / "cues.commands";
    test::write_text(file, "# first\n101 at 50\n101 pan thirty\n");
    const auto lines = io::read_command_file(file);
    ASSERT_FALSE(lines);
    EXPECT_EQ(lines.error().message, file.string() + ":3: pan: expected degrees, got \"thirty\"");
}

TEST_F(CommandFileTest, AMissingOrOversizedFileIsRefused) {
    EXPECT_EQ(io::read_command_file(dir() / "none.commands").error().message,
              (dir() / "none.commands").string() + ": no such command file");
    const fs::path big = dir() / "big.commands";
    test::write_text(big, std::string(io::kMaxCommandFileBytes + 1, '#'));
    EXPECT_EQ(io::read_command_file(big).error().message,
              big.string() + ": too large: 1048577 bytes, more than the 1 MiB a command file may have");
}

TEST_F(CommandFileTest, TheDemosCueProgrammingReads) {
    const auto lines = io::read_command_file(fs::path(PREVIS_SOURCE_DIR) / "venues/demo/cues.commands");
    ASSERT_TRUE(lines) << lines.error().message;
    EXPECT_EQ(lines->front(), "101 + 107 + 201 + 204 + 206 + 209 store group 1");
    EXPECT_EQ(lines->back(), "record cue 8 fade 5 label blackout");
}

}  // namespace
