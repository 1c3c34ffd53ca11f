// Effects through the real binary on the demo show: `replay --at T` is frame k of the replay pixel
// for pixel while a cue's effects run (heads moving at their speeds), and `stills --at-phase`
// chooses the effects' phase in a still (0, the default, the moment each starts).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "cli_test_support.hpp"
#include "temp_dir_test.hpp"
#include "test_files.hpp"

namespace fs = std::filesystem;
using namespace previs::test;

namespace {

const fs::path demo_show = fs::path(PREVIS_SOURCE_DIR) / "venues/demo/show.json";
const std::string size = "--size 160x90";

// Cue 1 (fade 0) starts a circle on 101-104, spread 360, and a dimmer square on 101 and 103; cue 2
// (GO at 0.25 with hold 0.25, fade 1) dims 201 and runs them on (tracking). The replay ends at 1.5 s.
const char* const kCues = R"({
  "version": 1,
  "cues": [
    {"number": 1, "fade": 0,
     "fixtures": {"101": {"Dimmer": 1}, "102": {"Dimmer": 1}, "103": {"Dimmer": 1}, "104": {"Dimmer": 1}},
     "effects": [
       {"number": 1, "shape": "circle", "size": 30, "height": 15, "rate": 0.7, "spread": 360,
        "members": [101, 102, 103, 104]},
       {"number": 2, "param": "Dimmer", "waveform": "square", "size": 1, "rate": 1.5, "members": [101, 103]}
     ]},
    {"number": 2, "fade": 1, "fixtures": {"201": {"Dimmer": 0.2}}}
  ]
})";

long differing_pixels(const Picture& a, const Picture& b) {
    if (a.width != b.width || a.height != b.height || a.channels != b.channels || a.pixels.empty()) return -1;
    long count = 0;
    for (std::size_t p = 0; p < a.pixels.size(); p += std::size_t(a.channels))
        for (int c = 0; c < a.channels; ++c)
            if (a.pixels[p + c] != b.pixels[p + c]) {
                ++count;
                break;
            }
    return count;
}

class CueEffectCli : public TempDirTest {
protected:
    CueEffectCli() : TempDirTest("previs-effect-cli-") {}
    void SetUp() override {
        TempDirTest::SetUp();
        cues_ = dir() / "cues.json";
        write_text(cues_, kCues);
    }
    Outcome run(const std::string& args) { return run_binary(PREVIS_BINARY, args, dir(), ""); }
    fs::path cues_;
};

TEST_F(CueEffectCli, ReplayAtTIsFrameKWithEffectsRunning) {
    const fs::path frames = dir() / "frames";
    const std::string common = quote(demo_show) + " --cues " + quote(cues_) + " " + size + " --hold 0.25 --no-network";
    const Outcome all = run("replay " + common + " --fps 10 --out " + quote(frames));
    ASSERT_EQ(all.status, 0) << all;
    for (const int k : {4, 9, 13}) {
        const fs::path at = dir() / ("at-" + std::to_string(k) + ".png");
        char t[16];
        std::snprintf(t, sizeof t, "%.1f", k / 10.0);
        const Outcome one = run("replay " + common + " --out " + quote(at) + " --at " + t);
        ASSERT_EQ(one.status, 0) << one;
        char name[32];
        std::snprintf(name, sizeof name, "frame-%05d.png", k);
        EXPECT_EQ(differing_pixels(read_picture(at), read_picture(frames / name)), 0) << "t = " << t;
    }
    // The effects move the picture: frames 4 and 9 differ.
    EXPECT_GT(differing_pixels(read_picture(frames / "frame-00004.png"), read_picture(frames / "frame-00009.png")),
              100);
}

TEST_F(CueEffectCli, StillsAtAPhase) {
    const std::string common = quote(demo_show) + " --cue-file " + quote(cues_) + " " + size + " --cues 1";
    ASSERT_EQ(run("stills " + common + " --out " + quote(dir() / "default")).status, 0);
    ASSERT_EQ(run("stills " + common + " --out " + quote(dir() / "zero") + " --at-phase 0").status, 0);
    ASSERT_EQ(run("stills " + common + " --out " + quote(dir() / "half") + " --at-phase 0.5").status, 0);
    for (const auto& entry : fs::directory_iterator(dir() / "default")) {
        if (entry.path().extension() != ".png" || entry.path().filename() == "contact-sheet.png") continue;
        const fs::path name = entry.path().filename();
        SCOPED_TRACE(name.string());
        EXPECT_EQ(read_text(entry.path()), read_text(dir() / "zero" / name));  // phase 0 is the default
        EXPECT_GT(differing_pixels(read_picture(entry.path()), read_picture(dir() / "half" / name)), 100);
    }
    const Outcome bad = run("stills " + common + " --out " + quote(dir() / "bad") + " --at-phase 1.5");
    EXPECT_NE(bad.status, 0);
    EXPECT_EQ(bad.err, "previs: --at-phase: \"1.5\" is not a number from 0 to 1\n");
}

}  // namespace
