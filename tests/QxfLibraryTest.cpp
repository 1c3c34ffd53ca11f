// previs::io's fixture library beyond the built-in types: QLC+'s library (a folder of the test's
// own in place of qlcplus-data) and the designer's folder listed from headers and names, found by
// the search, and a .qxf added to a show with its gobo images, which a show naming it reloads.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "previs/io/fixture_library.hpp"
#include "previs/io/fixture_type_file.hpp"
#include "previs/io/show_file.hpp"
#include "qlcplus_dir.hpp"
#include "temp_dir_test.hpp"
#include "test_files.hpp"

namespace fs = std::filesystem;
using namespace previs;
using previs::test::QlcplusDir;
using previs::test::write_text;

namespace {

const fs::path sharpy_dir = fs::path(PREVIS_SOURCE_DIR) / "tests/data/exchange/qlcplus-sharpy";

std::string header(const std::string& manufacturer, const std::string& model) {
    return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<FixtureDefinition>\n <Creator><Name>Q Light Controller Plus</Name>"
           "</Creator>\n <Manufacturer>" +
           manufacturer + "</Manufacturer>\n <Model>" + model +
           "</Model>\n <Type>Color Changer</Type>\n <Channel Name=\"Dimmer\" Preset=\"IntensityDimmer\"/>\n"
           " <Mode Name=\"1 channel\"><Channel Number=\"0\">Dimmer</Channel></Mode>\n</FixtureDefinition>\n";
}

class QxfLibrary : public test::TempDirTest {
protected:
    QxfLibrary() : TempDirTest("previs-qxf-library-") {}

    // QLC+'s layout: fixtures/MAKER/*.qxf, gobos/MAKER/*.svg.
    fs::path make_library() {
        const fs::path library = dir() / "qlcplus";
        write_text(library / "fixtures/Futurelight/Futurelight-PAR.qxf", header("Futurelight", "LED PAR &amp; Co"));
        write_text(library / "fixtures/Acme/Acme-Wash.qxf", header("Acme", "Wash 7"));
        write_text(library / "fixtures/Acme/notes.txt", "not a fixture");
        // A file whose start names neither: listed by its folder and stem.
        write_text(library / "fixtures/Other/Odd-One.qxf", "<FixtureDefinition/>");
        return library;
    }
};

// Each type as "manufacturer | name | file", a file below `base` relative to it (none: as named).
std::vector<std::string> described(const std::vector<io::KnownType>& types, const fs::path& base = {}) {
    std::vector<std::string> out;
    for (const io::KnownType& t : types)
        out.push_back(t.manufacturer + " | " + t.name + " | " +
                      (base.empty() ? t.file : fs::relative(t.file, base).string()));
    return out;
}

// Named by their library names, which a show keeps wherever QLC+ is installed.
TEST_F(QxfLibrary, ListsQlcplusLibraryByTheFilesHeaders) {
    const fs::path library = make_library();
    const QlcplusDir qlcplus(library);
    EXPECT_EQ(described(io::qlcplus_fixture_types()),
              (std::vector<std::string>{"Acme | Wash 7 | qlcplus:Acme/Acme-Wash.qxf",
                                        "Futurelight | LED PAR & Co | qlcplus:Futurelight/Futurelight-PAR.qxf",
                                        "Other | Odd-One | qlcplus:Other/Odd-One.qxf"}));
    EXPECT_EQ(io::fixture_type_path("qlcplus:Acme/Acme-Wash.qxf", dir() / "show"),
              library / "fixtures/Acme/Acme-Wash.qxf");
}

// Picked from the library, a type keeps its library name in the show, and a saved show names it so.
TEST_F(QxfLibrary, AQlcplusTypeIsAddedByItsLibraryName) {
    const fs::path library = make_library();
    const QlcplusDir qlcplus(library);
    Show show;
    const auto added = io::add_fixture_type(show, "qlcplus:Acme/Acme-Wash.qxf", dir() / "show");
    ASSERT_TRUE(added) << added.error().message;
    ASSERT_EQ(show.type_refs.size(), 1u);
    EXPECT_EQ(show.type_refs[0].name, "Acme-Wash");
    EXPECT_EQ(show.type_refs[0].file, "qlcplus:Acme/Acme-Wash.qxf");
    EXPECT_EQ(show.rig.types[0].name, "Wash 7");
    const std::string text = io::show_to_json(show, dir() / "show/show.json");
    EXPECT_NE(text.find(R"("fixture_types": {"Acme-Wash": "qlcplus:Acme/Acme-Wash.qxf"})"), std::string::npos) << text;
}

TEST_F(QxfLibrary, NoQlcplusNoEntries) {
    const QlcplusDir qlcplus(dir() / "absent");
    EXPECT_TRUE(io::qlcplus_fixture_types().empty());
}

// GDTF files are listed by the GDTF Share's names, "Manufacturer@Model@Revision.gdtf", unread.
TEST_F(QxfLibrary, ListsAFoldersGdtfAndQxfFiles) {
    const fs::path own = dir() / "mine";
    write_text(own / "Robe_Lighting@Robin_Viva_CMY@2019.gdtf", "");
    write_text(own / "plain.gdtf", "");
    write_text(own / "deep/Spot.qxf", header("Acme", "Spot 2"));
    write_text(own / "type.json", "{}");
    EXPECT_EQ(described(io::library_fixture_types(own), own),
              (std::vector<std::string>{"Acme | Spot 2 | deep/Spot.qxf",
                                        "Robe Lighting | Robin Viva CMY | "
                                        "Robe_Lighting@Robin_Viva_CMY@2019.gdtf",
                                        "mine | plain | plain.gdtf"}));
}

TEST_F(QxfLibrary, TheUsersFolderIsTheOptionsElseTheEnvironments) {
    ::setenv("PREVIS_FIXTURE_DIR", "/from/env", 1);
    EXPECT_EQ(io::user_fixture_dir("/given"), fs::path("/given"));
    EXPECT_EQ(io::user_fixture_dir({}), fs::path("/from/env"));
    ::unsetenv("PREVIS_FIXTURE_DIR");
    EXPECT_EQ(io::user_fixture_dir({}), fs::path());
}

TEST_F(QxfLibrary, SearchFindsLibraryTypesByManufacturerAndName) {
    const fs::path library = make_library();
    const QlcplusDir qlcplus(library);
    std::vector<std::string> found;
    for (const io::KnownType& t : io::qlcplus_fixture_types())
        if (io::matches(t, "futurelight par")) found.push_back(t.name);
    EXPECT_EQ(found, std::vector<std::string>{"LED PAR & Co"});
}

// Added by its path, with its gobo images under their paths; a show naming that path reloads it.
TEST_F(QxfLibrary, AddsAQxfWithItsGobosAndAShowReloadsIt) {
    if (!fs::exists(sharpy_dir)) GTEST_SKIP() << "no " << sharpy_dir;
    const QlcplusDir qlcplus(dir() / "absent");
    fs::copy(sharpy_dir, dir() / "sharpy", fs::copy_options::recursive);
    const std::string file = (dir() / "sharpy/Clay-Paky-Sharpy.qxf").string();
    Show show;
    const auto added = io::add_fixture_type(show, file, dir());
    ASSERT_TRUE(added) << added.error().message;
    ASSERT_EQ(show.type_refs.size(), 1u);
    EXPECT_EQ(show.type_refs[0].name, "Clay-Paky-Sharpy");
    EXPECT_EQ(show.type_refs[0].file, file);
    const FixtureType& type = show.rig.types[*added];
    EXPECT_EQ(type.name, "Sharpy");
    EXPECT_FALSE(type.import_losses.empty());
    ASSERT_EQ(show.gobos.size(), 18u);  // open and the wheel's 17
    EXPECT_EQ(show.gobos[0].name, "open");
    EXPECT_EQ(show.gobos[1].name, (dir() / "sharpy/gobos/ClayPaky/gobo00006.svg").string());
    EXPECT_EQ(show.gobos[1].image.width, 512);

    write_text(dir() / "venue.json", R"({
  "materials": { "deck": { "albedo": [0.2, 0.2, 0.2] } },
  "objects": [ { "name": "deck", "type": "box", "size": [4, 4, 1], "material": "deck" } ],
  "cameras": [ { "name": "foh", "position": [0, -10, 3], "target": [0, 0, 1] } ]
})");
    write_text(dir() / "show.json", R"({"venue": "venue.json", "rig": {"fixture_types": {"sharpy": ")" + file +
                                        R"("}, "fixtures": [{"number": 1, "name": "A", "type": "sharpy",
          "address": 1, "look": {"dimmer": 1, "gobo1": "Gobo 1"}}]}})");
    const auto loaded = io::load_show(dir() / "show.json");
    ASSERT_TRUE(loaded) << loaded.error().message;
    ASSERT_EQ(loaded->rig.types.size(), 1u);
    EXPECT_EQ(loaded->rig.types[0], type);
    EXPECT_TRUE(loaded->find_gobo(show.gobos[1].name));
}

}  // namespace
