// Cameras saved with the show, through the real `previs` binary: `stills`, `render` and `replay`
// take `--camera NAME` of a saved camera and draw exactly what the same camera in the venue file
// draws (byte-identical PNGs); the stills take every camera by default, the saved ones after the
// venue's; a saved camera named as a venue camera is one line at load. Under Xvfb, `save camera
// NAME` from the window's command line keeps the view in the saved show, and undo takes it back.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_test_support.hpp"
#include "temp_dir_test.hpp"
#include "test_files.hpp"

namespace fs = std::filesystem;
using namespace previs::test;

namespace {

const fs::path source_dir = PREVIS_SOURCE_DIR;
const std::string binary = PREVIS_BINARY;

const char* kBalcony = R"({"name": "balcony", "position": [3.5, -11, 6.5], "target": [0, 1, 1.2], "fov": 38})";

class CameraCliTest : public TempDirTest {
protected:
    CameraCliTest() : TempDirTest("previs-camera-cli-") {}

    void SetUp() override {
        TempDirTest::SetUp();
        demo_ = dir() / "demo";
        fs::copy(source_dir / "venues/demo", demo_, fs::copy_options::recursive);
    }

    Outcome run(const std::string& args) { return run_binary(binary, args, dir()); }

    // The demo show with `change` made to its JSON, written beside it as `name`.
    template <class Change>
    fs::path demo_show_as(const std::string& name, Change change) {
        nlohmann::ordered_json show = nlohmann::ordered_json::parse(read_text(demo_ / "show.json"));
        change(show);
        write_text(demo_ / name, show.dump(2));
        return demo_ / name;
    }

    // The demo show with the balcony saved with it.
    fs::path saved_show() {
        return demo_show_as("saved.json",
                            [](auto& show) { show["cameras"] = {nlohmann::ordered_json::parse(kBalcony)}; });
    }

    // The demo show on a copy of its venue that has the balcony as its fourth camera.
    fs::path venue_show() {
        nlohmann::ordered_json venue = nlohmann::ordered_json::parse(read_text(demo_ / "venue.json"));
        venue["cameras"].push_back(nlohmann::ordered_json::parse(kBalcony));
        write_text(demo_ / "balcony-venue.json", venue.dump(2));
        return demo_show_as("in-venue.json", [](auto& show) { show["venue"] = "balcony-venue.json"; });
    }

    fs::path demo_;
};

TEST_F(CameraCliTest, ASavedCameraDrawsAsTheSameCameraInTheVenueFile) {
    const fs::path saved = saved_show(), in_venue = venue_show();
    const std::string stills = " --cues 2 --camera balcony --size 160x90 --out ";
    const Outcome a = run("stills " + quote(saved) + stills + quote(dir() / "saved"));
    ASSERT_EQ(a.status, 0) << a;
    const Outcome b = run("stills " + quote(in_venue) + stills + quote(dir() / "in-venue"));
    ASSERT_EQ(b.status, 0) << b;
    const std::string still = read_text(dir() / "saved/cue-2-balcony.png");
    ASSERT_FALSE(still.empty());
    EXPECT_EQ(still, read_text(dir() / "in-venue/cue-2-balcony.png"));

    for (const char* command : {"render", "replay --at 1.5"}) {
        SCOPED_TRACE(command);
        const std::string rest = " --camera balcony --size 160x90 --out ";
        const Outcome r = run(std::string(command) + " " + quote(saved) + rest + quote(dir() / "saved.png"));
        ASSERT_EQ(r.status, 0) << r;
        const Outcome v = run(std::string(command) + " " + quote(in_venue) + rest + quote(dir() / "in-venue.png"));
        ASSERT_EQ(v.status, 0) << v;
        EXPECT_EQ(read_text(dir() / "saved.png"), read_text(dir() / "in-venue.png"));
        // And not what the show's first camera draws.
        const Outcome foh =
            run(std::string(command) + " " + quote(saved) + " --size 160x90 --out " + quote(dir() / "foh.png"));
        ASSERT_EQ(foh.status, 0) << foh;
        EXPECT_NE(read_text(dir() / "saved.png"), read_text(dir() / "foh.png"));
    }
}

// Without --camera, every camera: the venue's three, then the saved one; an unknown name lists them.
TEST_F(CameraCliTest, StillsTakeEveryCameraTheSavedOnesAfterTheVenues) {
    const fs::path saved = saved_show();
    const fs::path out = dir() / "stills";
    const Outcome r = run("stills " + quote(saved) + " --cues 1 --size 64x36 --out " + quote(out));
    ASSERT_EQ(r.status, 0) << r;
    EXPECT_EQ(r.out, out.string() + ": 4 stills (1 cue x 4 cameras), index.html, contact-sheet.png\n");
    for (const char* camera : {"foh", "side", "top", "balcony"})
        EXPECT_TRUE(fs::exists(out / ("cue-1-" + std::string(camera) + ".png"))) << camera;
    const std::string page = read_text(out / "index.html");
    EXPECT_NE(page.find("foh, side, top, balcony"), std::string::npos) << page;

    const Outcome unknown = run("render " + quote(saved) + " --camera gallery --out " + quote(dir() / "x.png"));
    EXPECT_EQ(unknown.status, 1) << unknown;
    EXPECT_EQ(unknown.err,
              "previs: " + saved.string() + ": unknown camera \"gallery\" (cameras: foh, side, top, balcony)\n");
}

TEST_F(CameraCliTest, ASavedCameraNamedAsAVenueCameraIsOneLine) {
    const fs::path show = demo_show_as("clash.json", [](auto& show) {
        show["cameras"] = {nlohmann::ordered_json::parse(R"({"name": "side", "position": [1, -9, 3]})")};
    });
    const Outcome r = run("render " + quote(show) + " --size 64x36 --out " + quote(dir() / "x.png"));
    EXPECT_EQ(r.status, 1) << r;
    EXPECT_EQ(r.err, "previs: " + show.string() +
                         ": cameras[0].name: \"side\" is a camera of the venue file \"venue.json\" too; a saved "
                         "camera needs a name of its own\n");
    EXPECT_FALSE(fs::exists(dir() / "x.png"));
}

// The window's `save camera NAME` keeps the active view (the venue's first camera, as the window
// opens) with the show; save writes it; undo takes it back before a second save.
TEST_F(CameraCliTest, WindowSavesTheViewAsACameraAndUndoesIt) {
    if (!std::getenv("PREVIS_XVFB"))
        GTEST_SKIP() << "needs an X server: set PREVIS_XVFB and run under xvfb-run (ctest -R camera_cli_window)";
    const fs::path show = demo_ / "show.json";
    const Outcome r = run(quote(show) + " --no-network --command \"save camera from foh\" --command save --frames 8");
    ASSERT_EQ(r.status, 0) << r;
    EXPECT_NE(r.out.find("command \"save camera from foh\": saved camera \"from foh\"\n"), std::string::npos) << r;
    const nlohmann::json saved = nlohmann::json::parse(read_text(show));
    ASSERT_EQ(saved["cameras"].size(), 1u) << saved;
    EXPECT_EQ(saved["cameras"][0]["name"], "from foh");
    // The window's orbit of foh: its fov, and its eye and target within a millimetre (float rounding).
    EXPECT_EQ(saved["cameras"][0]["fov"], 42);
    const nlohmann::json venue = nlohmann::json::parse(read_text(demo_ / "venue.json"));
    for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(saved["cameras"][0]["position"][k].get<double>(), venue["cameras"][0]["position"][k].get<double>(),
                    1e-3);
        EXPECT_NEAR(saved["cameras"][0]["target"][k].get<double>(), venue["cameras"][0]["target"][k].get<double>(),
                    1e-3);
    }
    // A saved camera of a venue camera's name is refused as the line, and the window ends non-zero.
    const Outcome clash = run(quote(show) + " --no-network --command \"save camera top\" --frames 8");
    EXPECT_EQ(clash.status, 1) << clash;
    EXPECT_NE(clash.err.find("previs: command \"save camera top\": save camera: \"top\" is a camera of the venue file, "
                             "which the show does not change; give another name\n"),
              std::string::npos)
        << clash;

    const Outcome undone =
        run(quote(show) + " --no-network --command \"save camera second\" --command undo --command save --frames 12");
    ASSERT_EQ(undone.status, 0) << undone;
    const nlohmann::json after = nlohmann::json::parse(read_text(show));
    ASSERT_EQ(after["cameras"].size(), 1u) << after;
    EXPECT_EQ(after["cameras"][0]["name"], "from foh");
}

}  // namespace
