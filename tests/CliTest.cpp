// The `previs` executable, run as a user runs it: exit status, stdout, stderr and the images it
// writes. Headless renders use EGL (llvmpipe without a GPU); the window test needs an X server
// and runs only under xvfb-run (PREVIS_XVFB set), as the cli_window ctest entry does.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <nlohmann/json.hpp>
#include <numeric>
#include <string>
#include <vector>

#include "cli_test_support.hpp"
#include "temp_dir_test.hpp"

namespace fs = std::filesystem;
using namespace previs::test;

namespace {

const fs::path source_dir = PREVIS_SOURCE_DIR;
const fs::path demo_show = source_dir / "venues/demo/show.json";
const fs::path demo_venue = source_dir / "venues/demo/venue.json";
// The real Vectorworks export (tests/data/exchange, SOURCES.md there).
const fs::path shared_mvr = source_dir / "tests/data/exchange/python-mvr-scene_objects.mvr";
const std::string binary = PREVIS_BINARY;

float mean(const std::vector<float>& v) {
    return v.empty() ? 0.0f : std::accumulate(v.begin(), v.end(), 0.0f) / float(v.size());
}

float median(std::vector<float> v) {
    if (v.empty()) return 0.0f;
    std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
    return v[v.size() / 2];
}

// Mean of the brightest `fraction` of the values.
float top_mean(std::vector<float> v, float fraction) {
    std::sort(v.begin(), v.end(), std::greater<>());
    const std::size_t n = std::max<std::size_t>(1, std::size_t(float(v.size()) * fraction));
    return std::accumulate(v.begin(), v.begin() + std::ptrdiff_t(n), 0.0f) / float(n);
}

float mean_abs_difference(const Picture& a, const Picture& b) {
    if (a.pixels.size() != b.pixels.size() || a.pixels.empty()) return -1.0f;
    double sum = 0.0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) sum += std::abs(a.pixels[i] - b.pixels[i]);
    return float(sum / double(a.pixels.size()));
}

class CliTest : public previs::test::TempDirTest {
protected:
    CliTest() : TempDirTest("previs-cli-") {}

    // Runs `previs ARGS` (ARGS already shell-quoted), capturing stdout, stderr and the status.
    Outcome run(const std::string& args) { return run_binary(binary, args, dir_); }

    // The demo show with an absolute venue path, written to DIR/NAME after `edit`.
    template <class Edit>
    fs::path demo_copy(const std::string& name, Edit edit) {
        std::ifstream in(demo_show);
        nlohmann::json show = nlohmann::json::parse(in);
        show["venue"] = demo_venue.string();
        edit(show);
        const fs::path file = dir_ / name;
        write_text(file, show.dump(2));
        return file;
    }

    // A failing command: non-zero exit, exactly one line on stderr, "previs: ...", no output file.
    void expect_one_line_failure(const Outcome& r, const fs::path& out_file = {}) {
        EXPECT_NE(r.status, 0) << r;
        EXPECT_NE(r.status, -1) << "did not exit normally (crashed?)\n" << r;
        EXPECT_EQ(r.err.rfind("previs: ", 0), 0u) << r;
        EXPECT_EQ(count_lines(r.err), 1u) << r;
        EXPECT_TRUE(!r.err.empty() && r.err.back() == '\n') << r;
        if (!out_file.empty()) {
            EXPECT_FALSE(fs::exists(out_file)) << out_file << " was written";
        }
    }
};

std::string render_args(const fs::path& show, const fs::path& out, const std::string& extra = "") {
    return "render " + quote(show) + " --size 320x180 --out " + quote(out) + (extra.empty() ? "" : " " + extra);
}

// ---------------------------------------------------------------------------------------------
// Renders

TEST_F(CliTest, RenderDemoShowsTheRigsLight) {
    const fs::path lit_file = dir() / "lit.png";
    const Outcome lit_run = run(render_args(demo_show, lit_file));
    ASSERT_EQ(lit_run.status, 0) << lit_run;
    EXPECT_EQ(lit_run.err, "") << lit_run;
    const Picture lit = read_picture(lit_file);
    EXPECT_EQ(lit.width, 320);
    EXPECT_EQ(lit.height, 180);
    ASSERT_GE(lit.channels, 3);
    EXPECT_EQ(lit.format, OIIO::TypeDesc::UINT8);

    const std::vector<float> b = lit.brightness();
    const float lit_median = median(b);
    const float lit_top = top_mean(b, 0.02f);
    EXPECT_GT(lit_top, 4.0f * lit_median + 0.1f) << "top 2% " << lit_top << ", median " << lit_median;

    // The same show with every fixture dark: only the house light remains.
    const fs::path dark_show = demo_copy("dark.json", [](nlohmann::json& show) {
        for (auto& fixture : show["rig"]["fixtures"]) fixture["look"]["dimmer"] = 0;
    });
    const fs::path dark_file = dir() / "dark.png";
    const Outcome dark_run = run(render_args(dark_show, dark_file));
    ASSERT_EQ(dark_run.status, 0) << dark_run;
    const Picture dark = read_picture(dark_file);
    ASSERT_EQ(dark.pixels.size(), lit.pixels.size());
    const std::vector<float> db = dark.brightness();
    const float dark_top = top_mean(db, 0.02f);
    EXPECT_LT(dark_top, 0.5f * lit_top) << "dark top 2% " << dark_top << ", lit " << lit_top;
    EXPECT_LT(mean(db), 0.75f * mean(b)) << "dark mean " << mean(db) << ", lit " << mean(b);
    // Lights only add light: nowhere is the dark picture noticeably brighter.
    std::size_t brighter = 0;
    for (std::size_t i = 0; i < b.size(); ++i) brighter += db[i] > b[i] + 2.0f / 255.0f;
    EXPECT_LT(brighter, b.size() / 100) << brighter << " pixels brighter without the fixtures";
}

TEST_F(CliTest, RenderIsRepeatable) {
    const fs::path a = dir() / "a.png", b = dir() / "b.png";
    ASSERT_EQ(run(render_args(demo_show, a)).status, 0);
    ASSERT_EQ(run(render_args(demo_show, b)).status, 0);
    EXPECT_EQ(read_text(a), read_text(b));
}

TEST_F(CliTest, DebugViewsProduceImages) {
    const fs::path lit_file = dir() / "lit.png";
    ASSERT_EQ(run(render_args(demo_show, lit_file)).status, 0);
    const Picture lit = read_picture(lit_file);
    for (const std::string view : {"uv", "gobo", "clip"}) {
        SCOPED_TRACE("--view " + view);
        const fs::path file = dir() / (view + ".png");
        const Outcome r = run(render_args(demo_show, file, "--view " + view));
        ASSERT_EQ(r.status, 0) << r;
        const Picture pic = read_picture(file);
        EXPECT_EQ(pic.width, 320);
        EXPECT_EQ(pic.height, 180);
        const auto [lo, hi] = std::minmax_element(pic.pixels.begin(), pic.pixels.end());
        EXPECT_GT(*hi - *lo, 0.5f) << "a flat image";
        EXPECT_GT(mean_abs_difference(pic, lit), 0.005f) << "the same picture as the lit view";
    }
}

TEST_F(CliTest, RenderWithTheSideCamera) {
    const fs::path foh_file = dir() / "foh.png", side_file = dir() / "side.png";
    ASSERT_EQ(run(render_args(demo_show, foh_file)).status, 0);
    const Outcome r = run(render_args(demo_show, side_file, "--camera side"));
    ASSERT_EQ(r.status, 0) << r;
    const Picture foh = read_picture(foh_file), side = read_picture(side_file);
    EXPECT_EQ(side.width, 320);
    EXPECT_EQ(side.height, 180);
    EXPECT_GT(mean_abs_difference(foh, side), 0.02f) << "the side camera shows the foh picture";
}

TEST_F(CliTest, RenderToExrStaysLinear) {
    const fs::path file = dir() / "lit.exr";
    const Outcome r = run(render_args(demo_show, file));
    ASSERT_EQ(r.status, 0) << r;
    const Picture pic = read_picture(file);
    EXPECT_EQ(pic.width, 320);
    EXPECT_EQ(pic.height, 180);
    ASSERT_GE(pic.channels, 3);
    EXPECT_EQ(pic.format, OIIO::TypeDesc::HALF);
    const float hi = *std::max_element(pic.pixels.begin(), pic.pixels.end());
    EXPECT_GT(hi, 1.0f) << "lit highlights are clipped to display white in the EXR";
    for (float v : pic.pixels) ASSERT_TRUE(std::isfinite(v) && v >= 0.0f) << v;
}

// --ev replaces the show's exposure: one stop more is exactly half the light in the linear EXR
// (a half float halves exactly while it stays a normal number), and the show's own EV gives the
// show's own picture.
TEST_F(CliTest, EvReplacesTheShowsExposure) {
    const fs::path ev6 = dir() / "ev6.exr", ev7 = dir() / "ev7.exr";
    ASSERT_EQ(run(render_args(demo_show, ev6, "--ev 6")).status, 0);
    ASSERT_EQ(run(render_args(demo_show, ev7, "--ev 7")).status, 0);
    const Picture a = read_picture(ev6), b = read_picture(ev7);
    ASSERT_EQ(a.pixels.size(), b.pixels.size());
    std::size_t compared = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        if (a.pixels[i] < 0x1p-13f) continue;  // half of it would be a subnormal half
        ASSERT_EQ(b.pixels[i], a.pixels[i] / 2.0f) << i;
        ++compared;
    }
    EXPECT_GT(compared, a.pixels.size() / 2);
    EXPECT_GT(*std::max_element(a.pixels.begin(), a.pixels.end()), 1.0f);

    const fs::path own = dir() / "own.png", six = dir() / "six.png", eight = dir() / "eight.png";
    ASSERT_EQ(nlohmann::json::parse(read_text(demo_show))["exposure_ev100"], 6);
    ASSERT_EQ(run(render_args(demo_show, own)).status, 0);
    ASSERT_EQ(run(render_args(demo_show, six, "--ev 6")).status, 0);
    ASSERT_EQ(run(render_args(demo_show, eight, "--ev 8")).status, 0);
    EXPECT_EQ(read_text(six), read_text(own));
    EXPECT_LT(mean(read_picture(eight).brightness()), 0.7f * mean(read_picture(own).brightness()));
}

// ---------------------------------------------------------------------------------------------
// MVR scenes open as shows; a show exports as one

// The 72 pendants of the shared MVR, dark as a plot opens (its stills without a cue list are that
// look), then lit by a cue list beside it:
// `render` and `stills` take the MVR as they take a show, from its three framing cameras, and
// each says once what the pendants' GDTF lost in the import (its first loss of three).
TEST_F(CliTest, AnMvrRendersAndGivesStillsAsAShowDoes) {
    const fs::path scene = dir() / "scene.mvr";
    fs::copy_file(shared_mvr, scene);
    const fs::path dark_file = dir() / "dark.png";
    const Outcome dark = run(render_args(scene, dark_file));
    ASSERT_EQ(dark.status, 0) << dark;
    const std::string losses =
        "previs: type \"Custom@Light Instr Light Source Pendant 44deg\" (scene.mvr/Custom@Light Instr Light Source "
        "Pendant 44deg.gdtf): the lamp's colour temperature (white light drawn) (1): 6000.000000 K; and 2 more "
        "(--verbose lists them)\n";
    EXPECT_EQ(dark.err, losses) << dark;
    const Picture dark_picture = read_picture(dark_file);
    EXPECT_EQ(dark_picture.width, 320);
    EXPECT_GT(mean(dark_picture.brightness()), 0.01f) << "the house light shows the room";

    // Alone, with no cue list, its stills are its look from each camera: foh's is render's picture.
    const fs::path looks = dir() / "looks";
    const Outcome look = run("stills " + quote(scene) + " --size 320x180 --out " + quote(looks));
    ASSERT_EQ(look.status, 0) << look;
    EXPECT_EQ(look.out, looks.string() + ": 3 stills (the show's look x 3 cameras), index.html, contact-sheet.png\n");
    EXPECT_TRUE(read_picture(looks / "look-foh.png").pixels == dark_picture.pixels);
    for (const char* camera : {"top", "side"})
        EXPECT_TRUE(fs::exists(looks / ("look-" + std::string(camera) + ".png")));

    std::string cue = R"({"version": 1, "cues": [{"number": "1", "fade": 0, "fixtures": {)";
    for (int n = 1; n <= 72; ++n) cue += (n > 1 ? ", " : "") + ("\"" + std::to_string(n) + "\": {\"Dimmer\": 1}");
    write_text(dir() / "scene.cues.json", cue + "}}]}");
    const fs::path out = dir() / "stills";
    const Outcome stills = run("stills " + quote(scene) + " --size 320x180 --out " + quote(out));
    ASSERT_EQ(stills.status, 0) << stills;
    EXPECT_EQ(stills.err, losses) << stills;
    for (const char* camera : {"foh", "top", "side"})
        EXPECT_TRUE(fs::exists(out / ("cue-1-" + std::string(camera) + ".png"))) << camera;
    // foh is the first camera, as render's default: the lit pendants add light to the room.
    const std::vector<float> lit = read_picture(out / "cue-1-foh.png").brightness();
    const std::vector<float> unlit = dark_picture.brightness();
    EXPECT_GT(mean(lit), 1.5f * mean(unlit)) << "lit " << mean(lit) << ", dark " << mean(unlit);
}

TEST_F(CliTest, ExportMvrWritesTheDemoAsAnMvrThatRenders) {
    const fs::path mvr = dir() / "demo.mvr";
    const Outcome exported = run("export-mvr " + quote(demo_show) + " --out " + quote(mvr));
    ASSERT_EQ(exported.status, 0) << exported;
    EXPECT_EQ(exported.out, mvr.string() + ": 27 fixtures of 5 types, 19 venue objects\n") << exported;
    const fs::path picture = dir() / "demo-mvr.png";
    const Outcome rendered = run(render_args(mvr, picture));
    ASSERT_EQ(rendered.status, 0) << rendered;
    EXPECT_EQ(read_picture(picture).width, 320);

    const Outcome refused = run("export-mvr " + quote(demo_show) + " --out " + quote(dir() / "demo.json"));
    expect_one_line_failure(refused, dir() / "demo.json");
    EXPECT_EQ(refused.err, "previs: --out: " + (dir() / "demo.json").string() + " is not named .mvr\n");
}

// ---------------------------------------------------------------------------------------------
// Bad input: one line on stderr, non-zero exit, no output

TEST_F(CliTest, MissingShowFile) {
    const fs::path show = dir() / "missing.json", out = dir() / "out.png";
    const Outcome r = run(render_args(show, out));
    expect_one_line_failure(r, out);
    EXPECT_NE(r.err.find(show.string()), std::string::npos) << r;
    EXPECT_NE(r.err.find("cannot open file"), std::string::npos) << r;
}

TEST_F(CliTest, MalformedJson) {
    const fs::path show = dir() / "show.json", out = dir() / "out.png";
    write_text(show, "{\n  \"venue\": \"" + demo_venue.string() + "\"\n  \"house_lux\": 3\n}\n");
    const Outcome r = run(render_args(show, out));
    expect_one_line_failure(r, out);
    EXPECT_NE(r.err.find(show.string() + ":3:"), std::string::npos) << r;
    EXPECT_NE(r.err.find("malformed JSON"), std::string::npos) << r;
}

TEST_F(CliTest, UnknownGobo) {
    const fs::path show =
        demo_copy("show.json", [](nlohmann::json& s) { s["rig"]["fixtures"][1]["look"]["gobo1"] = "Nosuch"; });
    const fs::path out = dir() / "out.png";
    const Outcome r = run(render_args(show, out));
    expect_one_line_failure(r, out);
    EXPECT_NE(r.err.find("rig.fixtures[1].look.gobo1: unknown slot \"Nosuch\" of the first gobo wheel"),
              std::string::npos)
        << r;
}

TEST_F(CliTest, ZoomOutOfRange) {
    const fs::path show =
        demo_copy("show.json", [](nlohmann::json& s) { s["rig"]["fixtures"][0]["look"]["zoom"] = 190; });
    const fs::path out = dir() / "out.png";
    const Outcome r = run(render_args(show, out));
    expect_one_line_failure(r, out);
    EXPECT_NE(r.err.find("rig.fixtures[0].look.zoom: 190 is out of range [16, 16]"), std::string::npos) << r;
}

// A show written when there were plain spots: one line saying how to hang them as fixtures.
TEST_F(CliTest, PlainSpotsAreRefused) {
    const fs::path show = demo_copy("show.json", [](nlohmann::json& s) {
        s["spots"] = nlohmann::json::parse(R"([{"name": "FOH 1", "position": [-5.25, -1.5, 6.2], "gobo": "star"}])");
    });
    const fs::path out = dir() / "out.png";
    const Outcome r = run(render_args(show, out));
    expect_one_line_failure(r, out);
    EXPECT_EQ(r.err, "previs: " + show.string() +
                         ": spots: plain spots are gone: hang each as a fixture of type \"fixed_profile\" in "
                         "rig.fixtures (see docs/show-format.md, \"From spots to fixtures\")\n");
}

// The demo's 27 fixtures and 16,358 dark LED PARs: one light past the limit (docs/show-format.md,
// "Limits"), refused with one line before anything is drawn.
TEST_F(CliTest, MoreLightsThanTheLimitAreRefused) {
    const fs::path show = demo_copy("show.json", [](nlohmann::json& s) {
        s["rig"]["fixture_types"]["par"] = "led_par";
        for (int i = 0; i < 16358; ++i)
            s["rig"]["fixtures"].push_back({{"number", 1000 + i},
                                            {"name", "PAR " + std::to_string(i + 1)},
                                            {"type", "par"},
                                            {"universe", 10 + i / 128},
                                            {"address", 1 + 4 * (i % 128)},
                                            {"position", {0, 0, 20}}});
    });
    const fs::path out = dir() / "out.png";
    const Outcome r = run(render_args(show, out));
    expect_one_line_failure(r, out);
    EXPECT_EQ(r.err,
              "previs: " + show.string() + ": rig.fixtures: 16385 lights, more than the 16384 a show may have\n");
}

TEST_F(CliTest, UnknownCameraListsTheCameras) {
    const fs::path out = dir() / "out.png";
    const Outcome r = run(render_args(demo_show, out, "--camera balcony"));
    expect_one_line_failure(r, out);
    EXPECT_NE(r.err.find("unknown camera \"balcony\""), std::string::npos) << r;
    EXPECT_NE(r.err.find("foh, side, top"), std::string::npos) << r;
}

TEST_F(CliTest, BadSize) {
    const fs::path out = dir() / "out.png";
    const Outcome r = run("render " + quote(demo_show) + " --size 320by180 --out " + quote(out));
    expect_one_line_failure(r, out);
    EXPECT_NE(r.err.find("--size"), std::string::npos) << r;
    EXPECT_NE(r.err.find("320by180"), std::string::npos) << r;
}

TEST_F(CliTest, ZeroSize) {
    const fs::path out = dir() / "out.png";
    const Outcome r = run("render " + quote(demo_show) + " --size 0x180 --out " + quote(out));
    expect_one_line_failure(r, out);
    EXPECT_NE(r.err.find("0x180"), std::string::npos) << r;
}

TEST_F(CliTest, UnknownView) {
    const fs::path out = dir() / "out.png";
    const Outcome r = run(render_args(demo_show, out, "--view sideways"));
    expect_one_line_failure(r, out);
    EXPECT_NE(r.err.find("sideways"), std::string::npos) << r;
}

// --ev is checked with the other options, before anything is read or written.
TEST_F(CliTest, EvOutOfRange) {
    const fs::path out = dir() / "out.png";
    for (const std::string bad : {"31", "nan", "6x"}) {
        const Outcome r = run(render_args(demo_show, out, "--ev " + quote(bad)));
        expect_one_line_failure(r, out);
        EXPECT_EQ(r.err, "previs: --ev: \"" + bad + "\" is not a number from -10 to 30\n") << r;
    }
    const fs::path stills = dir() / "stills";
    const Outcome r = run("stills " + quote(demo_show) + " --out " + quote(stills) + " --ev 40");
    expect_one_line_failure(r, stills);
    EXPECT_EQ(r.err, "previs: --ev: \"40\" is not a number from -10 to 30\n") << r;
    for (const char* command : {"replay --out x", "serve --frames 1"}) {
        const Outcome e = run(std::string(command) + " --ev -11");
        expect_one_line_failure(e);
        EXPECT_EQ(e.err, "previs: --ev: \"-11\" is not a number from -10 to 30\n") << e;
    }
}

// --haze is checked with the other options on every command that takes it, before anything is
// read or written.
TEST_F(CliTest, HazeOutOfRange) {
    const fs::path out = dir() / "out";
    const std::string commands[] = {
        render_args(demo_show, out.string() + ".png"),
        "stills " + quote(demo_show) + " --out " + quote(out),
        "replay " + quote(demo_show) + " --out " + quote(out),
        "bench --frames 1",
    };
    for (const std::string& command : commands)
        for (const std::string bad : {"nan", "-1", "101", "x"}) {
            SCOPED_TRACE(command + " --haze " + bad);
            const Outcome r = run(command + " --haze " + quote(bad));
            expect_one_line_failure(r);
            EXPECT_EQ(r.err, "previs: --haze: \"" + bad + "\" is not a number from 0 to 100\n") << r;
            EXPECT_EQ(r.out, "") << r;
            EXPECT_FALSE(fs::exists(out.string() + ".png"));
            EXPECT_FALSE(fs::exists(out));
        }
}

// --haze 0 is clear air: the picture of a show without haze, byte for byte.
TEST_F(CliTest, HazeZeroRendersClearAir) {
    // The demo without its atmosphere: a show from before haze.
    const fs::path clear_show = demo_copy("clear.json", [](nlohmann::json& show) { show.erase("atmosphere"); });
    const fs::path clear = dir() / "clear.png", zero = dir() / "zero.png";
    ASSERT_EQ(run(render_args(clear_show, clear)).status, 0);
    const Outcome r = run(render_args(demo_show, zero, "--haze 0"));
    ASSERT_EQ(r.status, 0) << r;
    EXPECT_EQ(read_text(zero), read_text(clear));
}

// The haze view: only the light the haze scatters, a picture of the asked size.
TEST_F(CliTest, HazeViewIsAccepted) {
    const fs::path file = dir() / "haze.png";
    const Outcome r = run(render_args(demo_show, file, "--view haze --haze 30"));
    ASSERT_EQ(r.status, 0) << r;
    EXPECT_EQ(r.err, "") << r;
    const Picture pic = read_picture(file);
    EXPECT_EQ(pic.width, 320);
    EXPECT_EQ(pic.height, 180);
}

// --haze reaches the frames the bench draws: what it reports is the air the renderer was given.
TEST_F(CliTest, BenchDrawsInTheHazeAskedFor) {
    for (const char* extra : {"", " --fixtures 4"}) {
        SCOPED_TRACE(extra);
        const Outcome r = run(std::string("bench --frames 1 --size 160x90 --haze 30") + extra);
        ASSERT_EQ(r.status, 0) << r;
        EXPECT_NE(r.out.find(", haze 30 %, 160x90, 1 frames\n"), std::string::npos) << r;
    }
    const Outcome r = run("bench --frames 1 --size 160x90 --haze 12.5 --no-shadows");
    ASSERT_EQ(r.status, 0) << r;
    EXPECT_NE(r.out.find(", shadows off, haze 12.5 %, 160x90, 1 frames\n"), std::string::npos) << r;
}

// The bench's first line names the air: the show's for the demo, clear for the generated rig unless
// --haze asks (the demo's 10 % used to go with the generated rig unseen).
TEST_F(CliTest, BenchSaysItsAirFirst) {
    const std::pair<const char*, const char*> cases[] = {
        {"", "air: 10 % haze (the show's and its hazers')\n"},
        {" --fixtures 4", "air: clear (the generated rig's; --haze P for haze)\n"},
        {" --fixtures 4 --haze 20", "air: 20 % haze (--haze)\n"},
    };
    for (const auto& [extra, first] : cases) {
        SCOPED_TRACE(extra);
        const Outcome r = run(std::string("bench --frames 1 --size 160x90") + extra);
        ASSERT_EQ(r.status, 0) << r;
        EXPECT_EQ(r.out.substr(0, r.out.find('\n') + 1), first) << r;
    }
}

// --cells makes each generated fixture a bar of C cells: C spots a fixture, counted as lights.
TEST_F(CliTest, BenchCellsAreLights) {
    const Outcome r = run("bench --frames 1 --size 160x90 --fixtures 3 --cells 4");
    ASSERT_EQ(r.status, 0) << r;
    EXPECT_NE(r.out.find(", 12 spots (generated, spread: 3 fixtures of 4 cells), "), std::string::npos) << r;
    const Outcome alone = run("bench --frames 1 --cells 4");
    expect_one_line_failure(alone);
    EXPECT_EQ(alone.err, "previs: bench: --cells needs --fixtures\n") << alone;
    const Outcome many = run("bench --frames 1 --fixtures 1025 --cells 16");
    expect_one_line_failure(many);
    EXPECT_EQ(many.err,
              "previs: bench: --fixtures 1025 --cells 16: 16400 lights, more than the 16384 a show may have\n")
        << many;
}

// The window's replay has the haze of its Stage panel; --haze is for the image sequences.
TEST_F(CliTest, HazeIsRefusedForTheWindowsReplay) {
    const Outcome r = run("replay " + quote(demo_show) + " --haze 30");
    expect_one_line_failure(r);
    EXPECT_EQ(r.err, "previs: --haze: only with --out (in the window the Stage panel sets the haze)\n") << r;
}

TEST_F(CliTest, UnsupportedOutputExtension) {
    const fs::path out = dir() / "out.bmp";
    const Outcome r = run(render_args(demo_show, out));
    expect_one_line_failure(r, out);
    EXPECT_NE(r.err.find("unsupported image extension \".bmp\""), std::string::npos) << r;
}

TEST_F(CliTest, UnknownFixtureForTheDebugViews) {
    const fs::path out = dir() / "out.png";
    const Outcome r = run(render_args(demo_show, out, "--view gobo --spot 'FOH 99'"));
    expect_one_line_failure(r, out);
    EXPECT_EQ(r.err, "previs: " + demo_show.string() + ": unknown fixture \"FOH 99\"\n") << r;
}

TEST_F(CliTest, ScreenshotNeedsFrames) {
    const fs::path out = dir() / "shot.png";
    const Outcome r = run(quote(demo_show) + " --screenshot " + quote(out));
    expect_one_line_failure(r, out);
    EXPECT_NE(r.err.find("--frames"), std::string::npos) << r;
}

// ---------------------------------------------------------------------------------------------
// Help and GL info

TEST_F(CliTest, Help) {
    const Outcome r = run("--help");
    EXPECT_EQ(r.status, 0) << r;
    EXPECT_NE(r.out.find("Usage:"), std::string::npos) << r;
    EXPECT_NE(r.out.find("render"), std::string::npos) << r;
    EXPECT_NE(r.out.find("--gl-info"), std::string::npos) << r;
}

TEST_F(CliTest, RenderHelp) {
    const Outcome r = run("render --help");
    EXPECT_EQ(r.status, 0) << r;
    EXPECT_NE(r.out.find("Usage:"), std::string::npos) << r;
    for (const char* option : {"--out", "--size", "--camera", "--view", "--haze"})
        EXPECT_NE(r.out.find(option), std::string::npos) << option << "\n" << r;
    EXPECT_NE(r.out.find("{lit,uv,gobo,clip,haze}"), std::string::npos) << r;
    EXPECT_NE(r.out.find("haze: only the light the haze scatters towards the camera, exposed as lit"),
              std::string::npos)
        << r;
}

TEST_F(CliTest, GlInfo) {
    const Outcome r = run("--gl-info");
    ASSERT_EQ(r.status, 0) << r;
    std::vector<std::string> lines;
    for (std::size_t start = 0; start < r.out.size();) {
        std::size_t end = r.out.find('\n', start);
        if (end == std::string::npos) end = r.out.size();
        lines.push_back(r.out.substr(start, end - start));
        start = end + 1;
    }
    const auto line = [&](const std::string& key) -> std::string {
        for (const std::string& l : lines)
            if (l.rfind(key, 0) == 0) return l.substr(key.size());
        return {};
    };
    EXPECT_FALSE(line("vendor:").empty()) << r;
    EXPECT_FALSE(line("renderer:").empty()) << r;
    const std::string version = line("version:");
    int major = 0, minor = 0;
    ASSERT_EQ(std::sscanf(version.c_str(), " %d.%d", &major, &minor), 2) << r;
    EXPECT_TRUE(major > 4 || (major == 4 && minor >= 5)) << "OpenGL " << major << "." << minor << "\n" << r;
}

// ---------------------------------------------------------------------------------------------
// The window (X server needed)

class CliWindowTest : public CliTest {};

TEST_F(CliWindowTest, ThreeFramesAndAScreenshot) {
    if (!std::getenv("PREVIS_XVFB"))
        GTEST_SKIP() << "needs an X server: set PREVIS_XVFB and run under xvfb-run (ctest -R cli_window)";
    const fs::path shot = dir() / "shot.png";
    const Outcome r = run(quote(demo_show) + " --frames 3 --screenshot " + quote(shot));
    ASSERT_EQ(r.status, 0) << r;
    const Picture pic = read_picture(shot);
    EXPECT_EQ(pic.width, 1280);
    EXPECT_EQ(pic.height, 720);
    ASSERT_FALSE(pic.pixels.empty());
    const float hi = *std::max_element(pic.pixels.begin(), pic.pixels.end());
    EXPECT_GT(hi, 0.2f) << "the screenshot is black";
    EXPECT_GT(mean(pic.brightness()), 0.01f) << "the screenshot is almost black";
}

// A cue list autosaved after its last save: the window opens offering to recover it (a modal,
// which ImGui 1.86 asserted on when other windows followed it) and leaves the autosave alone.
TEST_F(CliWindowTest, OffersANewerAutosave) {
    if (!std::getenv("PREVIS_XVFB"))
        GTEST_SKIP() << "needs an X server: set PREVIS_XVFB and run under xvfb-run (ctest -R cli_window)";
    const fs::path venue = dir() / "demo";
    fs::copy(fs::path(demo_show).parent_path(), venue, fs::copy_options::recursive);
    fs::copy_file(venue / "cues.json", venue / "cues.json.autosave");
    fs::last_write_time(venue / "cues.json.autosave",
                        fs::last_write_time(venue / "cues.json") + std::chrono::seconds(5));
    const fs::path shot = dir() / "shot.png";
    const Outcome r =
        run(quote((venue / "show.json").string()) + " --no-network --frames 3 --screenshot " + quote(shot));
    ASSERT_EQ(r.status, 0) << r;
    EXPECT_TRUE(fs::exists(shot));
    EXPECT_TRUE(fs::exists(venue / "cues.json.autosave"));
}

// A show and a cue list both autosaved after their last save: the show's recovery is offered
// first and the cue list's after it (two modals at once made ImGui 1.86 assert), and the window
// leaves both autosaves alone until the designer chooses.
TEST_F(CliWindowTest, OffersANewerShowAutosaveBeforeTheCueLists) {
    if (!std::getenv("PREVIS_XVFB"))
        GTEST_SKIP() << "needs an X server: set PREVIS_XVFB and run under xvfb-run (ctest -R cli_window)";
    const fs::path venue = dir() / "demo";
    fs::copy(fs::path(demo_show).parent_path(), venue, fs::copy_options::recursive);
    for (const char* file : {"show.json", "cues.json"}) {
        const fs::path autosave = venue / (std::string(file) + ".autosave");
        fs::copy_file(venue / file, autosave);
        fs::last_write_time(autosave, fs::last_write_time(venue / file) + std::chrono::seconds(5));
    }
    const fs::path shot = dir() / "shot.png";
    const Outcome r =
        run(quote((venue / "show.json").string()) + " --no-network --frames 3 --screenshot " + quote(shot));
    ASSERT_EQ(r.status, 0) << r;
    EXPECT_TRUE(fs::exists(shot));
    EXPECT_EQ(read_text(venue / "show.json.autosave"), read_text(venue / "show.json"));
    EXPECT_TRUE(fs::exists(venue / "cues.json.autosave"));
}

// A designer builds a rig from nothing in the window: four LED PARs patched, selected and hung on
// the front truss (a hang undone and redone), the show saved; opened again, it saves the same
// bytes. The window's command line drives the same rig edits and saves as the Patch panel.
TEST_F(CliWindowTest, BuildsARigSavesAndReopensIt) {
    if (!std::getenv("PREVIS_XVFB"))
        GTEST_SKIP() << "needs an X server: set PREVIS_XVFB and run under xvfb-run (ctest -R cli_window)";
    const fs::path venue = dir() / "empty";
    fs::create_directories(venue);
    fs::copy(source_dir / "venues/demo/venue.json", venue / "venue.json");
    fs::copy(source_dir / "venues/demo/meshes", venue / "meshes", fs::copy_options::recursive);
    const fs::path show = venue / "show.json";
    write_text(show, R"({"venue": "venue.json"})");
    const fs::path shot = dir() / "built.png";
    const Outcome built = run(quote(show.string()) +
                              " --no-network --command \"patch led_par 4\" --command \"select 1-4\""
                              " --command \"hang -3,-1.5,6.4 3,-1.5,6.4\" --command undo --command redo"
                              " --command save --frames 16 --screenshot " +
                              quote(shot));
    ASSERT_EQ(built.status, 0) << built;
    EXPECT_NE(built.out.find("command \"save\": saved show.json and show.cues.json"), std::string::npos) << built;
    const std::string saved = read_text(show);
    const nlohmann::json json = nlohmann::json::parse(saved);
    EXPECT_EQ(json["rig"]["fixture_types"], nlohmann::json::parse(R"({"led_par": "led_par"})"));
    const nlohmann::json& fixtures = json["rig"]["fixtures"];
    ASSERT_EQ(fixtures.size(), 4u) << saved;
    // Evenly along the 6 m line, at (k + 0.5) / 4; the 0.3 m body's base against the truss.
    const float xs[] = {-2.25f, -0.75f, 0.75f, 2.25f};
    for (std::size_t k = 0; k < 4; ++k) {
        EXPECT_EQ(fixtures[k]["number"], int(k) + 1);
        EXPECT_EQ(fixtures[k]["address"], int(k) * 4 + 1);
        EXPECT_EQ(fixtures[k]["position"], nlohmann::json::array({xs[k], -1.5, 6.25})) << k;
    }
    EXPECT_TRUE(fs::exists(shot));

    const Outcome reopened = run(quote(show.string()) + " --no-network --command save --frames 3 --screenshot " +
                                 quote(dir() / "reopened.png"));
    ASSERT_EQ(reopened.status, 0) << reopened;
    EXPECT_EQ(read_text(show), saved);
}

// An MVR opened in the window saves as a show beside it (never over the MVR), which names it as
// its venue and the GDTF inside it as its type.
TEST_F(CliWindowTest, AnOpenedMvrSavesAsAShowBesideIt) {
    if (!std::getenv("PREVIS_XVFB"))
        GTEST_SKIP() << "needs an X server: set PREVIS_XVFB and run under xvfb-run (ctest -R cli_window)";
    const fs::path scene = dir() / "scene.mvr";
    fs::copy_file(shared_mvr, scene);
    const Outcome r = run(quote(scene) + " --no-network --command save --frames 3");
    ASSERT_EQ(r.status, 0) << r;
    EXPECT_NE(r.out.find("command \"save\": saved scene.json and scene.cues.json"), std::string::npos) << r;
    EXPECT_EQ(read_text(scene), read_text(shared_mvr));
    const nlohmann::json json = nlohmann::json::parse(read_text(dir() / "scene.json"));
    EXPECT_EQ(json["venue"], "scene.mvr");
    EXPECT_EQ(json["rig"]["fixtures"].size(), 72u);
}

// The demo with the MVR's pendants imported (numbered after the demo's fixtures, patched in its
// gaps), saved, and exported as an MVR holding both.
TEST_F(CliWindowTest, ImportsAnMvrIntoTheDemoAndExportsIt) {
    if (!std::getenv("PREVIS_XVFB"))
        GTEST_SKIP() << "needs an X server: set PREVIS_XVFB and run under xvfb-run (ctest -R cli_window)";
    const fs::path venue = dir() / "demo";
    fs::copy(fs::path(demo_show).parent_path(), venue, fs::copy_options::recursive);
    fs::copy_file(shared_mvr, venue / "scene.mvr");
    const Outcome r = run(quote((venue / "show.json").string()) +
                          " --no-network --command \"import scene.mvr\" --command save --command \"export both.mvr\""
                          " --frames 8");
    ASSERT_EQ(r.status, 0) << r;
    EXPECT_NE(r.out.find("command \"import scene.mvr\": imported 72 fixtures and 28 venue objects from scene.mvr"),
              std::string::npos)
        << r;
    EXPECT_NE(r.out.find("command \"export both.mvr\": exported both.mvr"), std::string::npos) << r;
    const nlohmann::json json = nlohmann::json::parse(read_text(venue / "show.json"));
    ASSERT_EQ(json["rig"]["fixtures"].size(), 27u + 72u);
    EXPECT_EQ(json["rig"]["fixtures"][27]["number"], 302);  // after the demo's hazer, 301
    const Outcome rendered = run(render_args(venue / "both.mvr", dir() / "both.png"));
    ASSERT_EQ(rendered.status, 0) << rendered;
}

// Keys pressed and released faster than a frame (xdotool sends each press and release at once,
// the demo's frames take longer on llvmpipe): every one reaches the window's command line, in
// order, with a typo mended by Backspace. ctrl+L puts the focus in the command line; ctrl+Q
// closes the window; each line typed is reported on stdout as a --command line is.
TEST_F(CliWindowTest, KeysShorterThanAFrameReachTheCommandLine) {
    if (!std::getenv("PREVIS_XVFB"))
        GTEST_SKIP() << "needs an X server: set PREVIS_XVFB and run under xvfb-run (ctest -R cli_window)";
    const fs::path venue = dir() / "demo";
    fs::copy(fs::path(demo_show).parent_path(), venue, fs::copy_options::recursive);
    // The guard ends a window that never shows or never closes; it times nothing the test checks.
    const fs::path script = dir() / "type.sh";
    write_text(script, "set -e\n" + quote(binary) + " " + quote(venue / "show.json") +
                           " --no-network &\n"
                           "previs=$!\n"
                           "window=$(xdotool search --sync --onlyvisible --name '^previs - show.json$')\n"
                           "xdotool windowfocus --sync \"$window\"\n"
                           "xdotool key --delay 0 ctrl+l\n"
                           "xdotool type --delay 0 'selecx'\n"
                           "xdotool key --delay 0 BackSpace\n"
                           "xdotool type --delay 0 't 101-104'\n"
                           "xdotool key --delay 0 Return\n"
                           "xdotool type --delay 0 'select 201'\n"
                           "xdotool key --delay 0 Return ctrl+q\n"
                           "wait $previs\n");
    const Outcome r = run_binary("timeout", "60 sh " + quote(script), dir());
    ASSERT_EQ(r.status, 0) << r;
    EXPECT_EQ(r.out,
              "network off\n"
              "command \"select 101-104\": selected 4 fixtures\n"
              "command \"select 201\": selected 1 fixture\n")
        << r;
}

// A look programmed with command lines only: a GDTF patched by its path, a selection and a level
// on one line, a fan over the selection in its order, recorded as a new cue and saved; the cue
// file holds the literal values.
TEST_F(CliWindowTest, ProgramsACueWithCommandLines) {
    if (!std::getenv("PREVIS_XVFB"))
        GTEST_SKIP() << "needs an X server: set PREVIS_XVFB and run under xvfb-run (ctest -R cli_window)";
    const fs::path venue = dir() / "demo";
    fs::copy(fs::path(demo_show).parent_path(), venue, fs::copy_options::recursive);
    // A GDTF file beside the show, patched by its path.
    fs::create_directories(venue / "fixtures");
    fs::copy_file(source_dir / "tests/data/exchange/Robe@Robin_Viva_CMY@libMVRgdtf-BugInChannelSetDmxJumps.gdtf",
                  venue / "fixtures/viva.gdtf");
    const Outcome r = run(quote((venue / "show.json").string()) +
                          " --no-network --command \"patch fixtures/viva.gdtf 2 number 401\""
                          " --command \"204 thru 201 at 50\" --command \"fan pan -30 30\""
                          " --command \"+ 101 tilt 20\" --command \"record cue 20\" --command save --frames 12");
    ASSERT_EQ(r.status, 0) << r;
    EXPECT_NE(r.out.find("command \"patch fixtures/viva.gdtf 2 number 401\": patched 2 x fixtures/viva.gdtf\n"
                         "command \"204 thru 201 at 50\": set Dimmer on 4 fixtures\n"
                         "command \"fan pan -30 30\": fanned Pan -30..30 over 4 members\n"
                         "command \"+ 101 tilt 20\": set Tilt on 5 fixtures\n"
                         "command \"record cue 20\": recorded cue 20 (fade 3)\n"),
              std::string::npos)
        << r;
    const nlohmann::json cues = nlohmann::json::parse(read_text(venue / "cues.json"));
    const nlohmann::json& cue = cues["cues"].back();
    EXPECT_EQ(cue["number"], "20");
    // 204 first: the fan runs from 204 at -30 to 201 at 30.
    const std::pair<const char*, int> pans[] = {{"204", -30}, {"203", -10}, {"202", 10}, {"201", 30}};
    for (const auto& [number, pan] : pans) {
        EXPECT_EQ(cue["fixtures"][number]["Pan"], pan) << number;
        EXPECT_EQ(cue["fixtures"][number]["Dimmer"], 0.5) << number;
        EXPECT_EQ(cue["fixtures"][number]["Tilt"], 20) << number;
    }
    EXPECT_EQ(cue["fixtures"]["101"]["Tilt"], 20);
    const nlohmann::json show = nlohmann::json::parse(read_text(venue / "show.json"));
    EXPECT_EQ(show["rig"]["fixture_types"]["viva"], "fixtures/viva.gdtf") << show["rig"]["fixture_types"];
    EXPECT_EQ(show["rig"]["fixtures"][27]["number"], 401);
    EXPECT_EQ(show["rig"]["fixtures"][28]["number"], 402);
}

// Issue 22's goal: the demo's ten cues programmed from an empty cue list with command lines only
// (venues/demo/cues.commands: groups, a stored and applied position preset, fans, every kind of
// value, cue times, a follow, an effect for the ballyhoo and a cue that stops it) give the same
// stills, byte for byte, as the demo's cue file written by hand.
TEST_F(CliWindowTest, TheDemosCuesProgrammedFromTheCommandLineRenderAsItsCueFile) {
    if (!std::getenv("PREVIS_XVFB"))
        GTEST_SKIP() << "needs an X server: set PREVIS_XVFB and run under xvfb-run (ctest -R cli_window)";
    const fs::path demo = fs::path(demo_show).parent_path();
    const fs::path venue = dir() / "demo";
    fs::copy(demo, venue, fs::copy_options::recursive);
    write_text(venue / "cues.json", R"({"version": 1, "mode": "tracking", "move_in_black": false, "back_fade": 1,
                                        "cues": []})");
    const Outcome r = run(quote(venue / "show.json") + " --no-network --command-file " + quote(demo / "cues.commands") +
                          " --command save --frames 160");
    ASSERT_EQ(r.status, 0) << r;
    EXPECT_NE(r.out.find("command \"group 1 + group 2 + group 3 store position 1\": stored position preset 1 from 16 "
                         "fixtures\n"),
              std::string::npos)
        << r;
    EXPECT_NE(r.out.find("command \"record cue 5 fade 2 follow 3 position fade 2.5 label ballyhoo start\": recorded "
                         "cue 5 (fade 2, follow 3, position fade 2.5, label \"ballyhoo start\")\n"),
              std::string::npos)
        << r;
    EXPECT_NE(r.out.find("command \"group 5 effect figure8 size 12 rate 0.4 spread 360\": started effect 1 on 10 "
                         "members\n"),
              std::string::npos)
        << r;
    // The saved list keeps the preset's reference, the times, the effect and its stop.
    const nlohmann::json cues = nlohmann::json::parse(read_text(venue / "cues.json"));
    ASSERT_EQ(cues["cues"].size(), 10u) << cues;
    EXPECT_EQ(cues["cues"][0]["fixtures"]["104"]["presets"]["position"], 1) << cues["cues"][0];
    EXPECT_EQ(cues["cues"][1]["times"]["color"], nlohmann::json::parse(R"({"fade": 4, "delay": 1})"));
    EXPECT_EQ(cues["cues"][5]["effects"][0]["shape"], "figure8") << cues["cues"][5];
    EXPECT_EQ(cues["cues"][6]["stop_effects"], nlohmann::json::parse("[1]")) << cues["cues"][6];

    const std::string stills = "stills " + quote(venue / "show.json") + " --size 320x180 --camera foh";
    const Outcome programmed = run(stills + " --out " + quote(dir() / "programmed"));
    ASSERT_EQ(programmed.status, 0) << programmed;
    const Outcome written =
        run(stills + " --cue-file " + quote(demo / "cues.json") + " --out " + quote(dir() / "written"));
    ASSERT_EQ(written.status, 0) << written;
    for (const char* cue : {"1", "2", "3", "4", "5", "5.5", "6", "7", "7.5", "8"}) {
        SCOPED_TRACE(cue);
        const std::string file = "cue-" + std::string(cue) + "-foh.png";
        ASSERT_TRUE(fs::exists(dir() / "written" / file));
        EXPECT_EQ(read_text(dir() / "programmed" / file), read_text(dir() / "written" / file));
    }
    // The ballyhoo shows: without its effect cue 5.5 is another picture.
    nlohmann::json still = nlohmann::json::parse(read_text(demo / "cues.json"));
    still["cues"][5].erase("effects");
    write_text(dir() / "still.cues.json", still.dump());
    const Outcome unmoved = run(stills + " --cues 5.5 --cue-file " + quote(dir() / "still.cues.json") + " --out " +
                                quote(dir() / "unmoved"));
    ASSERT_EQ(unmoved.status, 0) << unmoved;
    EXPECT_NE(read_text(dir() / "unmoved/cue-5.5-foh.png"), read_text(dir() / "written/cue-5.5-foh.png"));
}

// A command file's bad line is refused before the window opens, naming the file and the line.
TEST_F(CliTest, ABadCommandFileLineIsRefusedBeforeTheWindowOpens) {
    write_text(dir() / "bad.commands", "# programming\n101 at 50\nrecord cue 2 fade soon\n");
    const Outcome r = run(quote(demo_show) + " --command-file " + quote(dir() / "bad.commands") + " --frames 1");
    EXPECT_NE(r.status, 0);
    EXPECT_EQ(r.err, "previs: --command-file: " + (dir() / "bad.commands").string() +
                         ":3: record: expected seconds 0..86400 after \"fade\", got \"soon\"\n");
}

// A line the command line cannot read is refused before the window opens.
TEST_F(CliTest, BadCommandIsRefusedBeforeTheWindowOpens) {
    const Outcome r = run(quote(demo_show) + " --command \"hang 0,0,6\" --frames 1");
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.err.find("hang: expected two points X,Y,Z X,Y,Z (metres), the truss's ends"), std::string::npos) << r;
}

// A pasted line of any length is refused in one short line that quotes an excerpt of it.
TEST_F(CliTest, ALongCommandIsRefusedInOneShortLine) {
    const Outcome r = run(quote(demo_show) + " --command \"patch " + std::string(100000, 'a') + " 1\" --frames 1");
    EXPECT_NE(r.status, 0);
    EXPECT_EQ(r.err, "previs: --command: command line: 100008 bytes \"patch " + std::string(71, 'a') +
                         "...\": at most 1024\n");
}

// Values CLI11 refuses itself are cut to an excerpt too, keeping the words around them.
TEST_F(CliTest, ALongOptionValueIsQuotedAsAnExcerpt) {
    const Outcome r = run("render " + quote(demo_show) + " --out x.png --view " + std::string(5000, 'v'));
    EXPECT_NE(r.status, 0);
    EXPECT_EQ(r.err, "previs: --view: " + std::string(77, 'v') + "... not in {lit,uv,gobo,clip,haze}\n");
}

// A --command refused while the window runs ends it at once, non-zero, with its one line: the
// lines after it do not run (the save here), so a script learns of it before anything else happens.
TEST_F(CliWindowTest, ARefusedCommandEndsTheWindowAtOnce) {
    if (!std::getenv("PREVIS_XVFB"))
        GTEST_SKIP() << "needs an X server: set PREVIS_XVFB and run under xvfb-run (ctest -R cli_window)";
    const fs::path venue = dir() / "demo";
    fs::copy(fs::path(demo_show).parent_path(), venue, fs::copy_options::recursive);
    const std::string before = read_text(venue / "show.json");
    const Outcome r = run(quote((venue / "show.json").string()) +
                          " --no-network --command \"select 99999\" --command \"patch led_par 2\" --command save"
                          " --frames 200");
    EXPECT_NE(r.status, 0) << r;
    EXPECT_EQ(r.err, "previs: command \"select 99999\": select: no fixture 99999 in the rig\n") << r;
    EXPECT_EQ(r.out.find("command \"save\""), std::string::npos) << r;
    EXPECT_EQ(read_text(venue / "show.json"), before);
}

// ---------------------------------------------------------------------------------------------
// The network benchmark (loopback, an ephemeral port)

TEST_F(CliTest, BenchNetworkReportsLatencyAndLoad) {
    const Outcome r = run("bench --network --frames 8 --size 160x90 --haze 30");
    ASSERT_EQ(r.status, 0) << r;
    EXPECT_NE(r.out.find(", shadows cached, haze 30 %, 160x90, "), std::string::npos) << r;  // the frames' air
    EXPECT_NE(r.out.find("requests/s "), std::string::npos) << r;
    EXPECT_NE(r.out.find("(refused 0)"), std::string::npos) << r;
    EXPECT_NE(r.out.find("latency write->snapshot: median "), std::string::npos) << r;
    EXPECT_NE(r.out.find("latency write->frame snapshot: median "), std::string::npos) << r;
    EXPECT_NE(r.out.find("loaded/idle "), std::string::npos) << r;
}

}  // namespace
