// `previs stills` and `previs replay` run as a user runs them, on the demo show with a small cue
// file of the test's own (so that exactly one thing differs between two cues): repeatable stills,
// the review page, a replay's frame k equal to `--at k/fps`, Ctrl-C keeping what was written, and
// the one-line errors. Headless (EGL; llvmpipe without a GPU), at a small size to stay fast.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "previs/io/frame_size.hpp"
#include "cli_test_support.hpp"
#include "temp_dir_test.hpp"

extern char** environ;

namespace fs = std::filesystem;
using namespace previs::test;

namespace {

const fs::path source_dir = PREVIS_SOURCE_DIR;
const fs::path demo_show = source_dir / "venues/demo/show.json";
const fs::path demo_venue = source_dir / "venues/demo/venue.json";
const std::string binary = PREVIS_BINARY;
const std::string size = "--size 160x90";

// Cue 2 differs from cue 1 only in fixture 101's first gobo (open -> Star); cue 2.5 dims four
// fixtures and changes 201's gobo, under a label that needs escaping. Binary-exact times: the
// timeline (hold 0.25) is GO 1 at 0, GO 2 at 0.25 (1 s fade), GO 2.5 at 1.5 (0.5 s), end at 2.25.
const char* const kCues = R"({
  "version": 1,
  "mode": "tracking",
  "cues": [
    {"number": 1, "label": "Open white", "fade": 0,
     "fixtures": {"101": {"Dimmer": 1, "Gobo1": 0, "Color": [1, 1, 1]}, "201": {"Dimmer": 1, "Gobo1": 0}}},
    {"number": 2, "label": "Star", "fade": 1, "fixtures": {"101": {"Gobo1": "Star"}}},
    {"number": 2.5, "label": "Dots & \"stars\" <b>", "fade": 0.5,
     "fixtures": {"101": {"Dimmer": 0.05}, "103": {"Dimmer": 0.05}, "107": {"Dimmer": 0.05},
                  "201": {"Dimmer": 0.3, "Gobo1": "Dots"}}}
  ]
})";
constexpr int kReplayFrames = 23;  // t = 0 .. 2.2 at 10 fps: floor(2.25 * 10) + 1

std::set<std::string> names_in(const fs::path& dir) {
    std::set<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir)) names.insert(entry.path().filename().string());
    return names;
}

// Pixels whose largest channel difference is over `threshold`; -1 when the sizes differ.
long differing_pixels(const Picture& a, const Picture& b, float threshold) {
    if (a.width != b.width || a.height != b.height || a.channels != b.channels || a.pixels.empty()) return -1;
    long count = 0;
    for (std::size_t p = 0; p < a.pixels.size(); p += std::size_t(a.channels)) {
        float d = 0.0f;
        for (int c = 0; c < a.channels; ++c) d = std::max(d, std::abs(a.pixels[p + c] - b.pixels[p + c]));
        count += d > threshold;
    }
    return count;
}

std::string frame_name(int k) {
    char name[32];
    std::snprintf(name, sizeof name, "frame-%05d.png", k);
    return name;
}

class CueCliTest : public previs::test::TempDirTest {
protected:
    CueCliTest() : TempDirTest("previs-cue-cli-") {}

    void SetUp() override {
        TempDirTest::SetUp();
        cues_ = dir_ / "cues.json";
        write_text(cues_, kCues);
    }

    // Runs `previs ARGS` (ARGS already shell-quoted), with `env` before it ("PATH=...").
    Outcome run(const std::string& args, const std::string& env = "") { return run_binary(binary, args, dir_, env); }

    Outcome stills(const fs::path& out, const std::string& extra = "") {
        return run("stills " + quote(demo_show) + " --cue-file " + quote(cues_) + " --out " + quote(out) + " " + size +
                   (extra.empty() ? "" : " " + extra));
    }
    Outcome replay(const fs::path& out, const std::string& extra = "") {
        return run("replay " + quote(demo_show) + " --cues " + quote(cues_) + " --out " + quote(out) + " " + size +
                   " --fps 10 --hold 0.25 --no-network" + (extra.empty() ? "" : " " + extra));
    }

    // A failing command: non-zero exit, exactly one line on stderr, "previs: ...".
    void expect_one_line_failure(const Outcome& r) {
        EXPECT_NE(r.status, 0) << r;
        EXPECT_NE(r.status, -1) << "did not exit normally (crashed?)\n" << r;
        EXPECT_EQ(r.err.rfind("previs: ", 0), 0u) << r;
        EXPECT_EQ(count_lines(r.err), 1u) << r;
    }

    // Starts previs in the background (stderr to a file), for the tests that interrupt it.
    pid_t spawn(const std::vector<std::string>& args, const fs::path& err) {
        std::vector<std::string> all = {binary};
        all.insert(all.end(), args.begin(), args.end());
        std::vector<char*> argv;
        for (std::string& a : all) argv.push_back(a.data());
        argv.push_back(nullptr);
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
        posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        pid_t pid = -1;
        const int error = posix_spawn(&pid, binary.c_str(), &actions, nullptr, argv.data(), environ);
        posix_spawn_file_actions_destroy(&actions);
        EXPECT_EQ(error, 0);
        return error == 0 ? pid : -1;
    }

    fs::path cues_;
};

// Waits (up to two minutes: llvmpipe on a busy machine) for `file` to appear.
bool wait_for(const fs::path& file) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(2);
    while (!fs::exists(file)) {
        if (std::chrono::steady_clock::now() > deadline) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return true;
}

// ---------------------------------------------------------------------------------------------
// Stills

TEST_F(CueCliTest, StillsTwiceAreByteIdentical) {
    const fs::path a = dir() / "a", b = dir() / "b";
    const Outcome first = stills(a, "--camera foh --camera top");
    ASSERT_EQ(first.status, 0) << first;
    EXPECT_EQ(first.err, "") << first;  // no progress bar: stderr is not a terminal
    ASSERT_EQ(stills(b, "--camera foh --camera top").status, 0);
    const std::set<std::string> expected = {"cue-1-foh.png",   "cue-1-top.png",   "cue-2-foh.png", "cue-2-top.png",
                                            "cue-2.5-foh.png", "cue-2.5-top.png", "index.html",    "contact-sheet.png"};
    EXPECT_EQ(names_in(a), expected);  // and no temporaries left behind
    EXPECT_EQ(names_in(b), expected);
    for (const std::string& name : expected) EXPECT_EQ(read_text(a / name), read_text(b / name)) << name;
    const Picture still = read_picture(a / "cue-2.5-foh.png");
    EXPECT_EQ(still.width, 160);
    EXPECT_EQ(still.height, 90);
    // Every camera in rows: a cue a row, 320 px thumbnails, 12 px margins, 8 px gaps, a title line.
    const Picture sheet = read_picture(a / "contact-sheet.png");
    EXPECT_EQ(sheet.width, 2 * 12 + 2 * 320 + 8);
    EXPECT_EQ(sheet.height, 2 * 12 + 24 + 3 * 180 + 2 * 8);
}

TEST_F(CueCliTest, IndexListsEveryCueAndItsImages) {
    const fs::path out = dir() / "stills";
    const Outcome r = stills(out);
    ASSERT_EQ(r.status, 0) << r;
    const std::string html = read_text(out / "index.html");
    for (const char* cue : {"1", "2", "2.5"})
        EXPECT_NE(html.find("<section id=\"cue-" + std::string(cue) + "\">"), std::string::npos) << cue;
    // The label is escaped, never markup.
    EXPECT_NE(html.find("Dots &amp; &quot;stars&quot; &lt;b&gt;"), std::string::npos);
    EXPECT_EQ(html.find("<b>"), std::string::npos);
    EXPECT_EQ(html.find("<script"), std::string::npos);
    // Every image the page references is beside it; with no --camera, every camera's.
    std::set<std::string> referenced;
    const std::regex src("src=\"([^\"]*)\"");
    for (auto it = std::sregex_iterator(html.begin(), html.end(), src); it != std::sregex_iterator(); ++it)
        referenced.insert((*it)[1].str());
    EXPECT_EQ(referenced.size(), 9u);  // 3 cues x foh, side, top
    for (const std::string& file : referenced) {
        EXPECT_EQ(file.find('/'), std::string::npos) << file;
        EXPECT_TRUE(fs::exists(out / file)) << file;
    }
    EXPECT_TRUE(referenced.count("cue-2.5-side.png"));
    // The key values: fixture 101's gobo is open in cue 1 and Star in cue 2; 201 at 30 % in 2.5.
    const std::size_t cue2_at = html.find("id=\"cue-2\"");
    const std::string cue2 = html.substr(cue2_at, html.find("id=\"cue-2.5\"") - cue2_at);
    EXPECT_NE(cue2.find("<td>101</td>"), std::string::npos);
    EXPECT_NE(cue2.find("<td>Star</td>"), std::string::npos);
    EXPECT_NE(html.find("<td>201</td><td>LED Spot 3</td><td class=\"num\">30&nbsp;%"), std::string::npos);
    EXPECT_NE(html.find("fade 0.5&nbsp;s"), std::string::npos);
}

TEST_F(CueCliTest, AGoboChangeChangesTheStill) {
    const fs::path out = dir() / "stills";
    ASSERT_EQ(stills(out, "--cues '1, 2' --camera foh").status, 0);
    EXPECT_EQ(names_in(out),
              (std::set<std::string>{"cue-1-foh.png", "cue-2-foh.png", "index.html", "contact-sheet.png"}));
    const Picture open = read_picture(out / "cue-1-foh.png");
    const Picture star = read_picture(out / "cue-2-foh.png");
    const long changed = differing_pixels(open, star, 4.0f / 255.0f);
    EXPECT_GT(changed, 20) << "only fixture 101's gobo differs, and it should show";
    EXPECT_LT(changed, 160 * 90 / 4) << "the rest of the stage is the same";
}

TEST_F(CueCliTest, CueListRanges) {
    const fs::path out = dir() / "stills";
    const Outcome r = stills(out, "--cues ' 2-2.5 ' --camera side");
    ASSERT_EQ(r.status, 0) << r;
    EXPECT_EQ(names_in(out),
              (std::set<std::string>{"cue-2-side.png", "cue-2.5-side.png", "index.html", "contact-sheet.png"}));
}

// ---------------------------------------------------------------------------------------------
// Replay

TEST_F(CueCliTest, ReplayFrameKIsTheMomentKOverFps) {
    const fs::path frames = dir() / "frames";
    const Outcome r = replay(frames);
    ASSERT_EQ(r.status, 0) << r;
    std::set<std::string> expected;
    for (int k = 0; k < kReplayFrames; ++k) expected.insert(frame_name(k));
    EXPECT_EQ(names_in(frames), expected);

    // 0.2: before cue 2's GO; 0.3: its gobo has snapped in; 1.7: cue 2.5's dimmer fade under way;
    // 2.2: the last frame.
    for (const int k : {2, 3, 17, 22}) {
        const fs::path at = dir() / ("at-" + std::to_string(k) + ".png");
        char t[16];
        std::snprintf(t, sizeof t, "%.1f", k / 10.0);
        const Outcome one = run("replay " + quote(demo_show) + " --cues " + quote(cues_) + " --out " + quote(at) + " " +
                                size + " --hold 0.25 --no-network --at " + t);
        ASSERT_EQ(one.status, 0) << one;
        EXPECT_EQ(differing_pixels(read_picture(at), read_picture(frames / frame_name(k)), 0.0f), 0) << "t = " << t;
    }
    // The frames move. Fixture 102 spins its gobo all along (the show's look), so no two frames
    // are equal; on top of that cue 2's gobo snaps in at 0.25 s and cue 2.5's fade dims the stage
    // from 1.5 s to 2.0 s.
    const auto frame = [&](int k) { return read_picture(frames / frame_name(k)); };
    const auto brightness = [&](int k) {
        const Picture p = frame(k);
        double sum = 0.0;
        for (const float v : p.pixels) sum += v;
        return sum / double(std::max<std::size_t>(p.pixels.size(), 1));
    };
    const long spin_only = differing_pixels(frame(1), frame(2), 4.0f / 255.0f);
    EXPECT_GT(differing_pixels(frame(2), frame(3), 4.0f / 255.0f), spin_only + 20) << "spin alone: " << spin_only;
    const double b15 = brightness(15), b17 = brightness(17), b20 = brightness(20), b22 = brightness(22);
    EXPECT_GT(b15, b17 + 0.0002) << b15 << " " << b17 << " " << b20 << " " << b22;
    EXPECT_GT(b17, b20 + 0.001) << b15 << " " << b17 << " " << b20 << " " << b22;
    EXPECT_NEAR(b20, b22, 0.0002) << "cue 2.5 is complete at 2.0 s";
}

TEST_F(CueCliTest, ReplayFromTo) {
    const fs::path frames = dir() / "frames";
    // Cue 2 alone: its 1 s fade and the hold, 1.25 s: frames 0 .. 12.
    const Outcome r = replay(frames, "--from 2 --to 2");
    ASSERT_EQ(r.status, 0) << r;
    EXPECT_EQ(names_in(frames).size(), 13u);
}

// A farm's shares (deploy/): the three shards of 3 write exactly the whole run's frames, byte for
// byte, each its contiguous part; --frames A-B writes those alone.
TEST_F(CueCliTest, ShardsWriteTheWholeRunsFrames) {
    const fs::path whole = dir() / "whole", shards = dir() / "shards", part = dir() / "part";
    ASSERT_EQ(replay(whole).status, 0);
    for (const char* shard : {"0/3", "1/3", "2/3"}) {
        const Outcome r = replay(shards, std::string("--shard ") + shard);
        ASSERT_EQ(r.status, 0) << r;
        if (std::string(shard) == "1/3") {
            EXPECT_EQ(r.out, shards.string() + ": frames 7-14 of 23, 0.7 to 1.4 s at 10 fps, cues 1 to 2.5\n") << r;
        }
    }
    EXPECT_EQ(names_in(shards), names_in(whole));
    for (int k = 0; k < kReplayFrames; ++k)
        EXPECT_EQ(read_text(shards / frame_name(k)), read_text(whole / frame_name(k))) << "frame " << k;
    ASSERT_EQ(replay(part, "--frames 20-22").status, 0);
    EXPECT_EQ(names_in(part), (std::set<std::string>{frame_name(20), frame_name(21), frame_name(22)}));
    EXPECT_EQ(read_text(part / frame_name(21)), read_text(whole / frame_name(21)));
}

// Stills split by cue and camera: the shards write the whole run's stills between them, byte
// for byte, and no page (each would name only its own).
TEST_F(CueCliTest, StillsShardsWriteTheWholeRunsStills) {
    const fs::path whole = dir() / "whole", shards = dir() / "shards";
    ASSERT_EQ(stills(whole, "--camera foh --camera side").status, 0);
    for (const char* shard : {"0/2", "1/2"}) {
        const Outcome r = stills(shards, std::string("--camera foh --camera side --shard ") + shard);
        ASSERT_EQ(r.status, 0) << r;
        if (std::string(shard) == "1/2") {
            EXPECT_EQ(r.out, shards.string() + ": 3 stills, 3-5 of 6 (shard 1/2; no index.html or contact sheet)\n");
        }
    }
    std::set<std::string> expected = names_in(whole);
    expected.erase("index.html");
    expected.erase("contact-sheet.png");
    EXPECT_EQ(names_in(shards), expected);
    for (const std::string& name : expected) EXPECT_EQ(read_text(shards / name), read_text(whole / name)) << name;
}

// A killed task resumed rewrites only what it lacks: the frames left in place are not touched.
TEST_F(CueCliTest, ResumeRendersOnlyTheMissingFrames) {
    const fs::path frames = dir() / "frames";
    ASSERT_EQ(replay(frames, "--shard 1/2").status, 0);  // frames 11-22
    const std::string frame_15 = read_text(frames / frame_name(15));
    fs::remove(frames / frame_name(15));
    fs::remove(frames / frame_name(22));
    const auto old = fs::file_time_type::clock::now() - std::chrono::hours(1);
    for (const int k : {11, 16, 21}) fs::last_write_time(frames / frame_name(k), old);
    const Outcome r = replay(frames, "--shard 1/2 --resume");
    ASSERT_EQ(r.status, 0) << r;
    EXPECT_EQ(read_text(frames / frame_name(15)), frame_15);
    EXPECT_TRUE(fs::exists(frames / frame_name(22)));
    for (const int k : {11, 16, 21}) EXPECT_EQ(fs::last_write_time(frames / frame_name(k)), old) << k;
}

// --merge checks the folder holds every frame before ffmpeg runs, and renders nothing.
TEST_F(CueCliTest, MergeEncodesAFinishedFolderOnly) {
    const fs::path frames = dir() / "frames";
    ASSERT_EQ(replay(frames).status, 0);
    fs::remove(frames / frame_name(3));
    fs::remove(frames / frame_name(4));
    fs::remove(frames / frame_name(9));
    const std::string merge = "replay " + quote(demo_show) + " --cues " + quote(cues_) + " --fps 10 --hold 0.25" +
                              " --merge " + quote(frames) + " --video " + quote(dir() / "replay.mp4");
    const Outcome r = run(merge);
    EXPECT_NE(r.status, 0);
    EXPECT_EQ(r.err, "previs: --merge: " + frames.string() +
                         " lacks 3 of the 23 frames: 3-4, 9 (render them, e.g. with --resume)\n");
    EXPECT_FALSE(fs::exists(dir() / "replay.mp4"));
    EXPECT_EQ(run(merge + " --out " + quote(frames)).err,
              "previs: --merge: not with --out, --at, --frames, --shard or --resume (it renders nothing)\n");
}

// --check says what a run would do and does nothing: no folder, no frame.
TEST_F(CueCliTest, CheckRendersAndWritesNothing) {
    const fs::path frames = dir() / "frames";
    const Outcome r = replay(frames, "--shard 3/4 --resume --check");
    ASSERT_EQ(r.status, 0) << r;
    EXPECT_EQ(r.out,
              "check: " + frames.string() + ": frames 17-22 of 23, 1.7 to 2.2 s at 10 fps, cues 1 to 2.5, resumed\n");
    EXPECT_FALSE(fs::exists(frames));
    const Outcome bad = replay(frames, "--shard 4/4 --check");
    EXPECT_EQ(bad.err, "previs: --shard: \"4/4\": K is not 0..3 (from 0)\n");
}

// A replay from cue 2 starts in cue 1's end state at the show clock cue 2 has in a run from the
// top: its frame 0 is that run's moment, pixel for pixel (GO 2 at 0.25 s; 102 spins its gobo).
TEST_F(CueCliTest, ReplayFromACueStartsWhereARunFromTheTopIs) {
    const fs::path from_2 = dir() / "from-2", at = dir() / "at.png";
    ASSERT_EQ(replay(from_2, "--from 2 --frames 0-0").status, 0);
    const Outcome top = run("replay " + quote(demo_show) + " --cues " + quote(cues_) + " --out " + quote(at) + " " +
                            size + " --hold 0.25 --no-network --at 0.25");
    ASSERT_EQ(top.status, 0) << top;
    EXPECT_EQ(differing_pixels(read_picture(at), read_picture(from_2 / frame_name(0)), 0.0f), 0);
}

TEST_F(CueCliTest, VideoWithoutFfmpegFailsBeforeRendering) {
    const fs::path empty = dir() / "no-ffmpeg";
    fs::create_directories(empty);
    const fs::path frames = dir() / "frames";
    const Outcome without = run("replay " + quote(demo_show) + " --cues " + quote(cues_) + " --out " + quote(frames) +
                                    " " + size + " --video " + quote(dir() / "replay.mp4"),
                                "PATH=" + quote(empty));
    EXPECT_NE(without.status, 0) << without;
    EXPECT_EQ(without.err, "previs: --video: ffmpeg is not installed (apt-get install ffmpeg)\n") << without;
    EXPECT_EQ(without.out, "");
    EXPECT_FALSE(fs::exists(frames));
    EXPECT_FALSE(fs::exists(dir() / "replay.mp4"));
}

// A stand-in ffmpeg on PATH: it records its arguments and writes its output file (the last
// argument), or fails; previs must run it without a shell and rename its output into place.
TEST_F(CueCliTest, VideoRunsFfmpegOnTheFrames) {
    const fs::path bin = dir() / "bin";
    fs::create_directories(bin);
    const fs::path args = dir() / "ffmpeg-args.txt";
    const auto fake_ffmpeg = [&](int exit_code) {
        write_text(bin / "ffmpeg", "#!/bin/sh\nfor a in \"$@\"; do printf '%s\\n' \"$a\"; done > " + quote(args) +
                                       "\nfor a in \"$@\"; do last=\"$a\"; done\nprintf 'video' > \"$last\"\nexit " +
                                       std::to_string(exit_code) + "\n");
        fs::permissions(bin / "ffmpeg", fs::perms::owner_all);
    };
    const std::string path = "PATH=" + quote(bin.string() + ":" + std::string(std::getenv("PATH")));
    const fs::path frames = dir() / "frames";
    const fs::path video = dir() / "replay.mp4";
    const std::string command = "replay " + quote(demo_show) + " --cues " + quote(cues_) + " --out " + quote(frames) +
                                " " + size + " --fps 10 --hold 0.25 --no-network --video " + quote(video);

    fake_ffmpeg(0);
    const Outcome r = run(command, path);
    ASSERT_EQ(r.status, 0) << r;
    EXPECT_EQ(read_text(video), "video");
    std::vector<std::string> argv;
    std::istringstream lines(read_text(args));
    for (std::string line; std::getline(lines, line);) argv.push_back(line);
    const auto has = [&](const std::string& flag, const std::string& value) {
        const auto it = std::find(argv.begin(), argv.end(), flag);
        return it != argv.end() && it + 1 != argv.end() && *(it + 1) == value;
    };
    EXPECT_TRUE(has("-framerate", "10")) << read_text(args);
    EXPECT_TRUE(has("-i", (frames / "frame-%05d.png").string())) << read_text(args);
    EXPECT_TRUE(has("-frames:v", std::to_string(kReplayFrames))) << read_text(args);
    EXPECT_TRUE(has("-pix_fmt", "yuv420p")) << read_text(args);
    EXPECT_TRUE(has("-c:v", "libx264")) << read_text(args);

    // A failed encode: one line, the frames kept, no video, the old one untouched.
    fake_ffmpeg(1);
    write_text(video, "old video");
    const Outcome failed = run(command, path);
    EXPECT_NE(failed.status, 0) << failed;
    EXPECT_EQ(failed.err, "previs: --video: ffmpeg failed (exit status 1) encoding " + video.string() + "\n") << failed;
    EXPECT_EQ(read_text(video), "old video");
    EXPECT_EQ(names_in(frames).size(), std::size_t(kReplayFrames));
    std::size_t leftovers = 0;
    for (const std::string& name : names_in(dir())) leftovers += name.starts_with(".");
    EXPECT_EQ(leftovers, 0u) << "a temporary video was left behind";
}

TEST_F(CueCliTest, InterruptedReplayKeepsItsFrames) {
    const fs::path frames = dir() / "frames";
    const fs::path err = dir() / "err.txt";
    // Long enough that it cannot finish first: 240 fps for a minute.
    const pid_t pid = spawn({"replay", demo_show.string(), "--cues", cues_.string(), "--out", frames.string(), "--size",
                             "160x90", "--fps", "240", "--hold", "60", "--no-network"},
                            err);
    ASSERT_GT(pid, 0);
    ASSERT_TRUE(wait_for(frames / frame_name(2)));
    ASSERT_EQ(kill(pid, SIGINT), 0);
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status)) << "killed instead of stopping cleanly";
    EXPECT_EQ(WEXITSTATUS(status), 128 + SIGINT);
    const std::string message = read_text(err);
    std::smatch m;
    ASSERT_TRUE(std::regex_match(message, m,
                                 std::regex("previs: interrupted: ([0-9]+) of ([0-9]+) frames written to "
                                            "(.*)\n")))
        << message;
    const int written = std::stoi(m[1].str());
    EXPECT_EQ(m[3].str(), frames.string());
    EXPECT_GE(written, 3);
    EXPECT_LT(written, std::stoi(m[2].str()));
    std::set<std::string> expected;
    for (int k = 0; k < written; ++k) expected.insert(frame_name(k));
    EXPECT_EQ(names_in(frames), expected);  // whole frames only, no temporaries
    EXPECT_EQ(read_picture(frames / frame_name(written - 1)).width, 160);
}

TEST_F(CueCliTest, InterruptedStillsWriteThePageForWhatWasDone) {
    const fs::path out = dir() / "stills";
    const fs::path err = dir() / "err.txt";
    // 3 cues x 3 cameras at a larger size, stopped once the first still is on disk.
    const pid_t pid =
        spawn({"stills", demo_show.string(), "--cue-file", cues_.string(), "--out", out.string(), "--size", "960x540"},
              err);
    ASSERT_GT(pid, 0);
    ASSERT_TRUE(wait_for(out / "cue-1-foh.png"));
    ASSERT_EQ(kill(pid, SIGTERM), 0);
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status)) << "killed instead of stopping cleanly";
    const std::string message = read_text(err);
    if (WEXITSTATUS(status) == 0) GTEST_SKIP() << "finished before the signal arrived";
    EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM);
    std::smatch m;
    ASSERT_TRUE(std::regex_match(message, m,
                                 std::regex("previs: interrupted: ([0-9]+) of 9 stills written to .*; "
                                            "index.html and contact-sheet.png show those\n")))
        << message;
    const std::string html = read_text(out / "index.html");
    EXPECT_NE(html.find("Stopped early"), std::string::npos);
    EXPECT_TRUE(fs::exists(out / "contact-sheet.png"));
    std::size_t pngs = 0;
    for (const std::string& name : names_in(out)) pngs += name.starts_with("cue-");
    EXPECT_EQ(pngs, std::size_t(std::stoi(m[1].str())));
}

// ---------------------------------------------------------------------------------------------
// Errors: one line naming the option or the file and the value, nothing written

TEST_F(CueCliTest, UnknownCueNumbers) {
    const fs::path out = dir() / "out";
    const std::string cues = cues_.string();
    Outcome r = stills(out, "--cues '1, 7'");
    expect_one_line_failure(r);
    EXPECT_EQ(r.err, "previs: --cues: no cue 7 in " + cues + " (cues: 1, 2, 2.5)\n");
    r = stills(out, "--cues 'x'");
    expect_one_line_failure(r);
    EXPECT_EQ(r.err, "previs: --cues: \"x\" is not a cue number (such as 1, 1.5 or 12.125)\n");
    r = stills(out, "--cues '2.5-1'");
    expect_one_line_failure(r);
    EXPECT_EQ(r.err, "previs: --cues: \"2.5-1\" runs backwards (cue 2.5 comes after cue 1)\n");
    r = stills(out, "--cues '1,,2'");
    expect_one_line_failure(r);
    r = replay(out, "--from 3");
    expect_one_line_failure(r);
    EXPECT_EQ(r.err, "previs: --from: no cue 3 in " + cues + " (cues: 1, 2, 2.5)\n");
    r = replay(out, "--from 2.5 --to 1");
    expect_one_line_failure(r);
    EXPECT_EQ(r.err, "previs: --from: cue 2.5 comes after --to cue 1\n");
    EXPECT_FALSE(fs::exists(out));
}

TEST_F(CueCliTest, UnknownCameraListsTheCameras) {
    const fs::path out = dir() / "out";
    const std::string expected =
        "previs: " + demo_show.string() + ": unknown camera \"balcony\" (cameras: foh, side, top)\n";
    Outcome r = stills(out, "--camera foh --camera balcony");
    expect_one_line_failure(r);
    EXPECT_EQ(r.err, expected);
    r = replay(out, "--camera balcony");
    expect_one_line_failure(r);
    EXPECT_EQ(r.err, expected);
    EXPECT_FALSE(fs::exists(out));
}

TEST_F(CueCliTest, AtPastTheEnd) {
    const fs::path at = dir() / "at.png";
    const Outcome r = replay(at, "--at 2.5");
    expect_one_line_failure(r);
    EXPECT_EQ(r.err, "previs: --at: 2.5 s is past the end of the timeline (2.25 s)\n");
    EXPECT_FALSE(fs::exists(at));
}

// The demo show beside no cue file (SHOW_STEM.cues.json is where one would be), as an MVR or a
// show just made is: stills renders the show's look, one still per camera, each the picture
// `render` makes from that camera, and the page and the sheet list them. A replay needs a list.
TEST_F(CueCliTest, ShowWithoutACueFileGivesStillsOfItsLook) {
    std::ifstream in(demo_show);
    nlohmann::json show = nlohmann::json::parse(in);
    show["venue"] = demo_venue.string();
    show.erase("cues");
    const fs::path file = dir() / "bare.json";
    write_text(file, show.dump(2));
    const fs::path out = dir() / "out";
    Outcome r = run("stills " + quote(file) + " --out " + quote(out) + " " + size);
    ASSERT_EQ(r.status, 0) << r;
    EXPECT_EQ(r.out, out.string() + ": 3 stills (the show's look x 3 cameras), index.html, contact-sheet.png\n");
    EXPECT_EQ(names_in(out), (std::set<std::string>{"look-foh.png", "look-side.png", "look-top.png", "index.html",
                                                    "contact-sheet.png"}));
    for (const char* camera : {"foh", "side"}) {
        const fs::path rendered = dir() / (std::string(camera) + ".png");
        ASSERT_EQ(
            run("render " + quote(file) + " --camera " + camera + " --out " + quote(rendered) + " " + size).status, 0);
        EXPECT_TRUE(read_picture(out / ("look-" + std::string(camera) + ".png")).pixels ==
                    read_picture(rendered).pixels)
            << camera;
    }
    const std::string html = read_text(out / "index.html");
    EXPECT_NE(html.find("<p class=\"meta\">no cue file &middot; cameras foh, side, top &middot; 160&times;90 &middot; "
                        "each still shows the show's look</p>"),
              std::string::npos)
        << html;
    EXPECT_NE(html.find("<nav><a href=\"#look\">look</a></nav>"), std::string::npos) << html;
    EXPECT_NE(html.find("<section id=\"look\">\n<h2>The show's look</h2>\n<div class=\"stills\">"), std::string::npos)
        << html;
    for (const char* camera : {"foh", "side", "top"})
        EXPECT_NE(html.find("<img src=\"look-" + std::string(camera) + ".png\""), std::string::npos) << camera;
    // One row of three cameras: 320 px thumbnails, 12 px margins, 8 px gaps, a title line.
    const Picture sheet = read_picture(out / "contact-sheet.png");
    EXPECT_EQ(sheet.width, 2 * 12 + 3 * 320 + 2 * 8);
    EXPECT_EQ(sheet.height, 2 * 12 + 24 + 180);

    // --cues has nothing to choose from; a replay has nothing to play.
    r = run("stills " + quote(file) + " --cues 1 --out " + quote(dir() / "none") + " " + size);
    expect_one_line_failure(r);
    EXPECT_EQ(r.err, "previs: --cues: " + file.string() + " has no cue file (" + (dir() / "bare.cues.json").string() +
                         " does not exist): its stills are the show's look; give a cue list with --cue-file FILE\n");
    EXPECT_FALSE(fs::exists(dir() / "none"));
    r = run("replay " + quote(file) + " --out " + quote(dir() / "none") + " " + size);
    expect_one_line_failure(r);
    EXPECT_EQ(r.err, "previs: " + file.string() + ": the show has no cue file (" + (dir() / "bare.cues.json").string() +
                         " does not exist); give one with --cues FILE\n");
    EXPECT_FALSE(fs::exists(dir() / "none"));
}

// The demo's own cue list, once it has one: every cue still renders.
TEST_F(CueCliTest, DemoCueList) {
    const fs::path demo_cues = source_dir / "venues/demo/cues.json";
    if (!fs::exists(demo_cues)) GTEST_SKIP() << demo_cues << " does not exist yet";
    const fs::path out = dir() / "demo";
    const Outcome r = run("stills " + quote(demo_show) + " --cue-file " + quote(demo_cues) + " --out " + quote(out) +
                          " " + size + " --camera foh");
    ASSERT_EQ(r.status, 0) << r;
    EXPECT_TRUE(fs::exists(out / "index.html"));
    EXPECT_TRUE(fs::exists(out / "contact-sheet.png"));
}

// The demo's blackout is black: every light is a fixture the cue takes to dimmer 0. With the house
// light off, cue 8's stills from every camera are black to the last pixel (a lit beam, a lit
// surface or a glowing lens would show), where cue 1's from the same run are lit.
TEST_F(CueCliTest, DemoBlackoutIsBlack) {
    std::ifstream in(demo_show);
    nlohmann::json show = nlohmann::json::parse(in);
    show["venue"] = demo_venue.string();
    show["cues"] = (source_dir / "venues/demo/cues.json").string();
    show["house_lux"] = 0;
    const fs::path file = dir() / "dark.json";
    write_text(file, show.dump(2));
    const fs::path out = dir() / "stills";
    const Outcome r = run("stills " + quote(file) + " --cues '1, 8' --out " + quote(out) + " --size 320x180");
    ASSERT_EQ(r.status, 0) << r;
    EXPECT_NE(read_text(out / "index.html").find(">8 blackout</a>"), std::string::npos);
    for (const char* camera : {"foh", "side", "top"}) {
        SCOPED_TRACE(camera);
        const Picture blackout = read_picture(out / ("cue-8-" + std::string(camera) + ".png"));
        ASSERT_EQ(blackout.pixels.size(), std::size_t(320 * 180 * blackout.channels));
        EXPECT_EQ(*std::max_element(blackout.pixels.begin(), blackout.pixels.end()), 0.0f);
        const Picture preset = read_picture(out / ("cue-1-" + std::string(camera) + ".png"));
        const std::vector<float> b = preset.brightness();
        EXPECT_GT(std::count_if(b.begin(), b.end(), [](float v) { return v > 0.1f; }), 320 * 180 / 50);
    }
}

// ---------------------------------------------------------------------------------------------
// Bad arguments are refused before any output is touched; writes stop at the first failure.

TEST_F(CueCliTest, NumericOptionsRefuseNanInfinityAndRangeAsWritten) {
    const fs::path out = dir() / "frames";
    write_text(out / "frame-00000.png", "an earlier run's frame");
    write_text(out / "frame-00099.png", "an earlier run's frame");
    const std::pair<std::string, std::string> cases[] = {
        {"--fps nan", "--fps: \"nan\" is not a number from 1 to 240"},
        {"--fps inf", "--fps: \"inf\" is not a number from 1 to 240"},
        {"--fps 0", "--fps: \"0\" is not a number from 1 to 240"},
        {"--fps 1e999", "--fps: \"1e999\" is not a number from 1 to 240"},
        {"--hold nan", "--hold: \"nan\" is not a number from 0 to 3600"},
        {"--hold -1", "--hold: \"-1\" is not a number from 0 to 3600"},
        {"--network-timeout nan", "--network-timeout: \"nan\" is not a number from 0.1 to 3600"},
    };
    for (const auto& [args, message] : cases) {
        const Outcome r = replay(out, args);
        expect_one_line_failure(r);
        EXPECT_EQ(r.err, "previs: " + message + "\n") << args;
    }
    Outcome r =
        run("replay " + quote(demo_show) + " --cues " + quote(cues_) + " --at nan --out " + quote(dir() / "at.png"));
    expect_one_line_failure(r);
    EXPECT_EQ(r.err, "previs: --at: \"nan\" is not a number from 0 to 1e+06\n");
    r = run("console --chase figure8 --seconds nan");
    expect_one_line_failure(r);
    EXPECT_EQ(r.err, "previs: --seconds: \"nan\" is not a number from 0.01 to 1e+06\n");
    r = run("bench --frames 0");
    expect_one_line_failure(r);
    EXPECT_EQ(r.err, "previs: --frames: \"0\" is not a whole number from 1 to 100000\n");
    r = run("bench --fixtures 2.5");
    expect_one_line_failure(r);
    EXPECT_EQ(r.err, "previs: --fixtures: \"2.5\" is not a whole number from 1 to 16384\n");
    // The earlier run's frames are untouched.
    EXPECT_EQ(names_in(out), (std::set<std::string>{"frame-00000.png", "frame-00099.png"}));
    EXPECT_EQ(read_text(out / "frame-00099.png"), "an earlier run's frame");
}

TEST_F(CueCliTest, ASizeThatCannotBeRenderedIsRefused) {
    const Outcome r = stills(dir() / "out", "--size 16384x16384x2");
    expect_one_line_failure(r);
    EXPECT_EQ(r.err, "previs: --size: expected WxH (each side 1 to 16384, e.g. 1280x720), got \"16384x16384x2\"\n");
    EXPECT_FALSE(fs::exists(dir() / "out"));
}

TEST(FrameSize, MemoryItNeedsAgainstWhatIsAvailable) {
    using previs::io::frame_memory_bytes, previs::io::frame_size_problem;
    EXPECT_EQ(frame_memory_bytes({1920, 1080}), 1920ull * 1080 * 79);
    EXPECT_EQ(frame_size_problem({1920, 1080}, 1ull << 30), "");
    EXPECT_EQ(frame_size_problem({16384, 16384}, 8ull << 30),
              "16384x16384 needs 19.8 GiB of memory for its buffers; 8.0 GiB are available");
    EXPECT_GT(previs::io::available_memory_bytes(), 0u);
}

TEST_F(CueCliTest, CamerasThatWouldShareFilesAreRefused) {
    std::ifstream in(demo_venue);
    nlohmann::json venue = nlohmann::json::parse(in);
    venue["cameras"] = nlohmann::json::parse(R"([
        {"name": "foh 2", "position": [0, -15, 4.2], "target": [0, 0.5, 1.6], "fov": 42},
        {"name": "foh/2", "position": [8, -7.5, 5], "target": [0, 0.5, 1.2], "fov": 50},
        {"name": "top", "position": [0, 0, 20], "target": [0, 0, 0], "fov": 40}])");
    write_text(dir() / "venue.json", venue.dump(2));
    // The venue's meshes, copied: a link out of the venue's folder is refused (the path rule).
    fs::copy(demo_venue.parent_path() / "meshes", dir() / "meshes", fs::copy_options::recursive);
    std::ifstream show_in(demo_show);
    nlohmann::json show = nlohmann::json::parse(show_in);
    show["venue"] = (dir() / "venue.json").string();
    const fs::path file = dir() / "show.json";
    write_text(file, show.dump(2));
    const fs::path out = dir() / "out";
    const std::string expected = "previs: " + file.string() +
                                 ": cameras \"foh 2\" and \"foh/2\" would write the same files (cue-N-foh_2.png); "
                                 "rename one\n";
    Outcome r = run("stills " + quote(file) + " --cue-file " + quote(cues_) + " --out " + quote(out) + " " + size);
    expect_one_line_failure(r);
    EXPECT_EQ(r.err, expected);
    r = run("stills " + quote(file) + " --cue-file " + quote(cues_) + " --out " + quote(out) + " " + size +
            " --camera 'foh/2' --camera 'foh 2'");
    expect_one_line_failure(r);
    EXPECT_EQ(r.err,
              "previs: " + file.string() +
                  ": cameras \"foh/2\" and \"foh 2\" would write the same files (cue-N-foh_2.png); rename one\n");
    EXPECT_FALSE(fs::exists(out));
    // Cameras that do not collide still work.
    r = run("stills " + quote(file) + " --cue-file " + quote(cues_) + " --out " + quote(out) + " " + size +
            " --cues 1 --camera 'foh 2' --camera top");
    ASSERT_EQ(r.status, 0) << r;
    EXPECT_EQ(names_in(out),
              (std::set<std::string>{"contact-sheet.png", "cue-1-foh_2.png", "cue-1-top.png", "index.html"}));
}

// A full disk, played by a file-size limit (ulimit -f, SIGXFSZ ignored so that a write past it
// fails with EFBIG as it would with ENOSPC): the first failed still or frame stops the run with the
// one-line error, says how many were written, and leaves no torn or temporary file.
TEST_F(CueCliTest, AFullDiskStopsAtTheFirstFailedWrite) {
    const fs::path out = dir() / "out";
    fs::create_directories(out);
    // 2 blocks of 512 bytes: less than any 160x90 still.
    const std::string limit = "trap '' XFSZ; ulimit -f 2; exec";
    Outcome r =
        run_binary(binary,
                   "stills " + quote(demo_show) + " --cue-file " + quote(cues_) + " --out " + quote(out) + " " + size,
                   dir(), limit);
    expect_one_line_failure(r);
    const std::string first = (out / "cue-1-foh.png").string();
    EXPECT_EQ(r.err, "previs: " + first + ": cannot save: write: " + std::strerror(EFBIG) +
                         " (0 stills written before it; no index.html or contact sheet)\n");
    EXPECT_TRUE(names_in(out).empty()) << *names_in(out).begin();

    r = run_binary(binary,
                   "replay " + quote(demo_show) + " --cues " + quote(cues_) + " --out " + quote(out) + " " + size +
                       " --fps 10 --hold 0.25 --no-network",
                   dir(), limit);
    expect_one_line_failure(r);
    EXPECT_EQ(r.err, "previs: " + (out / "frame-00000.png").string() + ": cannot save: write: " + std::strerror(EFBIG) +
                         " (0 frames written before it)\n");
    EXPECT_TRUE(names_in(out).empty());

    for (const char* name : {"still.png", "still.jpg", "still.exr"}) {
        r = run_binary(binary, "render " + quote(demo_show) + " --out " + quote(out / name) + " " + size, dir(), limit);
        expect_one_line_failure(r);
        EXPECT_EQ(r.err, "previs: " + (out / name).string() + ": cannot save: write: " + std::strerror(EFBIG) + "\n");
        EXPECT_TRUE(names_in(out).empty()) << name;
    }
}

// ---------------------------------------------------------------------------------------------
// Presets

// The demo show with intensity preset 1 (fixture 101 at `level`), and cues 1 and 3 referring to
// it while cue 2 gives 101 its level by value: editing the preset changes the stills of cues 1
// and 3 and not cue 2's, byte for byte.
TEST_F(CueCliTest, EditingAPresetChangesTheStillsOfTheCuesThatReferToItAndOfNoOther) {
    fs::copy(source_dir / "venues/demo", dir() / "demo", fs::copy_options::recursive);
    const std::string show = read_text(demo_show);
    const auto with_preset = [&](const std::string& level) {
        const std::size_t end = show.rfind('}');
        write_text(dir() / "demo/show.json",
                   show.substr(0, end) +
                       R"(, "presets": [{"feature": "intensity", "number": 1, "fixtures": {"101": {"Dimmer": )" +
                       level + "}}}]}\n");
    };
    write_text(cues_, R"({"version": 1, "cues": [
        {"number": 1, "fade": 0, "fixtures": {"101": {"presets": {"intensity": 1}, "Gobo1": 0, "Color": [1, 1, 1]}}},
        {"number": 2, "fade": 0, "fixtures": {"101": {"Dimmer": 0.3}}},
        {"number": 3, "fade": 0, "fixtures": {"101": {"presets": {"intensity": 1}}}}]})");
    const auto stills_at = [&](const std::string& level, const fs::path& out) {
        with_preset(level);
        const Outcome r = run("stills " + quote(dir() / "demo/show.json") + " --cue-file " + quote(cues_) + " --out " +
                              quote(out) + " " + size + " --camera foh");
        EXPECT_EQ(r.status, 0) << r;
    };
    stills_at("1", dir() / "full");
    stills_at("0.1", dir() / "dim");
    EXPECT_NE(read_text(dir() / "full/cue-1-foh.png"), read_text(dir() / "dim/cue-1-foh.png"));
    EXPECT_EQ(read_text(dir() / "full/cue-2-foh.png"), read_text(dir() / "dim/cue-2-foh.png"));
    EXPECT_NE(read_text(dir() / "full/cue-3-foh.png"), read_text(dir() / "dim/cue-3-foh.png"));
    // Cue 3 refers to what cue 1 does: the same still.
    EXPECT_EQ(read_text(dir() / "dim/cue-1-foh.png"), read_text(dir() / "dim/cue-3-foh.png"));

    // A cue list that refers to a preset the show lacks: one line, nothing written.
    write_text(cues_, R"({"version": 1, "cues": [{"number": 1, "fixtures": {"101": {"presets": {"color": 4}}}}]})");
    const Outcome refused = run("stills " + quote(dir() / "demo/show.json") + " --cue-file " + quote(cues_) +
                                " --out " + quote(dir() / "none") + " " + size);
    expect_one_line_failure(refused);
    EXPECT_EQ(refused.err,
              "previs: " + cues_.string() + ": cues[0].fixtures.101.presets.color: no color preset 4 in the show\n");
}

}  // namespace
