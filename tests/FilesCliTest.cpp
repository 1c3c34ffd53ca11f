// The `previs` binary on broken files, as a user meets them: a corrupt PNG gobo (a show's own
// type's, and a GDTF's wheel image) and an archive that holds a member name twice give exactly
// one line on stderr, previs's, and a non-zero exit. libpng printed its own line before previs's
// for the PNG; the archive opened, silently taking the first member.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "cli_test_support.hpp"
#include "temp_dir_test.hpp"
#include "test_files.hpp"
#include "zip_archive.hpp"

namespace fs = std::filesystem;
using namespace previs::test;

namespace {

const fs::path source_dir = PREVIS_SOURCE_DIR;
const fs::path demo_venue = source_dir / "venues/demo/venue.json";
const fs::path shared_mvr = source_dir / "tests/data/exchange/python-mvr-scene_objects.mvr";
const std::string pendant = "Custom@Light Instr Light Source Pendant 44deg.gdtf";
const std::string binary = PREVIS_BINARY;

class FilesCliTest : public TempDirTest {
protected:
    FilesCliTest() : TempDirTest("previs-files-cli-") {}

    Outcome render(const fs::path& show) {
        return run_binary(binary, "render " + quote(show) + " --size 64x36 --out " + quote(dir() / "out.png"), dir());
    }

    // A show of one fixture of `type` (a file beside it) on the demo venue.
    fs::path show_of(const std::string& type, const std::string& look) {
        const fs::path show = dir() / "show.json";
        write_text(show, R"({"venue": ")" + demo_venue.string() + R"(", "rig": {"fixture_types": {"t": ")" + type +
                             R"("}, "fixtures": [{"number": 1, "name": "A", "type": "t", "address": 1, "look": )" +
                             look + "}]}}");
        return show;
    }

    // The whole of a refusal: one line, previs's, and no picture.
    void expect_only(const Outcome& r, const std::string& line) {
        EXPECT_EQ(r.status, 1) << r;
        EXPECT_EQ(r.err, "previs: " + line + "\n") << r;
        EXPECT_FALSE(fs::exists(dir() / "out.png"));
    }
};

// The first half of the built-in dots gobo: its image data ends early.
std::string truncated_png() {
    const std::string whole = read_text(source_dir / "gobos/dots.png");
    return whole.substr(0, whole.size() / 2);
}

TEST_F(FilesCliTest, ACorruptPngGoboOfAShowsOwnTypeIsOneLine) {
    write_text(dir() / "bad.png", truncated_png());
    write_text(dir() / "own.json", R"({"manufacturer": "Test", "name": "Own",
      "gobo_wheels": [{"name": "Holder", "slots": [{"name": "Mine", "gobo": "bad.png"}]}],
      "modes": [{"name": "Dimmer", "channels": [{"slot": 1, "attribute": "Dimmer"}]}]})");
    const fs::path show = show_of("own.json", R"({"gobo1": "Mine"})");
    expect_only(render(show), show.string() + ": rig.fixture_types.t: " + (dir() / "bad.png").string() +
                                  ": cannot read gobo image: the file ends early (truncated)");
}

// The pendant's GDTF from the shared MVR (which has no wheels) with a wheel of one image, which is
// corrupt.
TEST_F(FilesCliTest, ACorruptPngInAGdtfIsOneLine) {
    const auto mvr = previs::io::ZipArchive::open(shared_mvr, "MVR file");
    ASSERT_TRUE(mvr) << mvr.error().message;
    const auto bytes = mvr->read(pendant, 1 << 20);
    ASSERT_TRUE(bytes) << bytes.error().message;
    const auto gdtf = previs::io::ZipArchive::from_bytes(*bytes, pendant, "GDTF file");
    ASSERT_TRUE(gdtf) << gdtf.error().message;
    std::vector<std::pair<std::string, std::string>> members;
    for (const std::string& name : gdtf->names()) {
        auto member = gdtf->read(name, 1 << 20);
        ASSERT_TRUE(member) << member.error().message;
        if (name == "description.xml") {
            const std::size_t wheels = member->find("<Wheels/>");
            ASSERT_NE(wheels, std::string::npos);
            member->replace(wheels, 9,
                            R"(<Wheels><Wheel Name="G"><Slot Name="Bad" MediaFileName="bad"/></Wheel></Wheels>)");
        }
        members.emplace_back(name, *member);
    }
    members.emplace_back("wheels/bad.png", truncated_png());
    const auto zipped = previs::io::zip_bytes(members, "bad.gdtf");
    ASSERT_TRUE(zipped) << zipped.error().message;
    write_text(dir() / "bad.gdtf", *zipped);
    const fs::path show = show_of("bad.gdtf", "{}");
    expect_only(render(show), (dir() / "bad.gdtf").string() +
                                  "/wheels/bad.png: cannot read gobo image: the file ends early (truncated)");
}

// An MVR of two scene descriptions opened with exit 0, showing the first.
TEST_F(FilesCliTest, AnMvrHoldingItsSceneTwiceIsRefused) {
    const std::string scene = R"(<?xml version="1.0"?>
<GeneralSceneDescription verMajor="1" verMinor="6"><Scene><Layers/></Scene></GeneralSceneDescription>)";
    const auto zipped =
        previs::io::zip_bytes({{"GeneralSceneDescription.xml", scene}, {"GeneralSceneDescriptioX.xml", scene}}, "");
    ASSERT_TRUE(zipped) << zipped.error().message;
    // Both names in their local header and in the central directory: libzip writes no name twice.
    std::string bytes = *zipped;
    for (std::size_t at = bytes.find("DescriptioX"); at != std::string::npos; at = bytes.find("DescriptioX", at))
        bytes.replace(at, 11, "Description");
    write_text(dir() / "twice.mvr", bytes);
    expect_only(render(dir() / "twice.mvr"),
                (dir() / "twice.mvr").string() +
                    ": not an MVR file: the member \"GeneralSceneDescription.xml\" is in the archive twice");
}

}  // namespace
