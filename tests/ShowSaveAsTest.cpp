// previs::io: a saved show is portable. Type files are named from the show file's folder (a
// checkout's folder by a relative path, a built-in type by its bare name, QLC+'s library by its
// "qlcplus:" name wherever QLC+ keeps it), the venue too; "save as" writes the show and its cue
// list into another folder, naming from there what the show needs, all or nothing.
#include <gtest/gtest.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "previs/io/cue_file.hpp"
#include "previs/io/fixture_library.hpp"
#include "previs/io/fixture_type_file.hpp"
#include "previs/io/show_file.hpp"
#include "previs/io/show_save_as.hpp"
#include "qlcplus_dir.hpp"
#include "temp_dir_test.hpp"
#include "test_files.hpp"

namespace fs = std::filesystem;
using namespace previs;

namespace {

const fs::path source_dir = PREVIS_SOURCE_DIR;
const fs::path gobo_dir = source_dir / "gobos";

using test::read_text;
using test::write_text;

const char* const kVenue = R"({
  "objects": [ { "name": "deck", "type": "box", "size": [4, 4, 1] } ],
  "cameras": [ { "name": "foh", "position": [0, -10, 3], "target": [0, 0, 1] } ]
})";

// A QLC+ PAR on one dimmer channel.
const char* const kQlcplusPar = R"(<?xml version="1.0" encoding="UTF-8"?>
<FixtureDefinition xmlns="http://www.qlcplus.org/FixtureDefinition">
 <Creator><Name>Q Light Controller Plus</Name></Creator>
 <Manufacturer>Acme</Manufacturer><Model>PAR 64</Model><Type>Color Changer</Type>
 <Channel Name="Dimmer" Preset="IntensityMasterDimmer"/>
 <Mode Name="1 channel"><Channel Number="0">Dimmer</Channel></Mode>
 <Physical><Bulb Type="PAR64" Lumens="12000" ColourTemperature="0"/><Dimensions Weight="2" Width="270" Height="450" Depth="270"/>
  <Lens Name="PAR" DegreesMin="20" DegreesMax="20"/><Focus Type="Fixed" PanMax="0" TiltMax="0"/></Physical>
</FixtureDefinition>
)";

class ShowSaveAsTest : public test::TempDirTest {
protected:
    ShowSaveAsTest() : TempDirTest("previs-save-as-") {}

    void SetUp() override {
        TempDirTest::SetUp();
        qlcplus_.emplace(dir() / "qlcplus");
    }
    void TearDown() override {
        qlcplus_.reset();
        TempDirTest::TearDown();
    }

    // dir()/show/: show.json, its venue, a type file of its own in types/; a library type in
    // dir()/library/ named by its absolute path; a built-in type by its absolute path; a QLC+
    // library file by its absolute path.
    fs::path write_show() {
        write_text(dir() / "show/venue.json", kVenue);
        fs::create_directories(dir() / "show/types");
        fs::create_directories(dir() / "library");
        fs::copy_file(io::builtin_profile_dir() / "spot_60.json", dir() / "show/types/mine.json");
        fs::copy_file(io::builtin_profile_dir() / "profile_1200.json", dir() / "library/profile.json");
        write_text(dir() / "qlcplus/fixtures/Acme/Acme-PAR-64.qxf", kQlcplusPar);
        const std::string library = (dir() / "library/profile.json").string();
        const std::string builtin = (io::builtin_profile_dir() / "par.json").string();
        const std::string qlcplus = (dir() / "qlcplus/fixtures/Acme/../Acme/Acme-PAR-64.qxf").string();
        write_text(dir() / "show/show.json",
                   R"({"venue": "venue.json", "rig": {"fixture_types": {"mine": "types/mine.json", "profile": ")" +
                       library + R"(", "par": ")" + builtin + R"(", "qlc": ")" + qlcplus + R"("},
  "fixtures": [
    {"number": 1, "name": "Mine", "type": "mine", "address": 1, "look": {"pan": 12.5, "tilt": -30}},
    {"number": 2, "name": "Profile", "type": "profile", "mode": "Extended", "address": 20},
    {"number": 3, "name": "PAR", "type": "par", "address": 100, "look": {"tilt": -30}},
    {"number": 4, "name": "QLC PAR", "type": "qlc", "address": 101, "look": {"pan": 45, "tilt": -30}}]}})");
        return dir() / "show/show.json";
    }

    Show load(const fs::path& file) {
        auto show = io::load_show(file, gobo_dir);
        EXPECT_TRUE(show) << show.error().message;
        return show ? std::move(*show) : Show{};
    }

    // One cue: fixture 1 at full.
    CueList one_cue(const Rig& rig) {
        write_text(dir() / "cue.json", R"({"version": 1, "cues": [{"number": 1, "fixtures": {"1": {"Dimmer": 1}}}]})");
        auto list = io::load_cues(dir() / "cue.json", rig);
        EXPECT_TRUE(list) << list.error().message;
        return list ? std::move(*list) : CueList{};
    }

private:
    std::optional<test::QlcplusDir> qlcplus_;
};

// The fixture_types line of a show file's text.
std::string types_line(const std::string& text) {
    const std::size_t at = text.find("\"fixture_types\"");
    return text.substr(at, text.find('\n', at) - at);
}

}  // namespace

TEST_F(ShowSaveAsTest, TypeFilesAreNamedFromTheShowsFolder) {
    const fs::path file = write_show();
    const Show show = load(file);
    const std::string text = io::show_to_json(show, file);
    EXPECT_EQ(types_line(text), R"("fixture_types": {"mine": "types/mine.json", "par": "par", )"
                                R"("profile": "../library/profile.json", "qlc": "qlcplus:Acme/Acme-PAR-64.qxf"},)");
    // Saved there, it loads the same types again, and saves the same bytes.
    ASSERT_TRUE(io::save_show(file, show));
    const Show back = load(file);
    ASSERT_EQ(back.rig.types.size(), 4u);
    for (std::size_t t = 0; t < 4; ++t) EXPECT_EQ(back.rig.types[t], show.rig.types[t]) << t;
    EXPECT_EQ(io::show_to_json(back, file), text);
}

// A fixture at its type's home (fixture 2: no look in the file) is written as a designer writes
// a look: the profile's 16-bit pan, tilt and zoom centred at 32768 are 0, 0 and 30.25, not the
// 0.004119936, 0.002059968 and 30.250378 degrees that DMX value decodes to.
TEST_F(ShowSaveAsTest, AHomeLookIsWrittenAsTyped) {
    const fs::path file = write_show();
    const std::string text = io::show_to_json(load(file), file);
    const std::size_t at = text.find("\"name\": \"Profile\"");
    ASSERT_NE(at, std::string::npos);
    const std::size_t look = text.find("\"look\": ", at);
    EXPECT_EQ(text.substr(look, text.find('\n', look) - look),
              R"("look": {"pan": 0, "tilt": 0, "zoom": 30.25, "dimmer": 0, "color": [1, 1, 1], "gobo1": "Open", )"
              R"("gobo1_rotation": 0, "gobo1_spin_rpm": 0, "gobo2": "Open", "gobo2_rotation": 0, "gobo2_spin_rpm": 0, )"
              R"("prism": "Open", "prism_rotation": 0, "prism_spin_rpm": 0, "iris": 1, "focus": 0.5, "frost": 0, )"
              R"("strobe_hz": 0}},)");
}

TEST_F(ShowSaveAsTest, SaveAsWritesTheShowAndItsCuesNamingWhatItNeedsFromThere) {
    const fs::path file = write_show();
    const Show show = load(file);
    const CueList cues = one_cue(show.rig);
    const fs::path target = dir() / "elsewhere/deeper/copy.json";
    const auto cue_file = io::save_show_as(show, file, cues, target);
    ASSERT_TRUE(cue_file) << cue_file.error().message;
    EXPECT_EQ(*cue_file, dir() / "elsewhere/deeper/copy.cues.json");
    EXPECT_EQ(test::list_dir(dir() / "elsewhere/deeper"), (std::vector<std::string>{"copy.cues.json", "copy.json"}));
    const std::string text = read_text(target);
    EXPECT_EQ(text.substr(0, text.find("\"exposure_ev100\"")), "{\n  \"venue\": \"../../show/venue.json\",\n  ");
    EXPECT_NE(text.find("\n  \"cues\": \"copy.cues.json\",\n"), std::string::npos) << text;
    EXPECT_EQ(types_line(text), R"("fixture_types": {"mine": "../../show/types/mine.json", "par": "par", )"
                                R"("profile": "../../library/profile.json", "qlc": "qlcplus:Acme/Acme-PAR-64.qxf"},)");
    EXPECT_EQ(read_text(*cue_file), io::cues_to_json(cues, show.rig));
    // It opens there as it did here: the same types, looks and cue list.
    const Show copy = load(target);
    ASSERT_EQ(copy.rig.types.size(), show.rig.types.size());
    for (std::size_t t = 0; t < show.rig.types.size(); ++t) EXPECT_EQ(copy.rig.types[t], show.rig.types[t]) << t;
    ASSERT_EQ(copy.fixture_states.size(), 4u);
    EXPECT_EQ(copy.fixture_states[0].pan_deg, 12.5f);
    EXPECT_EQ(copy.fixture_states[3].tilt_deg, -30.0f);
    EXPECT_EQ(copy.cues, *cue_file);
    const auto reloaded = io::load_cues(*cue_file, copy.rig);
    ASSERT_TRUE(reloaded) << reloaded.error().message;
    EXPECT_EQ(*reloaded, cues);
    // The show it came from is as it was.
    EXPECT_FALSE(fs::exists(dir() / "show/show.cues.json"));
}

// The window's session keeps absolute names (with_absolute_names): they save as the same file.
TEST_F(ShowSaveAsTest, AbsoluteNamesSaveAsTheNamesTheShowGave) {
    const fs::path file = write_show();
    const Show show = load(file);
    const Show absolute = io::with_absolute_names(show, file);
    EXPECT_EQ(absolute.venue_file, (dir() / "show/venue.json").string());
    EXPECT_EQ(absolute.type_refs[0].file, (dir() / "show/types/mine.json").string());
    EXPECT_EQ(absolute.type_refs[1].file, (io::builtin_profile_dir() / "par.json").lexically_normal().string());
    EXPECT_EQ(absolute.type_refs[3].file, (dir() / "qlcplus/fixtures/Acme/Acme-PAR-64.qxf").string());
    EXPECT_EQ(io::show_to_json(absolute, file), io::show_to_json(show, file));
}

TEST_F(ShowSaveAsTest, AFailedSaveAsLeavesNothingAndTheFilesItWouldReplace) {
    const fs::path file = write_show();
    const Show show = load(file);
    const CueList cues = one_cue(show.rig);
    auto r = io::save_show_as(show, file, cues, dir() / "elsewhere/copy.txt");
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().message,
              "save as: " + (dir() / "elsewhere/copy.txt").string() + " is not named .json (a show file)");
    EXPECT_FALSE(fs::exists(dir() / "elsewhere"));
    // The show's name is a folder: its rename fails, and the cue file it would replace is kept.
    fs::create_directories(dir() / "taken/copy.json");
    write_text(dir() / "taken/copy.cues.json", "old cues");
    r = io::save_show_as(show, file, cues, dir() / "taken/copy.json");
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().message,
              (dir() / "taken/copy.json").string() + ": cannot save: rename: " + std::strerror(EISDIR));
    EXPECT_EQ(read_text(dir() / "taken/copy.cues.json"), "old cues");
    EXPECT_EQ(test::list_dir(dir() / "taken"), (std::vector<std::string>{"copy.cues.json", "copy.json"}));
    EXPECT_TRUE(fs::is_directory(dir() / "taken/copy.json"));
}
