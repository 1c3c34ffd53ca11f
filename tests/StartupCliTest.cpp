// `previs render`'s start-up as `previs bench --startup` sees it: the phases its trace marks, and
// a PNG render that never loads OpenImageIO's closure (only a JPEG or EXR loads its module).
#include <gtest/gtest.h>

#include <chrono>
#include <sstream>
#include <string>
#include <vector>

#include "cli_test_support.hpp"
#include "previs/bench/startup_trace.hpp"
#include "temp_dir_test.hpp"

namespace fs = std::filesystem;
using namespace previs::test;

namespace {

const fs::path demo_show = fs::path(PREVIS_SOURCE_DIR) / "venues/demo/show.json";

class StartupCliTest : public TempDirTest {
protected:
    StartupCliTest() : TempDirTest("previs-startup-") {}

    // `previs render` of the demo into DIR/NAME, traced, with the loader saying what it opens.
    Outcome render(const std::string& name) {
        const auto now =
            std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch());
        return run_binary(PREVIS_BINARY, "render " + quote(demo_show) + " --size 64x36 --out " + quote(dir() / name),
                          dir(),
                          "LD_DEBUG=files " + std::string(previs::bench::kStartupTraceVariable) + "=" +
                              std::to_string(now.count()));
    }
};

std::vector<previs::bench::StartupMark> marks_in(const std::string& err) {
    std::vector<previs::bench::StartupMark> marks;
    std::istringstream lines(err);
    for (std::string line; std::getline(lines, line);)
        if (auto mark = previs::bench::parse_startup_mark(line)) marks.push_back(*mark);
    return marks;
}

TEST_F(StartupCliTest, RenderMarksEveryPhaseInOrder) {
    const Outcome r = render("still.png");
    ASSERT_EQ(r.status, 0) << r;
    const auto marks = marks_in(r.err);
    std::vector<std::string> phases;
    for (const auto& mark : marks) phases.push_back(mark.phase);
    // The show is read on another thread while the context starts: its mark is where this one has it.
    EXPECT_EQ(phases, (std::vector<std::string>{"command started (loader, options)", "GL context", "programs built",
                                                "show read", "venue and gobos uploaded", "frame submitted",
                                                "frame drawn and read back", "saved"}));
    for (std::size_t i = 1; i < marks.size(); ++i) {
        EXPECT_GE(marks[i].ms, marks[i - 1].ms) << marks[i].phase;
        EXPECT_GE(marks[i].cpu_ms, marks[i - 1].cpu_ms) << marks[i].phase;
    }
    EXPECT_GT(marks.front().ms, 0.0);  // the time before main counts
}

TEST_F(StartupCliTest, OnlyAnImageFormatBesidesPngLoadsOpenImageIO) {
    const Outcome png = render("still.png");
    ASSERT_EQ(png.status, 0) << png;
    EXPECT_EQ(png.err.find("libOpenImageIO"), std::string::npos) << "a PNG render loaded OpenImageIO";
    EXPECT_EQ(png.err.find("previs_oiio.so"), std::string::npos);
    for (const char* name : {"still.exr", "still.jpg"}) {
        const Outcome other = render(name);
        ASSERT_EQ(other.status, 0) << other;
        EXPECT_NE(other.err.find("previs_oiio.so"), std::string::npos) << name;
        EXPECT_NE(other.err.find("libOpenImageIO"), std::string::npos) << name;
        const Picture picture = read_picture(dir() / name);
        EXPECT_EQ(picture.width, 64) << name;
        EXPECT_EQ(picture.height, 36) << name;
    }
}

TEST(StartupTrace, ParsesTheLinesItsMarksPrint) {
    const auto mark = previs::bench::parse_startup_mark("start-up: GL context 512.250 980.5");
    ASSERT_TRUE(mark);
    EXPECT_EQ(mark->phase, "GL context");
    EXPECT_DOUBLE_EQ(mark->ms, 512.25);
    EXPECT_DOUBLE_EQ(mark->cpu_ms, 980.5);
    EXPECT_FALSE(previs::bench::parse_startup_mark("previs: show.json: unknown gobo"));
    EXPECT_FALSE(previs::bench::parse_startup_mark("start-up: GL context 512.250"));
    EXPECT_FALSE(previs::bench::parse_startup_mark("start-up: GL context 512.250 lots"));
}

}  // namespace
