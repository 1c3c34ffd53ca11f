// previs::io: MVR scenes. The shared Vectorworks export opens as a show (72 fixtures, their
// place and orientation against values worked out by hand from its XML, the patch previs gives
// them, the scene objects at their places, cameras inside the room); malformed archives and
// scene descriptions get exact messages; a show exported as MVR reads back to the same rig (the
// demo's built-in types as generated GDTFs, the opened MVR's own GDTF as its original bytes), and
// an import into an open show renumbers clashing fixtures and refuses a clashing patch whole.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "previs/core/projector.hpp"
#include "previs/core/rig_edit.hpp"
#include "previs/core/transform.hpp"
#include "previs/io/mvr_file.hpp"
#include "previs/io/show_file.hpp"
#include "previs/io/venue_file.hpp"
#include "temp_dir_test.hpp"
#include "test_files.hpp"
#include "zip_archive.hpp"

namespace fs = std::filesystem;
using namespace previs;

namespace {

const fs::path source_dir = PREVIS_SOURCE_DIR;
const fs::path gobo_dir = source_dir / "gobos";
const fs::path demo_show = source_dir / "venues/demo/show.json";
// The real Vectorworks export (tests/data/exchange, SOURCES.md there).
const fs::path shared_mvr = source_dir / "tests/data/exchange/python-mvr-scene_objects.mvr";
const std::string pendant = "Custom@Light Instr Light Source Pendant 44deg.gdtf";

std::string error_of(const auto& result) { return result ? std::string("(no error)") : result.error().message; }

void expect_near(const glm::vec3& actual, const glm::vec3& expected, float tolerance, const std::string& what) {
    SCOPED_TRACE(what);
    EXPECT_NEAR(actual.x, expected.x, tolerance);
    EXPECT_NEAR(actual.y, expected.y, tolerance);
    EXPECT_NEAR(actual.z, expected.z, tolerance);
}

// The same fixtures in the same order: number, name, type (by its name), mode, patch, place and
// orientation (compared as rotations: Euler angles of one rotation can differ).
void expect_same_rig(const Show& a, const Show& b) {
    ASSERT_EQ(a.rig.fixtures.size(), b.rig.fixtures.size());
    for (std::size_t i = 0; i < a.rig.fixtures.size(); ++i) {
        const Fixture& fa = a.rig.fixtures[i];
        const Fixture& fb = b.rig.fixtures[i];
        SCOPED_TRACE(fa.name);
        EXPECT_EQ(fa.number, fb.number);
        EXPECT_EQ(fa.name, fb.name);
        EXPECT_EQ(a.rig.types[fa.type].manufacturer, b.rig.types[fb.type].manufacturer);
        EXPECT_EQ(a.rig.types[fa.type].name, b.rig.types[fb.type].name);
        EXPECT_EQ(fa.mode, fb.mode);
        EXPECT_EQ(fa.universe, fb.universe);
        EXPECT_EQ(fa.address, fb.address);
        expect_near(fa.position, fb.position, 1e-4f, "position");
        const glm::mat3 ra = euler_rotation(fa.mounting_deg), rb = euler_rotation(fb.mounting_deg);
        for (int c = 0; c < 3; ++c) expect_near(ra[c], rb[c], 1e-5f, "orientation");
    }
}

class MvrFileTest : public test::TempDirTest {
protected:
    MvrFileTest() : TempDirTest("previs-mvr-") {}

    // An MVR of these entries (name, contents) in the test's folder.
    fs::path archive(const std::string& name, const std::vector<std::pair<std::string, std::string>>& entries) {
        const fs::path file = dir_ / name;
        const auto bytes = io::zip_bytes(entries, name);
        EXPECT_TRUE(bytes) << error_of(bytes);
        test::write_text(file, bytes ? *bytes : "");
        return file;
    }

    // An MVR of one scene description (inside <Scene><Layers>...) and the pendant's GDTF.
    fs::path scene(const std::string& layers) {
        const auto gdtf = io::ZipArchive::open(shared_mvr, "MVR file")->read(pendant, 1 << 20);
        EXPECT_TRUE(gdtf) << error_of(gdtf);
        return archive("scene.mvr", {{"GeneralSceneDescription.xml",
                                      "<?xml version=\"1.0\"?>\n<GeneralSceneDescription verMajor=\"1\" verMinor=\"6\">"
                                      "<Scene><Layers>" +
                                          layers + "</Layers></Scene></GeneralSceneDescription>"},
                                     {pendant, gdtf ? *gdtf : ""}});
    }
};

// One pendant in a layer, with this matrix and address.
std::string pendant_layer(const std::string& matrix, const std::string& address, const std::string& id = "") {
    return "<Layer name=\"L\" uuid=\"1\"><ChildList><Fixture name=\"P\" uuid=\"2\"><Matrix>" + matrix +
           "</Matrix><GDTFSpec>Custom@Light Instr Light Source Pendant 44deg</GDTFSpec><GDTFMode>DMX Mode</GDTFMode>"
           "<Addresses><Address break=\"0\">" +
           address + "</Address></Addresses><FixtureID>" + id + "</FixtureID></Fixture></ChildList></Layer>";
}

const std::string identity = "{1,0,0}{0,1,0}{0,0,1}{0,0,0}";

TEST_F(MvrFileTest, TheVectorworksSceneOpensAsAShow) {
    ASSERT_TRUE(fs::exists(shared_mvr)) << shared_mvr;
    std::vector<std::string> notes;
    const auto show = io::load_mvr_show(shared_mvr, gobo_dir, &notes);
    ASSERT_TRUE(show) << error_of(show);
    EXPECT_EQ(show->venue_file, "python-mvr-scene_objects.mvr");
    ASSERT_EQ(show->rig.types.size(), 1u);
    ASSERT_EQ(show->type_refs.size(), 1u);
    EXPECT_EQ(show->type_refs[0].file, "python-mvr-scene_objects.mvr/" + pendant);
    EXPECT_EQ(show->type_refs[0].name, "Custom@Light Instr Light Source Pendant 44deg");
    EXPECT_EQ(show->rig.types[0].name, "Light Source Pendant 44deg");
    ASSERT_EQ(show->rig.fixtures.size(), 72u);
    ASSERT_EQ(show->fixture_states.size(), 72u);
    // The file's FixtureIDs are empty and its addresses 0 (not patched): numbered 1..72 in file
    // order, each at the first free address after the ones before.
    EXPECT_EQ(notes, (std::vector<std::string>{
                         "72 fixtures without a DMX address: patched at the first free addresses",
                         "72 fixtures without a FixtureID the rig could take: numbered after the highest"}));
    const int footprint = show->rig.types[0].find_mode("DMX Mode")->footprint;
    for (std::size_t i = 0; i < 72; ++i) {
        const Fixture& f = show->rig.fixtures[i];
        EXPECT_EQ(f.number, int(i) + 1);
        EXPECT_EQ(f.name, "Light Source Pendant 44deg " + std::to_string(i + 1));
        EXPECT_EQ(f.mode, "DMX Mode");
        EXPECT_EQ(f.universe, 1 + int(i) * footprint / 512);
        EXPECT_EQ(f.address, 1 + int(i) * footprint % 512);
        EXPECT_EQ(show->fixture_states[i].dimmer, 0.0f);
    }

    // The first Fixture: <Matrix>{0,-1,0}{1,0,0}{0,0,1}{-14198.6,7189.121829,8026.4}: its X
    // axis along world -Y, its Y along +X, Z up: turned -90 degrees about Z, hung; the GDTF's
    // origin at that offset in metres, the lens below it by the type's geometry.
    const Fixture& first = show->rig.fixtures[0];
    const FixtureType& type = show->rig.types[0];
    expect_near(first.mounting_deg, {0.0f, 0.0f, -90.0f}, 1e-4f, "mounting");
    const glm::mat3 turned = euler_rotation(first.mounting_deg);
    expect_near(turned[0], {0.0f, -1.0f, 0.0f}, 1e-6f, "local X");
    expect_near(turned[1], {1.0f, 0.0f, 0.0f}, 1e-6f, "local Y");
    expect_near(turned[2], {0.0f, 0.0f, 1.0f}, 1e-6f, "local Z");
    expect_near(mount_point(type, first.mounting_deg, first.position), {-14.1986f, 7.189121829f, 8.0264f}, 1e-5f,
                "mount point");
    // The pendant's GDTF puts its Body axis, where its head turns, 0.20955 m below its origin.
    expect_near(lens_in_base(type), {0.0f, 0.0f, -0.20955f}, 1e-6f, "the type's lens");
    expect_near(first.position, {-14.1986f, 7.189121829f, 7.81685f}, 1e-5f, "lens");
    // Aimed at its FocusPoint A1, {-14198.6,7189.121829,2438.4}, straight below it.
    const glm::mat4 head = head_transform(first.position, first.mounting_deg, show->fixture_states[0].pan_deg,
                                          show->fixture_states[0].tilt_deg);
    expect_near(-glm::vec3(head[2]), {0.0f, 0.0f, -1.0f}, 1e-6f, "beam axis");
    // The 72nd: {-101.5238,-8281.014553,8026.4}.
    expect_near(mount_point(type, show->rig.fixtures[71].mounting_deg, show->rig.fixtures[71].position),
                {-0.1015238f, -8.281014553f, 8.0264f}, 1e-5f, "the last mount point");

    // 28 SceneObjects with a glb each (the 72 focus points' own glb markers are not drawn).
    EXPECT_EQ(show->venue.objects.size(), 28u);
    ASSERT_EQ(show->venue.cameras.size(), 3u);
    EXPECT_EQ(show->venue.cameras[0].name, "foh");
    EXPECT_EQ(show->venue.cameras[1].name, "top");
    EXPECT_EQ(show->venue.cameras[2].name, "side");
    // The room is closed (floor, walls, ceiling): every camera inside it, looking at the rig.
    const Aabb room = show->venue.bounds();
    for (const Camera& c : show->venue.cameras) {
        SCOPED_TRACE(c.name);
        for (int axis = 0; axis < 3; ++axis) {
            EXPECT_GT(c.position[axis], room.min[axis]);
            EXPECT_LT(c.position[axis], room.max[axis]);
        }
    }
}

TEST_F(MvrFileTest, SceneObjectsAtTheirPlacesInMetresZUp) {
    const auto venue = io::load_venue(shared_mvr);
    ASSERT_TRUE(venue) << error_of(venue);
    ASSERT_EQ(venue->objects.size(), 28u);
    // The second SceneObject: 8ba8fdd7...glb at {-14706.6,-1371.6,4572}. Its glTF (metres, Y
    // up) spans x +-0.0762, y +-4.572, z +-9.144: a wall 9.144 m high along the room's Y.
    const VenueObject& wall = venue->objects[1];
    expect_near(glm::vec3(wall.model[3]), {-14.7066f, -1.3716f, 4.572f}, 1e-5f, "offset");
    const Aabb bounds = transformed_bounds(venue->meshes[wall.mesh].bounds(), wall.model);
    expect_near(bounds.min, {-14.7828f, -10.5156f, 0.0f}, 1e-4f, "min");
    expect_near(bounds.max, {-14.6304f, 7.7724f, 9.144f}, 1e-4f, "max");
}

// A GroupObject's matrix turns and moves what it holds: a SceneObject, a Symbol instancing a
// Symdef and a Fixture. The 3DS (the pendant GDTF's body, in millimetres as the spec says) comes
// out in metres, the glTF (metres, Y up) turned to Z up.
TEST_F(MvrFileTest, GroupsAndSymbolsComposeTheirMatrices) {
    const auto shared = io::ZipArchive::open(shared_mvr, "MVR file");
    ASSERT_TRUE(shared) << error_of(shared);
    const auto gdtf = shared->read(pendant, 1 << 20);
    ASSERT_TRUE(gdtf) << error_of(gdtf);
    const auto body = io::ZipArchive::from_bytes(*gdtf, "pendant", "GDTF file")->read("models/3ds/Body.3ds", 1 << 20);
    ASSERT_TRUE(body) << error_of(body);
    // The wall of the room: x +-0.0762, y +-4.572, z +-9.144 m in its glTF.
    const auto wall = shared->read("8ba8fdd7-690e-406b-b7de-fa7e1a02e9f1.glb", 1 << 20);
    ASSERT_TRUE(wall) << error_of(wall);
    // Turned 90 degrees about Z (X to +Y, Y to -X) and moved 1 m along X.
    const std::string group = "{0,1,0}{-1,0,0}{0,0,1}{1000,0,0}";
    const fs::path file = archive(
        "group.mvr",
        {{"GeneralSceneDescription.xml",
          "<GeneralSceneDescription verMajor=\"1\" verMinor=\"6\"><Scene><AUXData><Symdef uuid=\"S\" name=\"wall\">"
          "<ChildList><Geometry3D fileName=\"wall.glb\"><Matrix>{1,0,0}{0,1,0}{0,0,1}{0,0,500}</Matrix></Geometry3D>"
          "</ChildList></Symdef></AUXData><Layers><Layer name=\"L\" uuid=\"1\"><ChildList>"
          "<GroupObject name=\"G\" uuid=\"2\"><Matrix>" +
              group +
              "</Matrix><ChildList>"
              "<SceneObject name=\"body\" uuid=\"3\"><Matrix>{1,0,0}{0,1,0}{0,0,1}{0,2000,0}</Matrix>"
              "<Geometries><Geometry3D fileName=\"body.3ds\"/></Geometries></SceneObject>"
              "<Truss name=\"wall\" uuid=\"4\"><Geometries><Symbol uuid=\"5\" symdef=\"S\">"
              "<Matrix>{1,0,0}{0,1,0}{0,0,1}{0,0,4572}</Matrix></Symbol></Geometries></Truss>"
              "<Fixture name=\"P\" uuid=\"6\"><Matrix>{1,0,0}{0,1,0}{0,0,1}{3000,0,6000}</Matrix>"
              "<GDTFSpec>" +
              pendant +
              "</GDTFSpec><GDTFMode>DMX Mode</GDTFMode><FixtureID>7</FixtureID>"
              "<Addresses><Address break=\"0\">1.10</Address></Addresses></Fixture>"
              "</ChildList></GroupObject></ChildList></Layer></Layers></Scene></GeneralSceneDescription>"},
         {pendant, *gdtf},
         {"body.3ds", *body},
         {"wall.glb", *wall}});
    const auto show = io::load_show(file, gobo_dir);
    ASSERT_TRUE(show) << error_of(show);
    ASSERT_EQ(show->venue.objects.size(), 2u);
    // The body's origin at the group's (1, 0, 0) m plus the turned (0, 2, 0): (-1, 0, 0).
    const VenueObject& placed = show->venue.objects[0];
    EXPECT_EQ(placed.name, "body");
    expect_near(glm::vec3(placed.model[3]), {-1.0f, 0.0f, 0.0f}, 1e-6f, "body origin");
    // The GDTF's Model says the body is 0.238 x 0.238 x 0.419 m: its 3DS read in millimetres.
    const Aabb b = transformed_bounds(show->venue.meshes[placed.mesh].bounds(), placed.model);
    EXPECT_NEAR(b.max.x - b.min.x, 0.238f, 0.002f);
    EXPECT_NEAR(b.max.y - b.min.y, 0.238f, 0.002f);
    EXPECT_NEAR(b.max.z - b.min.z, 0.419f, 0.002f);
    // The wall, turned with the group: 18.288 m long along X now, 0.1524 m thick along Y, 9.144
    // m high from 4.572 + 0.5 - 4.572 m up.
    const VenueObject& turned = show->venue.objects[1];
    EXPECT_EQ(turned.name, "wall");
    const Aabb w = transformed_bounds(show->venue.meshes[turned.mesh].bounds(), turned.model);
    expect_near(w.min, {1.0f - 9.144f, -0.0762f, 0.5f}, 1e-4f, "wall min");
    expect_near(w.max, {1.0f + 9.144f, 0.0762f, 9.644f}, 1e-4f, "wall max");
    // The fixture: its mount point (1, 0, 0) + turned (3, 0, 0) = (1, 3, 6) m, turned 90 degrees.
    ASSERT_EQ(show->rig.fixtures.size(), 1u);
    const Fixture& f = show->rig.fixtures[0];
    EXPECT_EQ(f.number, 7);
    EXPECT_EQ(f.universe, 1);
    EXPECT_EQ(f.address, 10);
    expect_near(f.mounting_deg, {0.0f, 0.0f, 90.0f}, 1e-4f, "mounting");
    expect_near(mount_point(show->rig.types[0], f.mounting_deg, f.position), {1.0f, 3.0f, 6.0f}, 1e-5f, "mount point");
}

TEST_F(MvrFileTest, MalformedArchivesGetExactMessages) {
    const fs::path text = dir_ / "text.mvr";
    test::write_text(text, "not a zip at all");
    EXPECT_EQ(error_of(io::load_show(text, gobo_dir)), text.string() + ": not an MVR file: not a zip archive");

    const fs::path empty = archive("empty.mvr", {{"readme.txt", "no scene"}});
    EXPECT_EQ(error_of(io::load_show(empty, gobo_dir)),
              empty.string() + ": not an MVR file: no GeneralSceneDescription.xml in the archive");

    const std::string whole = test::read_text(shared_mvr);
    const fs::path truncated = dir_ / "truncated.mvr";
    test::write_text(truncated, whole.substr(0, whole.size() / 2));
    EXPECT_EQ(error_of(io::load_show(truncated, gobo_dir)),
              truncated.string() + ": not an MVR file: not a zip archive");

    const fs::path missing = dir_ / "missing.mvr";
    EXPECT_EQ(error_of(io::load_show(missing, gobo_dir)), missing.string() + ": no such MVR file");
}

TEST_F(MvrFileTest, BadSceneDescriptionsNameTheElement) {
    const std::string where = (dir_ / "scene.mvr").string() + ": GeneralSceneDescription.xml: ";
    const std::string fixture = "GeneralSceneDescription/Scene/Layers/Layer[name=L]/ChildList/Fixture[name=P]";
    EXPECT_EQ(error_of(io::load_show(scene(pendant_layer("{1,0,0}{0,1,0}{0,0,1}", "1")), gobo_dir)),
              where + fixture +
                  "/Matrix: expected {u1,u2,u3}{v1,v2,v3}{w1,w2,w3}{o1,o2,o3}, got \"{1,0,0}{0,1,0}{0,0,1}\"");
    EXPECT_EQ(error_of(io::load_show(scene(pendant_layer("{1,0,0}{0,1,0}{0,0,1}{0,0,nan}", "1")), gobo_dir)),
              where + fixture +
                  "/Matrix: expected {u1,u2,u3}{v1,v2,v3}{w1,w2,w3}{o1,o2,o3}, got \"{1,0,0}{0,1,0}{0,0,1}{0,0,nan}\"");
    EXPECT_EQ(error_of(io::load_show(scene(pendant_layer("{1,0,0}{0,1,0}{0,0,1}{0,0,2e6}", "1")), gobo_dir)),
              where + fixture + "/Matrix: offset (0, 0, 2e+06) mm is more than 1e+06 mm from the origin");
    EXPECT_EQ(error_of(io::load_show(scene(pendant_layer("{1,0,0}{1,0,0}{0,0,1}{0,0,0}", "1")), gobo_dir)),
              where + fixture + ": Matrix: not a rotation (axes (1, 0, 0), (1, 0, 0), (0, 0, 1))");
    EXPECT_EQ(error_of(io::load_show(scene(pendant_layer(identity, "32767489")), gobo_dir)),
              where + fixture + "/Addresses/Address: address 32767489 is out of range [0, 32767488]");
    EXPECT_EQ(error_of(io::load_show(scene(pendant_layer(identity, "2.513")), gobo_dir)),
              where + fixture + "/Addresses/Address: address 2.513 is out of range [1.1, 63999.512]");
    EXPECT_EQ(error_of(io::load_show(scene(pendant_layer(identity, "one")), gobo_dir)),
              where + fixture + "/Addresses/Address: expected an absolute DMX address or UNIVERSE.SLOT, got \"one\"");

    std::string other_gdtf = pendant_layer(identity, "1");
    other_gdtf.replace(other_gdtf.find("Custom@Light Instr"), 6, "Other");
    EXPECT_EQ(error_of(io::load_show(scene(other_gdtf), gobo_dir)),
              where + fixture + "/GDTFSpec: no GDTF \"Other@Light Instr Light Source Pendant 44deg\" in the archive");
    std::string other_mode = pendant_layer(identity, "1");
    other_mode.replace(other_mode.find("DMX Mode"), 8, "Mode 9");
    EXPECT_EQ(error_of(io::load_show(scene(other_mode), gobo_dir)),
              where + fixture + "/GDTFMode: unknown DMX mode \"Mode 9\" (" + (dir_ / "scene.mvr").string() + "/" +
                  pendant + " has \"DMX Mode\")");

    // Unnamed elements are named by their place among their kind (each path built as the list is
    // read, not by counting back over the siblings again): the second group's second fixture.
    std::string unnamed = pendant_layer(identity, "1");
    const std::string named = "<Fixture name=\"P\"";
    unnamed.replace(unnamed.find(named), named.size(), "<GroupObject/><GroupObject><ChildList><Fixture");
    unnamed.replace(unnamed.find("</ChildList></Layer>"), 20, "</ChildList></GroupObject></ChildList></Layer>");
    unnamed.replace(unnamed.find("DMX Mode"), 8, "Mode 9");
    const std::string good = "<Fixture uuid=\"9\"><GDTFSpec>" + pendant.substr(0, pendant.size() - 5) +
                             "</GDTFSpec><GDTFMode>DMX Mode</GDTFMode></Fixture>";
    unnamed.insert(unnamed.find("<Fixture uuid=\"2\""), good);
    EXPECT_EQ(error_of(io::load_show(scene(unnamed), gobo_dir)),
              where +
                  "GeneralSceneDescription/Scene/Layers/Layer[name=L]/ChildList/GroupObject[2]/ChildList/Fixture[2]"
                  "/GDTFMode: unknown DMX mode \"Mode 9\" (" +
                  (dir_ / "scene.mvr").string() + "/" + pendant + " has \"DMX Mode\")");
    const fs::path obj =
        archive("scene.mvr",
                {{"GeneralSceneDescription.xml",
                  "<GeneralSceneDescription><Scene><Layers><Layer name=\"L\"><ChildList><SceneObject/>"
                  "<SceneObject><Geometries><Geometry3D fileName=\"a.obj\"/><Geometry3D fileName=\"b.obj\"/>"
                  "</Geometries></SceneObject></ChildList></Layer></Layers></Scene></GeneralSceneDescription>"},
                 {"a.obj", "o a"},
                 {"b.obj", "o b"}});
    EXPECT_EQ(error_of(io::load_show(obj, gobo_dir)),
              where +
                  "GeneralSceneDescription/Scene/Layers/Layer[name=L]/ChildList/SceneObject[2]/Geometries/"
                  "Geometry3D[1]: fileName: \"a.obj\" is neither 3DS nor glTF");

    const std::string object =
        "<Layer name=\"L\" uuid=\"1\"><ChildList><SceneObject name=\"S\" uuid=\"3\"><Geometries>"
        "<Geometry3D fileName=\"gone.glb\"/></Geometries></SceneObject></ChildList></Layer>";
    EXPECT_EQ(
        error_of(io::load_show(scene(object), gobo_dir)),
        where +
            "GeneralSceneDescription/Scene/Layers/Layer[name=L]/ChildList/SceneObject[name=S]/Geometries/Geometry3D: "
            "fileName: no file \"gone.glb\" in the archive");
    // Groups in groups, deeper than any XML previs reads.
    std::string deep = "<Layer><ChildList>";
    for (int i = 0; i < 40; ++i) deep += "<GroupObject><ChildList>";
    for (int i = 0; i < 40; ++i) deep += "</ChildList></GroupObject>";
    EXPECT_EQ(error_of(io::load_show(scene(deep + "</ChildList></Layer>"), gobo_dir)),
              (dir_ / "scene.mvr").string() + ": GeneralSceneDescription.xml: elements nested more than 64 deep");
    const fs::path broken =
        archive("broken.mvr", {{"GeneralSceneDescription.xml", "<GeneralSceneDescription><Scene>"}});
    EXPECT_EQ(error_of(io::load_show(broken, gobo_dir)),
              broken.string() + ": GeneralSceneDescription.xml: not XML: Start-end tags mismatch at byte 31");
    // A Symdef that instances itself would never end.
    const fs::path loop = archive(
        "scene.mvr",
        {{"GeneralSceneDescription.xml",
          "<GeneralSceneDescription><Scene><AUXData><Symdef uuid=\"S\"><ChildList><Symbol uuid=\"4\" symdef=\"S\"/>"
          "</ChildList></Symdef></AUXData><Layers><Layer><ChildList><SceneObject><Geometries><Symbol uuid=\"5\" "
          "symdef=\"S\"/></Geometries></SceneObject></ChildList></Layer></Layers></Scene></GeneralSceneDescription>"}});
    EXPECT_EQ(error_of(io::load_show(loop, gobo_dir)),
              where +
                  "GeneralSceneDescription/Scene/AUXData/Symdef/ChildList/Symbol: Symbols nested more than 16 deep");
}

// The export's scene description, exactly: a fixture's matrix is its mount point in millimetres
// (the GDTF's origin, as it was read), its address absolute, its number the FixtureID, its focus
// where its beam meets the floor (straight down: the look of a plot opened dark).
TEST_F(MvrFileTest, TheExportedSceneDescriptionIsExact) {
    const auto show =
        io::load_show(scene(pendant_layer("{0,-1,0}{1,0,0}{0,0,1}{1000,2000.5,6000}", "2.10", "5")), gobo_dir);
    ASSERT_TRUE(show) << error_of(show);
    const auto bytes = io::mvr_bytes(*show, dir_, "out.mvr");
    ASSERT_TRUE(bytes) << error_of(bytes);
    const auto archive = io::ZipArchive::from_bytes(*bytes, "out.mvr", "MVR file");
    ASSERT_TRUE(archive) << error_of(archive);
    EXPECT_EQ(archive->names(), (std::vector<std::string>{"GeneralSceneDescription.xml", pendant, "mesh-0.glb"}));
    EXPECT_EQ(archive->read("GeneralSceneDescription.xml", 1 << 20).value_or(""),
              R"(<?xml version="1.0" encoding="UTF-8"?>
<GeneralSceneDescription verMajor="1" verMinor="6" provider="previs">
  <Scene>
    <Layers>
      <Layer name="Venue" uuid="F183119D-26A2-4AB9-9E42-BB51CD6F2A13">
        <ChildList>
          <SceneObject name="floor" uuid="F66C7D97-2AE0-479A-8570-0A11D3D01337">
            <Matrix>{1,0,0}{0,1,0}{0,0,1}{1000,2000.5,0}</Matrix>
            <Geometries>
              <Geometry3D fileName="mesh-0.glb" />
            </Geometries>
          </SceneObject>
        </ChildList>
      </Layer>
      <Layer name="Rig" uuid="6D7CAC8D-CEB1-4E08-9009-08076440F0AD">
        <ChildList>
          <FocusPoint name="Focus 5" uuid="477CA70C-4CA9-44C5-AF32-F0F905A26345">
            <Matrix>{1,0,0}{0,1,0}{0,0,1}{1000,2000.5,0}</Matrix>
            <Geometries />
          </FocusPoint>
          <Fixture name="P" uuid="DDF78209-0C30-439F-ACA9-0F7863287351">
            <Matrix>{0,-1,0}{1,0,0}{0,0,1}{1000,2000.5,6000}</Matrix>
            <GDTFSpec>Custom@Light Instr Light Source Pendant 44deg.gdtf</GDTFSpec>
            <GDTFMode>DMX Mode</GDTFMode>
            <Focus>477CA70C-4CA9-44C5-AF32-F0F905A26345</Focus>
            <Addresses>
              <Address break="0">522</Address>
            </Addresses>
            <FixtureID>5</FixtureID>
            <FixtureIDNumeric>5</FixtureIDNumeric>
            <UnitNumber>0</UnitNumber>
          </Fixture>
        </ChildList>
      </Layer>
    </Layers>
  </Scene>
</GeneralSceneDescription>
)");
}

TEST_F(MvrFileTest, TheDemoShowExportsAndReadsBackToTheSameRig) {
    const auto demo = io::load_show(demo_show, gobo_dir);
    ASSERT_TRUE(demo) << error_of(demo);
    const fs::path file = dir_ / "demo.mvr";
    ASSERT_TRUE(io::save_mvr(file, *demo, demo_show.parent_path()));
    const auto back = io::load_mvr_show(file, gobo_dir);
    ASSERT_TRUE(back) << error_of(back);
    expect_same_rig(*demo, *back);
    EXPECT_EQ(back->rig.types.size(), demo->rig.types.size());
    // Every venue object, its mesh and place: the box deck 12 x 8 x 1 m under z = 0.
    ASSERT_EQ(back->venue.objects.size(), demo->venue.objects.size());
    const Aabb deck =
        transformed_bounds(back->venue.meshes[back->venue.objects[0].mesh].bounds(), back->venue.objects[0].model);
    expect_near(deck.min, {-6.0f, -4.0f, -1.0f}, 1e-5f, "deck min");
    expect_near(deck.max, {6.0f, 4.0f, 0.0f}, 1e-5f, "deck max");
    // Each fixture aimed where it was: its beam's axis through the same focus point (the fixed
    // profiles too: their GDTF keeps their travel in virtual Pan and Tilt channels).
    for (std::size_t i = 0; i < demo->rig.fixtures.size(); ++i) {
        const FixtureType& read_back = back->rig.types[back->rig.fixtures[i].type];
        if (read_back.luminous_flux_lm == 0.0f) continue;  // the hazer: no beam
        const auto axis = [](const Show& show, std::size_t k) {
            const Fixture& f = show.rig.fixtures[k];
            const FixtureState& look = show.fixture_states[k];
            return -glm::normalize(
                glm::vec3(head_transform(f.position, f.mounting_deg, look.pan_deg, look.tilt_deg)[2]));
        };
        expect_near(axis(*back, i), axis(*demo, i), 1e-3f, "beam axis of " + demo->rig.fixtures[i].name);
    }
    // The same file twice: the export is deterministic.
    const fs::path again = dir_ / "again.mvr";
    ASSERT_TRUE(io::save_mvr(again, *demo, demo_show.parent_path()));
    EXPECT_EQ(test::read_text(file), test::read_text(again));
}

TEST_F(MvrFileTest, TheOpenedSceneExportsWithItsOwnGdtf) {
    const auto opened = io::load_show(shared_mvr, gobo_dir);
    ASSERT_TRUE(opened) << error_of(opened);
    const fs::path file = dir_ / "again.mvr";
    ASSERT_TRUE(io::save_mvr(file, *opened, shared_mvr.parent_path()));
    const auto archive = io::ZipArchive::open(file, "MVR file");
    ASSERT_TRUE(archive) << error_of(archive);
    const auto original = io::ZipArchive::open(shared_mvr, "MVR file")->read(pendant, 1 << 20);
    EXPECT_EQ(archive->read(pendant, 1 << 20).value_or(""), original.value_or("-"));
    const auto back = io::load_show(file, gobo_dir);
    ASSERT_TRUE(back) << error_of(back);
    expect_same_rig(*opened, *back);
    EXPECT_EQ(back->venue.objects.size(), 28u);
}

TEST_F(MvrFileTest, AnOpenedSceneSavedAsAShowReloads) {
    fs::copy_file(shared_mvr, dir_ / "scene.mvr");
    const auto opened = io::load_show(dir_ / "scene.mvr", gobo_dir);
    ASSERT_TRUE(opened) << error_of(opened);
    ASSERT_TRUE(io::save_show(dir_ / "show.json", *opened));
    const std::string json = test::read_text(dir_ / "show.json");
    EXPECT_NE(json.find("\"venue\": \"scene.mvr\""), std::string::npos) << json.substr(0, 300);
    EXPECT_NE(json.find("\"scene.mvr/" + pendant + "\""), std::string::npos) << json.substr(0, 300);
    const auto back = io::load_show(dir_ / "show.json", gobo_dir);
    ASSERT_TRUE(back) << error_of(back);
    expect_same_rig(*opened, *back);
    EXPECT_EQ(back->venue.objects.size(), 28u);
}

TEST_F(MvrFileTest, ImportRenumbersClashesAndRefusesAClashingPatchWhole) {
    auto show = io::load_show(demo_show, gobo_dir);
    ASSERT_TRUE(show) << error_of(show);
    const Show before = *show;
    // The pendant at 9.1 as fixture 101, which the demo has already: numbered after its highest.
    const fs::path file = scene(pendant_layer("{1,0,0}{0,1,0}{0,0,1}{1000,2000,5000}", "9.1", "101"));
    std::vector<std::string> notes;
    const auto imported = io::import_mvr(*show, file, dir_, gobo_dir, &notes);
    ASSERT_TRUE(imported) << error_of(imported);
    ASSERT_EQ(show->rig.fixtures.size(), before.rig.fixtures.size() + 1);
    const Fixture& added = show->rig.fixtures.back();
    int highest = 0;
    for (const Fixture& f : before.rig.fixtures) highest = std::max(highest, f.number);
    EXPECT_EQ(added.number, highest + 1);
    EXPECT_EQ(added.name, "P");
    EXPECT_EQ(added.universe, 9);
    EXPECT_EQ(added.address, 1);
    EXPECT_EQ(show->type_refs.back().file, "scene.mvr/" + pendant);
    EXPECT_EQ(show->venue.objects.size(), before.venue.objects.size());
    EXPECT_EQ(notes, (std::vector<std::string>{
                         "1 fixture without a FixtureID the rig could take: numbered after the highest"}));

    // At 1.1, where LED Spot 1 is: refused, nothing added.
    Show again = before;
    const fs::path clash = scene(pendant_layer(identity, "1", "900"));
    EXPECT_EQ(error_of(io::import_mvr(again, clash, dir_, gobo_dir)),
              clash.string() +
                  ": GeneralSceneDescription.xml: fixtures 101 \"LED Spot 1\" and 900 \"P\" overlap in "
                  "universe 1 at slots 1..1");
    EXPECT_EQ(again.rig, before.rig);
    EXPECT_EQ(again.type_refs, before.type_refs);
}


// Fixtures without an address take the first free slots in file order once every given address
// is taken, from universe 1 on, whatever their footprints: imported into the demo show (universe 1
// holds slots 1..140 and 201..208, universe 2 1..156, 201..212 and 301..303), a pendant (1 slot)
// given 1.180 and one given 1.400, Robe Vivas of 32 slots (mode 1) and 26 (mode 2) and pendants
// unpatched between them, the last Viva spilling over into universe 2 while the pendant after it
// still finds a slot in universe 1. (The values previs gave before the free-slot map.)
TEST_F(MvrFileTest, UnaddressedFixturesTakeTheFirstFreeSlotsInFileOrder) {
    auto show = io::load_show(demo_show, gobo_dir);
    ASSERT_TRUE(show) << error_of(show);
    const auto gdtf = io::ZipArchive::open(shared_mvr, "MVR file")->read(pendant, 1 << 20);
    ASSERT_TRUE(gdtf) << error_of(gdtf);
    const std::string viva_file = "Robe@Robin_Viva_CMY@libMVRgdtf-BugInChannelSetDmxJumps.gdtf";
    const std::string viva = test::read_text(source_dir / "tests/data/exchange" / viva_file);
    const std::string mode1 = "Mode 1 - Standard 16 bit", mode2 = "Mode 2 - Reduced 8 bit";
    struct Placed {
        std::string spec, mode, address;
    };
    const std::string p = "Custom@Light Instr Light Source Pendant 44deg";
    const std::vector<Placed> placed = {{viva_file, mode1, "0"}, {p, "DMX Mode", "1.180"}, {viva_file, mode2, "0"},
                                        {p, "DMX Mode", "0"},    {viva_file, mode1, "0"},  {p, "DMX Mode", "1.400"},
                                        {viva_file, mode2, "0"}, {p, "DMX Mode", "0"},     {viva_file, mode1, "0"},
                                        {viva_file, mode1, "0"}, {viva_file, mode1, "0"},  {viva_file, mode1, "0"},
                                        {viva_file, mode1, "0"}, {viva_file, mode1, "0"},  {viva_file, mode1, "0"},
                                        {p, "DMX Mode", "0"}};
    std::string children;
    for (std::size_t i = 0; i < placed.size(); ++i)
        children += "<Fixture name=\"F" + std::to_string(i) + "\" uuid=\"" + std::to_string(i) +
                    "\"><Matrix>{1,0,0}{0,1,0}{0,0,1}{0,0,5000}</Matrix><GDTFSpec>" + placed[i].spec +
                    "</GDTFSpec><GDTFMode>" + placed[i].mode + "</GDTFMode><Addresses><Address break=\"0\">" +
                    placed[i].address + "</Address></Addresses><FixtureID>" + std::to_string(900 + i) +
                    "</FixtureID></Fixture>";
    const fs::path file =
        archive("mixed.mvr",
                {{"GeneralSceneDescription.xml",
                  "<GeneralSceneDescription verMajor=\"1\" verMinor=\"6\"><Scene><Layers><Layer name=\"L\" uuid=\"L\">"
                  "<ChildList>" +
                      children + "</ChildList></Layer></Layers></Scene></GeneralSceneDescription>"},
                 {pendant, *gdtf},
                 {viva_file, viva}});
    const std::size_t first = show->rig.fixtures.size();
    const auto imported = io::import_mvr(*show, file, dir_, gobo_dir);
    ASSERT_TRUE(imported) << error_of(imported);
    ASSERT_EQ(show->rig.fixtures.size(), first + placed.size());
    std::vector<std::pair<int, int>> patch;
    for (std::size_t i = first; i < show->rig.fixtures.size(); ++i)
        patch.emplace_back(show->rig.fixtures[i].universe, show->rig.fixtures[i].address);
    // 141..172, then 173..179 is too short for 26 slots, and 181..200 too; the pendants fill 173..175.
    EXPECT_EQ(patch, (std::vector<std::pair<int, int>>{{1, 141},
                                                       {1, 180},
                                                       {1, 209},
                                                       {1, 173},
                                                       {1, 235},
                                                       {1, 400},
                                                       {1, 267},
                                                       {1, 174},
                                                       {1, 293},
                                                       {1, 325},
                                                       {1, 357},
                                                       {1, 401},
                                                       {1, 433},
                                                       {1, 465},
                                                       {2, 157},
                                                       {1, 175}}));
}


// The light limit (docs/show-format.md, "Limits"), counted before a GDTF is read: a scene of 16,358
// pendants opens alone (unpatched: from 1.1 on), but imported into the demo's 27 fixtures they would
// make 16,385 lights, and the import is refused whole.
TEST_F(MvrFileTest, MoreLightsThanTheLimitAreRefused) {
    std::string children;
    for (int i = 0; i < 16358; ++i)
        children += "<Fixture name=\"P\" uuid=\"" + std::to_string(i) + "\"><GDTFSpec>" +
                    pendant.substr(0, pendant.size() - 5) + "</GDTFSpec><GDTFMode>DMX Mode</GDTFMode></Fixture>";
    const fs::path file = scene("<Layer name=\"L\" uuid=\"L\"><ChildList>" + children + "</ChildList></Layer>");
    const auto alone = io::load_show(file, gobo_dir);
    ASSERT_TRUE(alone) << error_of(alone);
    ASSERT_EQ(alone->rig.fixtures.size(), 16358u);
    EXPECT_EQ(alone->rig.fixtures.back().universe, 32);
    EXPECT_EQ(alone->rig.fixtures.back().address, 486);

    auto show = io::load_show(demo_show, gobo_dir);
    ASSERT_TRUE(show) << error_of(show);
    ASSERT_EQ(show->rig.fixtures.size(), 27u);
    const Show before = *show;
    EXPECT_EQ(error_of(io::import_mvr(*show, file, dir_, gobo_dir)),
              file.string() + ": GeneralSceneDescription.xml: 16385 lights, more than the 16384 a show may have");
    EXPECT_EQ(show->rig, before.rig);
}

}  // namespace
