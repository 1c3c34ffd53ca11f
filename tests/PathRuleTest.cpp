// previs::io: the path rule (inside_folder.hpp; docs/exchange-formats.md, "The path rule"). A file
// from outside names other files only inside the folder it is given: a QLC+ gobo inside the gobo
// folders (else a loss line naming it), a JSON type's own image and a venue's mesh inside the
// file's folder, the files a mesh names in turn beside it, a mesh in an archive nothing at all;
// while a show, the designer's own file, names its venue and types where it likes. And an archive
// that holds a member name twice is refused, naming the member.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "inside_folder.hpp"
#include "previs/io/fixture_type_file.hpp"
#include "previs/io/gobo_file.hpp"
#include "previs/io/mvr_file.hpp"
#include "previs/io/show_file.hpp"
#include "previs/io/venue_file.hpp"
#include "qlcplus_dir.hpp"
#include "temp_dir_test.hpp"
#include "test_files.hpp"
#include "zip_archive.hpp"

namespace fs = std::filesystem;
using namespace previs;
using test::write_text;

namespace {

const fs::path source_dir = PREVIS_SOURCE_DIR;
const fs::path gobo_dir = source_dir / "gobos";
// The real Vectorworks export (tests/data/exchange, SOURCES.md there) and its one GDTF.
const fs::path shared_mvr = source_dir / "tests/data/exchange/python-mvr-scene_objects.mvr";
const std::string pendant = "Custom@Light Instr Light Source Pendant 44deg.gdtf";

std::string error_of(const auto& result) { return result ? std::string("(no error)") : result.error().message; }

// An SVG gobo: QLC+'s library is SVG.
const std::string svg =
    R"(<svg xmlns="http://www.w3.org/2000/svg" width="8" height="8"><rect width="4" height="8"/></svg>)";

// A glTF of one triangle whose buffer is the file `uri` names (36 bytes: three points).
std::string gltf_naming(const std::string& uri) {
    return R"({"asset": {"version": "2.0"}, "buffers": [{"uri": ")" + uri +
           R"(", "byteLength": 36}], "bufferViews": [{"buffer": 0, "byteLength": 36}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                     "min": [0, 0, 0], "max": [1, 1, 0]}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}], "nodes": [{"mesh": 0}],
      "scenes": [{"nodes": [0]}], "scene": 0})";
}
// The triangle's points, as the buffer holds them.
std::string triangle_buffer() {
    const float points[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    return std::string(reinterpret_cast<const char*>(points), sizeof points);
}

// `bytes` with every `from` made `to` (of one length): a member's name, in its local header and in
// the central directory. libzip will not write two members of one name itself.
std::string renamed(std::string bytes, const std::string& from, const std::string& to) {
    EXPECT_EQ(from.size(), to.size());
    int count = 0;
    for (std::size_t at = bytes.find(from); at != std::string::npos; at = bytes.find(from, at + 1), ++count)
        bytes.replace(at, from.size(), to);
    EXPECT_EQ(count, 2) << from << ": a local header and a central directory entry";
    return bytes;
}

class PathRuleTest : public test::TempDirTest {
protected:
    PathRuleTest() : TempDirTest("previs-paths-") {}

    // A zip of these entries in the test's folder.
    fs::path archive(const std::string& name, const std::vector<std::pair<std::string, std::string>>& entries) {
        const auto bytes = io::zip_bytes(entries, name);
        EXPECT_TRUE(bytes) << error_of(bytes);
        write_text(dir() / name, bytes ? *bytes : "");
        return dir() / name;
    }
};

// ---------------------------------------------------------------------------------------------
// The rule itself

TEST_F(PathRuleTest, NamesResolveInsideTheFolderOnly) {
    const fs::path folder = dir() / "types";
    fs::create_directories(folder / "sub");
    write_text(dir() / "beside.png", "x");
    write_text(folder / "sub/in.png", "x");
    fs::create_symlink("../beside.png", folder / "out.png");
    fs::create_symlink("sub/in.png", folder / "in.png");
    fs::create_directory_symlink(dir(), folder / "up");
    const std::string what = "the type file's folder";
    const auto resolved = [&](const std::string& name) {
        const auto p = io::resolve_inside(folder, name, what);
        return p ? p->string() : "refused: " + p.error();
    };
    EXPECT_EQ(resolved("sub/in.png"), (folder / "sub/in.png").string());
    EXPECT_EQ(resolved("sub/../sub/./in.png"), (folder / "sub/in.png").string());
    EXPECT_EQ(resolved("in.png"), (folder / "in.png").string());                // a link that stays inside
    EXPECT_EQ(resolved("missing/x.png"), (folder / "missing/x.png").string());  // need not exist
    EXPECT_EQ(resolved("../beside.png"), "refused: \"../beside.png\" leads out of the type file's folder");
    EXPECT_EQ(resolved("sub/../../beside.png"),
              "refused: \"sub/../../beside.png\" leads out of the type file's folder");
    EXPECT_EQ(resolved((dir() / "beside.png").string()),
              "refused: \"" + (dir() / "beside.png").string() +
                  "\" is an absolute path: files are named relative to the type file's folder, inside it");
    EXPECT_EQ(resolved("out.png"), "refused: \"out.png\" is a link that leads out of the type file's folder");
    EXPECT_EQ(resolved("up/beside.png"),
              "refused: \"up/beside.png\" is a link that leads out of the type file's folder");
    EXPECT_EQ(resolved(""), "refused: an empty name names no file in the type file's folder");
    EXPECT_EQ(resolved(std::string("in.png\0../../x", 14)), "refused: \"in.png\" holds a NUL character");

    // The folder may itself be a link, and "/a/bc" is not inside "/a/b".
    fs::create_directory_symlink(folder, dir() / "linked");
    EXPECT_TRUE(io::is_inside(dir() / "linked", folder / "sub/in.png"));
    EXPECT_FALSE(io::is_inside(dir() / "type", folder / "sub/in.png"));
}

// ---------------------------------------------------------------------------------------------
// QLC+: gobo images inside the gobo folders

// A capability's Res1 of "../../../x.svg" or an absolute path was opened and drawn as a gobo.
TEST_F(PathRuleTest, QxfGobosOutsideTheGoboFoldersAreLossesNotRead) {
    const test::QlcplusDir no_library(dir() / "no-qlcplus");
    fs::create_directories(dir() / "library/gobos/Maker");
    write_text(dir() / "library/gobos/Maker/in.svg", svg);
    write_text(dir() / "library/secret.svg", svg);
    write_text(dir() / "secret.svg", svg);
    fs::create_symlink("../../../secret.svg", dir() / "library/gobos/Maker/link.svg");
    const fs::path file = dir() / "library/t.qxf";
    write_text(file, R"(<?xml version="1.0" encoding="UTF-8"?>
<FixtureDefinition xmlns="http://www.qlcplus.org/FixtureDefinition">
 <Manufacturer>Test</Manufacturer><Model>Model</Model><Type>Moving Head</Type>
 <Channel Name="Dimmer" Preset="IntensityDimmer"/>
 <Channel Name="Gobo">
  <Group Byte="0">Gobo</Group>
  <Capability Min="0" Max="9" Preset="GoboMacro" Res1="Others/open.svg">Open</Capability>
  <Capability Min="10" Max="19" Preset="GoboMacro" Res1="Maker/in.svg">In</Capability>
  <Capability Min="20" Max="29" Preset="GoboMacro" Res1="../secret.svg">Up</Capability>
  <Capability Min="30" Max="39" Preset="GoboMacro" Res1="/etc/passwd">Absolute</Capability>
  <Capability Min="40" Max="49" Preset="GoboMacro" Res1="Maker/link.svg">Link</Capability>
  <Capability Min="50" Max="59" Preset="GoboMacro" Res1="Maker/../../../secret.svg">Far up</Capability>
 </Channel>
 <Mode Name="2 channel"><Channel Number="0">Dimmer</Channel><Channel Number="1">Gobo</Channel></Mode>
</FixtureDefinition>
)");
    const auto type = io::load_fixture_type(file);
    ASSERT_TRUE(type) << type.error().message;
    ASSERT_EQ(type->gobo_wheels.size(), 1u);
    std::vector<std::string> gobos;
    for (const WheelSlot& slot : type->gobo_wheels[0].slots) gobos.push_back(slot.gobo);
    EXPECT_EQ(gobos, (std::vector<std::string>{"", (dir() / "library/gobos/Maker/in.svg").string()}));
    EXPECT_EQ(
        type->import_losses,
        (std::vector<std::string>{"1 physical data not in the file, previs's defaults used: <Physical>",
                                  "4 gobo images named outside the gobo folders, left out: ../secret.svg, /etc/passwd, "
                                  "Maker/link.svg, Maker/../../../secret.svg"}));
}

// ---------------------------------------------------------------------------------------------
// A JSON type's own images, a venue's meshes: inside the file's folder

TEST_F(PathRuleTest, AJsonTypesOwnImagesAreInItsFolder) {
    fs::create_directories(dir() / "types/gobos");
    fs::copy_file(gobo_dir / "dots.png", dir() / "types/gobos/mine.png");
    fs::copy_file(gobo_dir / "dots.png", dir() / "secret.png");
    fs::create_symlink("../../secret.png", dir() / "types/gobos/link.png");
    const auto type_error = [&](const std::string& gobo) {
        const fs::path file = dir() / "types/t.json";
        write_text(file,
                   R"({"manufacturer": "Test", "name": "T",
          "gobo_wheels": [{"slots": [{"name": "Mine", "gobo": ")" +
                       gobo +
                       R"("}]}], "modes": [{"name": "Dimmer", "channels": [{"slot": 1, "attribute": "Dimmer"}]}]})");
        const auto type = io::load_fixture_type(file, gobo_dir);
        return type ? "loaded: " + type->gobo_wheels.at(0).slots.at(1).gobo : type.error().message;
    };
    const std::string at = (dir() / "types/t.json").string() + ": gobo_wheels[0].slots[0].gobo: ";
    EXPECT_EQ(type_error("gobos/mine.png"), "loaded: " + (dir() / "types/gobos/mine.png").string());
    EXPECT_EQ(type_error("../secret.png"), at + "\"../secret.png\" leads out of the type file's folder");
    EXPECT_EQ(type_error((dir() / "secret.png").string()),
              at + "\"" + (dir() / "secret.png").string() +
                  "\" is an absolute path: files are named relative to the type file's folder, inside it");
    EXPECT_EQ(type_error("gobos/link.png"),
              at + "\"gobos/link.png\" is a link that leads out of the type file's folder");
}

TEST_F(PathRuleTest, AVenuesMeshesAndTheFilesTheyNameAreInItsFolder) {
    fs::create_directories(dir() / "venue/meshes");
    write_text(dir() / "prop.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    fs::create_symlink("../../prop.obj", dir() / "venue/meshes/link.obj");
    write_text(dir() / "secret.bin", triangle_buffer());
    write_text(dir() / "venue/meshes/triangle.bin", triangle_buffer());
    write_text(dir() / "venue/meshes/beside.gltf", gltf_naming("triangle.bin"));
    write_text(dir() / "venue/meshes/up.gltf", gltf_naming("../../secret.bin"));
    write_text(dir() / "venue/meshes/absolute.gltf", gltf_naming((dir() / "secret.bin").string()));
    const fs::path venue = dir() / "venue/venue.json";
    const auto venue_error = [&](const std::string& mesh) {
        write_text(venue, R"({"objects": [{"name": "prop", "type": "mesh", "file": ")" + mesh +
                              R"("}], "cameras": [{"name": "foh", "position": [0, -10, 3]}]})");
        const auto loaded = io::load_venue(venue);
        return loaded ? "loaded " + std::to_string(loaded->meshes.at(0).indices.size() / 3) + " triangle"
                      : loaded.error().message;
    };
    const std::string at = venue.string() + ": objects[0].file: ";
    EXPECT_EQ(venue_error("meshes/beside.gltf"), "loaded 1 triangle");
    EXPECT_EQ(venue_error("../prop.obj"), at + "\"../prop.obj\" leads out of the venue file's folder");
    EXPECT_EQ(venue_error((dir() / "prop.obj").string()),
              at + "\"" + (dir() / "prop.obj").string() +
                  "\" is an absolute path: files are named relative to the venue file's folder, inside it");
    EXPECT_EQ(venue_error("meshes/link.obj"),
              at + "\"meshes/link.obj\" is a link that leads out of the venue file's folder");
    // The mesh itself inside, the buffer it names outside: read, before, from wherever it said.
    EXPECT_EQ(venue_error("meshes/up.gltf"), at + (dir() / "venue/meshes/up.gltf").string() + ": names the file \"" +
                                                 (dir() / "venue/meshes/").string() +
                                                 "../../secret.bin\", outside the folder " +
                                                 (dir() / "venue").string());
    // An absolute name is taken inside the mesh's folder, as assimp reads it, where there is none.
    EXPECT_EQ(venue_error("meshes/absolute.gltf"), at + (dir() / "venue/meshes/absolute.gltf").string() +
                                                       ": cannot read mesh: GLTF: could not open referenced file \"" +
                                                       (dir() / "secret.bin").string() + "\"");
}

// A show is the designer's own file: its venue and types may be anywhere (docs/show-format.md).
TEST_F(PathRuleTest, AShowNamesItsVenueAndTypesWhereItLikes) {
    fs::create_directories(dir() / "types");
    fs::create_directories(dir() / "shows");
    fs::create_directories(dir() / "venues");
    write_text(dir() / "types/t.json", R"({"manufacturer": "Test", "name": "T",
      "modes": [{"name": "Dimmer", "channels": [{"slot": 1, "attribute": "Dimmer"}]}]})");
    write_text(dir() / "venues/v.json", R"({"objects": [{"name": "deck", "type": "box"}],
      "cameras": [{"name": "foh", "position": [0, -10, 3]}]})");
    write_text(dir() / "shows/show.json", R"({"venue": "../venues/v.json", "rig": {"fixture_types": {"t": ")" +
                                              (dir() / "types/t.json").string() + R"("},
      "fixtures": [{"number": 1, "name": "A", "type": "t", "address": 1}]}})");
    const auto show = io::load_show(dir() / "shows/show.json", gobo_dir);
    ASSERT_TRUE(show) << show.error().message;
    EXPECT_EQ(show->rig.types.at(0).name, "T");
}

// An SVG gobo is drawn from its own bytes, without a base to resolve names against, so librsvg
// loads nothing it names: not an image, not an XInclude of a file's text.
TEST_F(PathRuleTest, AnSvgGoboDrawsNothingItNames) {
    write_text(dir() / "empty.svg", R"(<svg xmlns="http://www.w3.org/2000/svg" width="64" height="64"/>)");
    write_text(dir() / "naming.svg", R"(<svg xmlns="http://www.w3.org/2000/svg"
        xmlns:xi="http://www.w3.org/2001/XInclude" xmlns:xlink="http://www.w3.org/1999/xlink" width="64" height="64">
      <image width="64" height="64" xlink:href="file://)" +
                                         (gobo_dir / "star.png").string() + R"("/>
      <image width="64" height="64" xlink:href="star.png"/>
      <text y="40" font-size="40"><xi:include href=")" +
                                         (gobo_dir / "README.md").string() + R"(" parse="text"/></text></svg>)");
    fs::copy_file(gobo_dir / "star.png", dir() / "star.png");
    const auto empty = io::load_gobo_image(dir() / "empty.svg");
    const auto naming = io::load_gobo_image(dir() / "naming.svg");
    ASSERT_TRUE(empty) << empty.error().message;
    ASSERT_TRUE(naming) << naming.error().message;
    EXPECT_EQ(naming->pixels, empty->pixels);
}

// ---------------------------------------------------------------------------------------------
// Archives: a mesh inside one reads nothing beside it; a member name twice is refused

// A glTF in an MVR read its buffer from any path it named (absolute, or relative to the current
// folder).
TEST_F(PathRuleTest, AMeshInAnArchiveReadsNothingBesideIt) {
    write_text(dir() / "secret.bin", triangle_buffer());
    const std::string scene = R"(<?xml version="1.0"?>
<GeneralSceneDescription verMajor="1" verMinor="6"><Scene><Layers><Layer name="Venue" uuid="1"><ChildList>
 <SceneObject name="Prop" uuid="2"><Geometries><Geometry3D fileName="prop.gltf"/></Geometries></SceneObject>
</ChildList></Layer></Layers></Scene></GeneralSceneDescription>)";
    const fs::path mvr = archive("scene.mvr", {{"GeneralSceneDescription.xml", scene},
                                               {"prop.gltf", gltf_naming((dir() / "secret.bin").string())}});
    EXPECT_EQ(error_of(io::load_venue(mvr)), mvr.string() + ": prop.gltf: names the file \"" +
                                                 (dir() / "secret.bin").string() +
                                                 "\": a mesh inside an archive must hold all of its data (a .glb, "
                                                 "a .3ds)");
}

// The first of two members was taken, silently, where another reader would take the second.
TEST_F(PathRuleTest, AnArchiveHoldingAMemberNameTwiceIsRefused) {
    const auto mvr = io::ZipArchive::open(shared_mvr, "MVR file");
    ASSERT_TRUE(mvr) << mvr.error().message;
    const auto gdtf_bytes = mvr->read(pendant, 1 << 20);
    ASSERT_TRUE(gdtf_bytes) << gdtf_bytes.error().message;
    const auto gdtf = io::ZipArchive::from_bytes(*gdtf_bytes, pendant, "GDTF file");
    ASSERT_TRUE(gdtf) << gdtf.error().message;
    std::vector<std::pair<std::string, std::string>> members;
    for (const std::string& name : gdtf->names()) {
        const auto bytes = gdtf->read(name, 1 << 20);
        ASSERT_TRUE(bytes) << bytes.error().message;
        members.emplace_back(name, *bytes);
    }
    // As it was, it loads; with a second description.xml (another fixture's), it is refused.
    archive("whole.gdtf", members);
    ASSERT_TRUE(io::load_fixture_type(dir() / "whole.gdtf")) << error_of(io::load_fixture_type(dir() / "whole.gdtf"));
    members.emplace_back("descriptioX.xml", "<GDTF><FixtureType Name=\"Other\"/></GDTF>");
    const fs::path twice = dir() / "twice.gdtf";
    write_text(twice, renamed(test::read_text(archive("twice.gdtf", members)), "descriptioX.xml", "description.xml"));
    EXPECT_EQ(error_of(io::load_fixture_type(twice)),
              twice.string() + ": not a GDTF file: the member \"description.xml\" is in the archive twice");

    const std::string scene = R"(<?xml version="1.0"?>
<GeneralSceneDescription verMajor="1" verMinor="6"><Scene><Layers/></Scene></GeneralSceneDescription>)";
    const fs::path scenes = dir() / "scenes.mvr";
    write_text(scenes, renamed(test::read_text(archive("scenes.mvr", {{"GeneralSceneDescription.xml", scene},
                                                                      {"GeneralSceneDescriptioX.xml", scene}})),
                               "GeneralSceneDescriptioX.xml", "GeneralSceneDescription.xml"));
    EXPECT_EQ(error_of(io::load_show(scenes, gobo_dir)),
              scenes.string() +
                  ": not an MVR file: the member \"GeneralSceneDescription.xml\" is in the archive twice");
    EXPECT_EQ(error_of(io::load_venue(scenes)),
              scenes.string() +
                  ": not an MVR file: the member \"GeneralSceneDescription.xml\" is in the archive twice");
}

}  // namespace
