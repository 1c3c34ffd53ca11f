// previs::io: show and venue files (the demo, every expected failure with its exact message,
// defaults, a show's own gobos through its own fixture type) and atomic image saves. Needs no GL; files go to a fresh temp folder.
#include <gtest/gtest.h>
#include <unistd.h>

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "previs/core/aim.hpp"
#include "previs/core/fixture_spot.hpp"
#include "previs/core/raycast.hpp"
#include "previs/core/rig_edit.hpp"
#include "previs/io/fixture_type_file.hpp"
#include "previs/io/gobo_file.hpp"
#include "previs/io/image_file.hpp"
#include "previs/io/mesh_file.hpp"
#include "previs/io/show_file.hpp"
#include "previs/io/venue_file.hpp"

#include "temp_dir_test.hpp"
#include "test_files.hpp"

namespace fs = std::filesystem;
using namespace previs;

namespace {

const fs::path source_dir = PREVIS_SOURCE_DIR;
const fs::path demo_show = source_dir / "venues/demo/show.json";
const fs::path gobo_dir = source_dir / "gobos";

using test::read_text;
using test::write_text;
using test::list_dir;

struct ReadImage {
    OIIO::ImageSpec spec;
    std::vector<float> pixels;
};

// Reads a whole image as float with OpenImageIO (no colour conversion).
ReadImage read_image(const fs::path& file) {
    ReadImage result;
    auto in = OIIO::ImageInput::open(file.string());
    if (!in) {
        ADD_FAILURE() << "cannot open " << file << ": " << OIIO::geterror();
        return result;
    }
    result.spec = in->spec();
    result.pixels.resize(std::size_t(result.spec.width) * result.spec.height * result.spec.nchannels);
    EXPECT_TRUE(in->read_image(0, 0, 0, result.spec.nchannels, OIIO::TypeDesc::FLOAT, result.pixels.data()))
        << in->geterror();
    return result;
}

// Writes an 8-bit PNG of `channels` channels from bytes, as they are (alpha not premultiplied).
void write_png(const fs::path& file, int width, int height, int channels, const std::vector<std::uint8_t>& bytes) {
    ASSERT_EQ(bytes.size(), std::size_t(width) * height * channels);
    fs::create_directories(file.parent_path());
    auto out = OIIO::ImageOutput::create(file.string());
    ASSERT_TRUE(out) << OIIO::geterror();
    OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::UINT8);
    spec.attribute("oiio:UnassociatedAlpha", 1);
    ASSERT_TRUE(out->open(file.string(), spec)) << out->geterror();
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, bytes.data())) << out->geterror();
    ASSERT_TRUE(out->close()) << out->geterror();
}

// A minimal valid venue: one material, one box, one camera.
const char* minimal_venue = R"({
  "materials": { "deck": { "albedo": [0.2, 0.2, 0.2] } },
  "objects": [ { "name": "deck", "type": "box", "size": [4, 4, 1], "material": "deck" } ],
  "cameras": [ { "name": "foh", "position": [0, -10, 3], "target": [0, 0, 1] } ]
})";

// Each test gets its own empty folder, removed afterwards.
class IoTest : public test::TempDirTest {
protected:
    IoTest() : TempDirTest("previs-io-") {}

    // Writes venue.json (minimal unless given) and show.json naming it and nothing else.
    fs::path write_show(const std::string& venue = minimal_venue) {
        write_text(dir_ / "venue.json", venue);
        const fs::path show = dir_ / "show.json";
        write_text(show, "{\n  \"venue\": \"venue.json\"\n}\n");
        return show;
    }

    // A show of one fixture of its own type "own" (own.json, beside the show) whose gobo wheel
    // holds one image, `gobo`: a path relative to the show's folder. Its look shows that gobo.
    fs::path write_own_gobo_show(const std::string& gobo) {
        write_text(dir_ / "venue.json", minimal_venue);
        write_text(dir_ / "own.json", R"({"manufacturer": "Test", "name": "Own",
          "gobo_wheels": [{"name": "Holder", "slots": [{"name": "Mine", "gobo": ")" +
                                          gobo + R"("}]}],
          "modes": [{"name": "Dimmer", "channels": [{"slot": 1, "attribute": "Dimmer"}]}]})");
        const fs::path show = dir_ / "show.json";
        write_text(show, R"({"venue": "venue.json", "rig": {"fixture_types": {"own": "own.json"},
          "fixtures": [{"number": 1, "name": "A", "type": "own", "address": 1, "look": {"gobo1": "Mine"}}]}})");
        return show;
    }

    // Loads a show expected to fail and returns its message.
    std::string load_error(const fs::path& show) {
        auto result = io::load_show(show, gobo_dir);
        if (result) {
            ADD_FAILURE() << show << " loaded, expected an error";
            return {};
        }
        return result.error().message;
    }

    std::string show_file() const { return (dir_ / "show.json").string(); }
    std::string venue_file() const { return (dir_ / "venue.json").string(); }
};

// ---------------------------------------------------------------------------------------------
// The demo show

TEST(DemoShow, Loads) {
    auto show = io::load_show(demo_show);
    ASSERT_TRUE(show) << show.error().message;

    // Every light is a fixture: the rig's 16 moving heads and the ten gobo profiles that were
    // plain spots; and the hazer.
    EXPECT_EQ(show->rig.fixtures.size(), 27u);
    const std::vector<Spot> spots = frame_spots(*show, 0.0, 1.0 / 30.0);
    ASSERT_EQ(spots.size(), show->rig.fixtures.size());
    for (const Spot& s : spots) {
        ASSERT_LT(s.gobo_index, show->gobos.size());
        EXPECT_EQ(show->gobos[s.gobo_index].name, s.gobo) << s.name;
    }

    ASSERT_EQ(show->venue.cameras.size(), 3u);
    EXPECT_EQ(show->venue.cameras[0].name, "foh");
    EXPECT_EQ(show->venue.cameras[1].name, "side");
    EXPECT_EQ(show->venue.cameras[2].name, "top");
    EXPECT_EQ(show->find_camera("side"), std::optional<std::size_t>(1));
    EXPECT_EQ(show->find_camera("nope"), std::nullopt);
}

// A light haze in the air, and hazer 301 on the floor upstage, off in the show's look.
TEST(DemoShow, HasALightHazeAndAHazer) {
    auto show = io::load_show(demo_show);
    ASSERT_TRUE(show) << show.error().message;
    EXPECT_EQ(show->atmosphere, (Atmosphere{.haze_percent = 10.0f, .anisotropy = 0.7f, .scattering_albedo = 0.95f}));
    const auto hazer = std::find_if(show->rig.fixtures.begin(), show->rig.fixtures.end(),
                                    [](const Fixture& f) { return f.number == 301; });
    ASSERT_NE(hazer, show->rig.fixtures.end());
    const std::size_t i = std::size_t(hazer - show->rig.fixtures.begin());
    const FixtureType& type = show->rig.types[hazer->type];
    EXPECT_EQ(type.haze_percent, 40.0f);
    EXPECT_EQ(hazer->universe, 2);
    EXPECT_EQ(hazer->address, 301);
    EXPECT_FLOAT_EQ(hazer->position.z, 0.5f * type.body_size.z) << "standing on the stage floor";
    EXPECT_GT(hazer->position.y, 3.0f) << "upstage";
    EXPECT_EQ(show->fixture_states[i].haze_output, 0.0f);
    EXPECT_EQ(show->fixture_states[i].fan, 0.0f);
    EXPECT_EQ(frame_atmosphere(*show, show->fixture_states), show->atmosphere);
    const Spot spot = frame_spots(*show, 0.0, 1.0 / 30.0).at(i);
    EXPECT_EQ(spot.candela, 0.0f);
    EXPECT_EQ(spot.intensity, 0.0f);
    EXPECT_TRUE(spot.body_is_box);
}

TEST(DemoShow, GobosHaveTheImagesSizes) {
    auto show = io::load_show(demo_show);
    ASSERT_TRUE(show) << show.error().message;
    ASSERT_FALSE(show->gobos.empty());
    std::set<std::string> names;
    for (const Gobo& gobo : show->gobos) {
        EXPECT_TRUE(names.insert(gobo.name).second) << "gobo loaded twice: " << gobo.name;
        const fs::path file = gobo_dir / (gobo.name + ".png");
        auto in = OIIO::ImageInput::open(file.string());
        ASSERT_TRUE(in) << file << ": " << OIIO::geterror();
        EXPECT_EQ(gobo.image.width, in->spec().width) << gobo.name;
        EXPECT_EQ(gobo.image.height, in->spec().height) << gobo.name;
        EXPECT_EQ(gobo.image.channels, 3) << gobo.name;
        EXPECT_EQ(gobo.image.pixels.size(), std::size_t(gobo.image.width) * gobo.image.height * 3);
        const auto [lo, hi] = std::minmax_element(gobo.image.pixels.begin(), gobo.image.pixels.end());
        EXPECT_GE(*lo, 0.0f) << gobo.name;
        EXPECT_LE(*hi, 1.0f) << gobo.name;
        EXPECT_GT(*hi, 0.5f) << gobo.name << " lets no light through";
    }
}

TEST(DemoShow, VenueIsATwelveByEightMetreStage) {
    auto show = io::load_show(demo_show);
    ASSERT_TRUE(show) << show.error().message;
    const Venue& venue = show->venue;

    auto deck =
        std::find_if(venue.objects.begin(), venue.objects.end(), [](const VenueObject& o) { return o.name == "deck"; });
    ASSERT_NE(deck, venue.objects.end());
    const Aabb stage = transformed_bounds(venue.meshes[deck->mesh].bounds(), deck->model);
    EXPECT_NEAR(stage.max.x - stage.min.x, 12.0f, 1e-3f);
    EXPECT_NEAR(stage.max.y - stage.min.y, 8.0f, 1e-3f);
    EXPECT_NEAR(stage.max.z, 0.0f, 1e-3f);  // the stage floor is z = 0

    const Aabb all = venue.bounds();
    ASSERT_FALSE(all.empty());
    for (int axis = 0; axis < 3; ++axis) {
        EXPECT_LE(all.min[axis], stage.min[axis]);
        EXPECT_GE(all.max[axis], stage.max[axis]);
    }
    // The whole venue (house floor, cyc, trusses) stays room-sized.
    EXPECT_LT(all.max.x - all.min.x, 40.0f);
    EXPECT_LT(all.max.y - all.min.y, 40.0f);
    EXPECT_GT(all.max.z, 6.0f);  // the trusses hang above 6 m
    EXPECT_LT(all.max.z, 12.0f);
}

// ---------------------------------------------------------------------------------------------
// Show file errors

TEST_F(IoTest, MissingShowFile) {
    const fs::path show = dir() / "missing.json";
    EXPECT_EQ(load_error(show), show.string() + ": cannot open file");
}

// Names are bounded where they are read (kMaxNameBytes), and the refusal quotes an excerpt.
TEST_F(IoTest, ANameOverTheBoundIsRefusedWithAnExcerpt) {
    const std::string long_name(256, 'n');
    const std::string cut = "\"" + std::string(77, 'n') + "...\": at most 255";
    write_text(dir() / "venue.json", minimal_venue);
    write_text(dir() / "show.json", R"({"venue": "venue.json", "rig": {"fixture_types": {"par": "par"},
      "fixtures": [{"number": 1, "name": ")" +
                                        long_name + R"(", "type": "par"}]}})");
    EXPECT_EQ(load_error(dir() / "show.json"), show_file() + ": rig.fixtures[0].name: 256 bytes " + cut);
    write_text(dir() / "show.json",
               R"({"venue": "venue.json", "rig": {"fixture_types": {")" + long_name + R"(": "par"}, "fixtures": []}})");
    EXPECT_EQ(load_error(dir() / "show.json"), show_file() + ": rig.fixture_types: a type name: 256 bytes " + cut);
    // 255 bytes is a name.
    write_text(dir() / "show.json", R"({"venue": "venue.json", "rig": {"fixture_types": {"par": "par"},
      "fixtures": [{"number": 1, "name": ")" +
                                        std::string(255, 'n') + R"(", "type": "par", "address": 1}]}})");
    const auto loaded = io::load_show(dir() / "show.json", gobo_dir);
    EXPECT_TRUE(loaded) << loaded.error().message;
    // Any other string is bounded too (PATH_MAX): a 5,000-byte venue file name.
    write_text(dir() / "show.json", R"({"venue": ")" + std::string(5000, 'v') + R"("})");
    EXPECT_EQ(load_error(dir() / "show.json"),
              show_file() + ": venue: 5000 bytes \"" + std::string(77, 'v') + "...\": at most 4096");
}

TEST_F(IoTest, MissingCommaNamesLineAndColumn) {
    // Line 3 holds the string "house_lux" (columns 3..13) that should have been preceded by a
    // comma. nlohmann reports where the offending token ends, so the column is its last character.
    write_text(dir() / "venue.json", minimal_venue);
    const fs::path show = dir() / "show.json";
    write_text(show, "{\n  \"venue\": \"venue.json\"\n  \"house_lux\": 3\n}\n");
    EXPECT_EQ(load_error(show), show.string() +
                                    ":3:13: malformed JSON: syntax error while parsing object - "
                                    "unexpected string literal; expected '}'");
}

TEST_F(IoTest, StrayCommaNamesItsExactColumn) {
    // A one-character error: the second comma is line 2, column 18.
    write_text(dir() / "venue.json", minimal_venue);
    const fs::path show = dir() / "show.json";
    write_text(show, "{\n  \"house_lux\": 3,,\n  \"venue\": \"venue.json\"\n}\n");
    const std::string message = load_error(show);
    const std::string prefix = show.string() + ":2:18: malformed JSON: ";
    EXPECT_EQ(message.substr(0, prefix.size()), prefix) << message;
}

TEST_F(IoTest, MalformedJsonOnTheFirstLine) {
    write_text(dir() / "venue.json", minimal_venue);
    const fs::path show = dir() / "show.json";
    write_text(show, "{]");
    const std::string prefix = show.string() + ":1:2: malformed JSON: ";
    const std::string message = load_error(show);
    EXPECT_EQ(message.substr(0, prefix.size()), prefix) << message;
}

// Shows written before every light was a fixture: their plain spots are refused with the way to
// write them as fixtures, whatever they held.
TEST_F(IoTest, PlainSpotsAreRefusedWithTheWayToFixtures) {
    const std::string message = show_file() +
                                ": spots: plain spots are gone: hang each as a fixture of type \"fixed_profile\" in "
                                "rig.fixtures (see docs/show-format.md, \"From spots to fixtures\")";
    write_text(dir() / "venue.json", minimal_venue);
    write_text(dir() / "show.json", R"({"venue": "venue.json", "spots": []})");
    EXPECT_EQ(load_error(dir() / "show.json"), message);
    write_text(dir() / "show.json", R"({"venue": "venue.json", "spots": [{"name": "FOH 1", "gobo": "star"}],
                                        "rig": {"fixture_types": {}, "fixtures": []}})");
    EXPECT_EQ(load_error(dir() / "show.json"), message);
    // Before the venue is read: a show that has spots says so first.
    write_text(dir() / "show.json", R"({"venue": "nowhere.json", "spots": []})");
    EXPECT_EQ(load_error(dir() / "show.json"), message);
    // And the doc section the message names is there.
    EXPECT_NE(read_text(source_dir / "docs/show-format.md").find("## From spots to fixtures"), std::string::npos);
}

// The example of docs/show-format.md, "From spots to fixtures": the fixture draws the spot it was.
TEST_F(IoTest, TheDocsSpotAsAFixtureDrawsTheSpot) {
    const std::string doc = read_text(source_dir / "docs/show-format.md");
    const auto section = doc.find("## From spots to fixtures");
    ASSERT_NE(section, std::string::npos);
    const auto spot_json = doc.find("```json\n", section);
    const auto fixture_json = doc.find("```json\n", spot_json + 1);
    ASSERT_NE(fixture_json, std::string::npos);
    const auto end = doc.find("```", fixture_json + 8);
    ASSERT_NE(end, std::string::npos);
    write_text(dir() / "venue.json", minimal_venue);
    write_text(dir() / "show.json",
               R"({"venue": "venue.json", "rig": {"fixture_types": {"fixed_profile": "fixed_profile"},
        "fixtures": [)" +
                   doc.substr(fixture_json + 8, end - fixture_json - 8) + "]}}");
    auto show = io::load_show(dir() / "show.json", gobo_dir);
    ASSERT_TRUE(show) << show.error().message;
    const std::vector<Spot> spots = frame_spots(*show, 0.0, 0.0);
    ASSERT_EQ(spots.size(), 1u);
    // The spot: "FOH 4", [-0.75, -1.5, 6.2], pan -23.9, tilt 38.6, 20 deg, letter_f, white, 0.25.
    const Spot& s = spots[0];
    EXPECT_EQ(s.name, "FOH 4");
    EXPECT_EQ(s.position, glm::vec3(-0.75f, -1.5f, 6.2f));
    EXPECT_EQ(s.mounting_deg, glm::vec3(0.0f));
    EXPECT_FLOAT_EQ(s.pan_deg, -23.9f);
    EXPECT_FLOAT_EQ(s.tilt_deg, 38.6f);
    EXPECT_FLOAT_EQ(s.beam_angle_deg, 20.0f);
    EXPECT_EQ(s.gobo, "letter_f");
    EXPECT_EQ(show->gobos[s.gobo_index].name, "letter_f");
    EXPECT_EQ(s.color, glm::vec3(1.0f));
    EXPECT_FLOAT_EQ(s.intensity, 0.25f);
    // fixed_profile's field: 18 deg at its 14 deg end, 44 at 35, the ratio linear between.
    EXPECT_NEAR(s.field_angle_deg, 25.551f, 1e-3f);
    EXPECT_EQ(show->rig.fixtures[0].number, 114);
}

// A show's own gobo image names its fixture type's file when it is missing.
TEST_F(IoTest, UnknownGoboOfTheShowsOwnType) {
    EXPECT_EQ(load_error(write_own_gobo_show("mine/none.png")),
              (dir() / "own.json").string() +
                  ": gobo_wheels[0].slots[0].gobo: unknown gobo \"mine/none.png\" (no file " +
                  (dir() / "mine/none.png").string() + ")");
}

TEST_F(IoTest, UnknownTopLevelField) {
    write_text(dir() / "venue.json", minimal_venue);
    write_text(dir() / "show.json", R"({ "venue": "venue.json", "exposure": 3 })");
    EXPECT_EQ(load_error(dir() / "show.json"), show_file() + ": unknown field \"exposure\"");
}

TEST_F(IoTest, MissingVenueFile) {
    write_text(dir() / "show.json", R"({ "venue": "nowhere.json" })");
    EXPECT_EQ(load_error(dir() / "show.json"), (dir() / "nowhere.json").string() + ": cannot open file");
}

// ---------------------------------------------------------------------------------------------
// Venue file errors (reported through load_show, naming the venue file)

TEST_F(IoTest, VenueUnknownMaterial) {
    const std::string venue = R"({
  "objects": [ { "name": "deck", "type": "box", "material": "steel" } ],
  "cameras": [ { "name": "foh", "position": [0, -10, 3] } ]
})";
    EXPECT_EQ(load_error(write_show(venue)), venue_file() + ": objects[0].material: unknown material \"steel\"");
}

TEST_F(IoTest, VenueUnknownObjectType) {
    const std::string venue = R"({
  "objects": [ { "name": "deck", "type": "box" }, { "name": "thing", "type": "cube" } ],
  "cameras": [ { "name": "foh", "position": [0, -10, 3] } ]
})";
    EXPECT_EQ(load_error(write_show(venue)),
              venue_file() + ": objects[1].type: unknown object type \"cube\" (box, plane, cylinder, sphere or mesh)");
}

TEST_F(IoTest, VenueMissingMeshFile) {
    const std::string venue = R"({
  "objects": [ { "name": "prop", "type": "mesh", "file": "meshes/nope.obj" } ],
  "cameras": [ { "name": "foh", "position": [0, -10, 3] } ]
})";
    EXPECT_EQ(load_error(write_show(venue)),
              venue_file() + ": objects[0].file: " + (dir() / "meshes/nope.obj").string() + ": mesh file not found");
}

TEST_F(IoTest, VenueWithoutCameras) {
    const std::string venue = R"({ "objects": [ { "name": "deck", "type": "box" } ] })";
    EXPECT_EQ(load_error(write_show(venue)), venue_file() + ": the venue has no cameras");
}

TEST_F(IoTest, VenueWithAnEmptyCameraList) {
    const std::string venue = R"({ "objects": [ { "name": "deck", "type": "box" } ], "cameras": [] })";
    EXPECT_EQ(load_error(write_show(venue)), venue_file() + ": the venue has no cameras");
}

TEST_F(IoTest, VenueMalformedJson) {
    const std::string venue = "{\n  \"objects\": [\n    { \"name\": \"deck\" \"type\": \"box\" }\n  ]\n}\n";
    const std::string message = load_error(write_show(venue));
    const std::string prefix = venue_file() + ":3:";
    EXPECT_EQ(message.substr(0, prefix.size()), prefix) << message;
    EXPECT_NE(message.find(": malformed JSON: "), std::string::npos) << message;
}

TEST_F(IoTest, LoadVenueDirectly) {
    write_text(dir() / "venue.json", minimal_venue);
    auto venue = io::load_venue(dir() / "venue.json");
    ASSERT_TRUE(venue) << venue.error().message;
    ASSERT_EQ(venue->cameras.size(), 1u);
    EXPECT_EQ(venue->cameras[0].name, "foh");
    ASSERT_EQ(venue->objects.size(), 1u);
    ASSERT_EQ(venue->materials.size(), 2u);  // "default" and "deck"
    EXPECT_EQ(venue->materials[venue->objects[0].material].name, "deck");
    EXPECT_FLOAT_EQ(venue->materials[venue->objects[0].material].albedo.y, 0.2f);
}

// ---------------------------------------------------------------------------------------------
// Defaults

TEST_F(IoTest, OmittedFieldsTakeTheirDefaults) {
    auto show = io::load_show(write_show(), gobo_dir);
    ASSERT_TRUE(show) << show.error().message;
    EXPECT_FLOAT_EQ(show->exposure_ev100, 6.0f);
    EXPECT_FLOAT_EQ(show->house_lux, 8.0f);
    EXPECT_EQ(show->atmosphere, Atmosphere{});  // clear air
    EXPECT_EQ(show->atmosphere.anisotropy, 0.7f);
    EXPECT_EQ(show->atmosphere.scattering_albedo, 0.95f);
    // No rig: a venue lit by its house light alone.
    EXPECT_TRUE(show->rig.fixtures.empty());
    EXPECT_TRUE(show->rig.types.empty());
    EXPECT_TRUE(show->fixture_states.empty());
    EXPECT_TRUE(show->gobos.empty());
    EXPECT_TRUE(show->cues.empty());
    EXPECT_TRUE(frame_spots(*show, 0.0, 0.0).empty());
}

TEST_F(IoTest, GivenFieldsOverrideTheDefaults) {
    write_text(dir() / "venue.json", minimal_venue);
    write_text(dir() / "show.json",
               R"({"venue": "venue.json", "exposure_ev100": 9.5, "house_lux": 0, "cues": "c.json"})");
    auto show = io::load_show(dir() / "show.json", gobo_dir);
    ASSERT_TRUE(show) << show.error().message;
    EXPECT_FLOAT_EQ(show->exposure_ev100, 9.5f);
    EXPECT_FLOAT_EQ(show->house_lux, 0.0f);
    EXPECT_EQ(show->cues, dir() / "c.json");
}

TEST_F(IoTest, AtmosphereIsRead) {
    write_text(dir() / "venue.json", minimal_venue);
    write_text(
        dir() / "show.json",
        R"({"venue": "venue.json", "atmosphere": {"haze": 35.5, "anisotropy": -0.2, "scattering_albedo": 0.8}})");
    auto show = io::load_show(dir() / "show.json", gobo_dir);
    ASSERT_TRUE(show) << show.error().message;
    EXPECT_EQ(show->atmosphere.haze_percent, 35.5f);
    EXPECT_EQ(show->atmosphere.anisotropy, -0.2f);
    EXPECT_EQ(show->atmosphere.scattering_albedo, 0.8f);
    EXPECT_FLOAT_EQ(show->atmosphere.scattering_per_m(), 0.0355f);
}

// Each field left out takes struct Atmosphere's default; the bounds themselves are in range.
TEST_F(IoTest, AtmosphereFieldsLeftOutTakeTheirDefaults) {
    write_text(dir() / "venue.json", minimal_venue);
    const auto air = [&](const std::string& atmosphere) {
        write_text(dir() / "show.json", R"({"venue": "venue.json", "atmosphere": )" + atmosphere + "}");
        auto show = io::load_show(dir() / "show.json", gobo_dir);
        EXPECT_TRUE(show) << atmosphere << ": " << show.error().message;
        return show ? show->atmosphere : Atmosphere{.haze_percent = -1.0f};
    };
    EXPECT_EQ(air("{}"), Atmosphere{});
    EXPECT_EQ(air(R"({"haze": 100})"),
              (Atmosphere{.haze_percent = 100.0f, .anisotropy = 0.7f, .scattering_albedo = 0.95f}));
    EXPECT_EQ(air(R"({"anisotropy": -0.95})"),
              (Atmosphere{.haze_percent = 0.0f, .anisotropy = -0.95f, .scattering_albedo = 0.95f}));
    EXPECT_EQ(air(R"({"scattering_albedo": 0.05})"),
              (Atmosphere{.haze_percent = 0.0f, .anisotropy = 0.7f, .scattering_albedo = 0.05f}));
    EXPECT_EQ(air(R"({"haze": 0, "scattering_albedo": 1, "anisotropy": 0.95})"),
              (Atmosphere{.haze_percent = 0.0f, .anisotropy = 0.95f, .scattering_albedo = 1.0f}));
}

// Bad values, each one line naming the file, the JSON path and the value, as the reader's other
// fields are; 1e999 is past any double, so the parser refuses it where it stands (line 1, column
// 52 its last character).
TEST_F(IoTest, BadAtmosphereValues) {
    write_text(dir() / "venue.json", minimal_venue);
    const auto error = [&](const std::string& atmosphere) {
        write_text(dir() / "show.json", R"({"venue": "venue.json", "atmosphere": )" + atmosphere + "}");
        return load_error(dir() / "show.json");
    };
    const std::string at = show_file() + ": atmosphere";
    EXPECT_EQ(error(R"({"haze": -1})"), at + ".haze: -1 is out of range [0, 100]");
    EXPECT_EQ(error(R"({"haze": 101})"), at + ".haze: 101 is out of range [0, 100]");
    EXPECT_EQ(error(R"({"haze": 100.001})"), at + ".haze: 100.001 is out of range [0, 100]");
    EXPECT_EQ(error(R"({"anisotropy": 1})"), at + ".anisotropy: 1 is out of range [-0.95, 0.95]");
    EXPECT_EQ(error(R"({"anisotropy": -0.96})"), at + ".anisotropy: -0.96 is out of range [-0.95, 0.95]");
    EXPECT_EQ(error(R"({"scattering_albedo": 0})"), at + ".scattering_albedo: 0 is out of range [0.05, 1]");
    EXPECT_EQ(error(R"({"scattering_albedo": 1.5})"), at + ".scattering_albedo: 1.5 is out of range [0.05, 1]");
    EXPECT_EQ(error(R"({"haze": "thick"})"), at + ".haze: expected a number, got \"thick\"");
    EXPECT_EQ(error(R"({"haze": null})"), at + ".haze: expected a number, got null");
    EXPECT_EQ(error(R"({"haze": 1e999})"), show_file() + ":1:52: number 1e999 is out of range");
    EXPECT_EQ(error(R"({"haze": 1e308})"), at + ".haze: 1e+308 is out of range [0, 100]");
    EXPECT_EQ(error(R"({"density": 3})"), at + ": unknown field \"density\"");
    EXPECT_EQ(error("10"), at + ": expected an object, got 10");
    EXPECT_EQ(error(R"({"haze": 10, "haze": 20})"), at + ": duplicate field \"haze\"");
}

TEST_F(IoTest, BadDmxInputValues) {
    write_text(dir() / "venue.json", minimal_venue);
    const auto error = [&](const std::string& input) {
        write_text(dir() / "show.json", R"({"venue": "venue.json", "dmx_input": )" + input + "}");
        return load_error(dir() / "show.json");
    };
    const std::string at = show_file() + ": dmx_input";
    EXPECT_EQ(error(R"({"artnet": [{"universe": 16, "previs_universe": 1}]})"),
              at + ".artnet[0].universe: 16 is out of range [0, 15]");
    EXPECT_EQ(error(R"({"artnet": [{"sub_net": 16, "universe": 0, "previs_universe": 1}]})"),
              at + ".artnet[0].sub_net: 16 is out of range [0, 15]");
    EXPECT_EQ(error(R"({"artnet": [{"net": 128, "universe": 0, "previs_universe": 1}]})"),
              at + ".artnet[0].net: 128 is out of range [0, 127]");
    EXPECT_EQ(error(R"({"artnet": [{"universe": 0, "previs_universe": 129}]})"),
              at + ".artnet[0].previs_universe: 129 is out of range [1, 128]");
    EXPECT_EQ(error(R"({"artnet": [{"universe": 0}]})"), at + ".artnet[0]: missing field \"previs_universe\"");
    EXPECT_EQ(error(R"({"artnet": [{"universe": 0, "previs_universe": 1, "port": 2}]})"),
              at + ".artnet[0]: unknown field \"port\"");
    EXPECT_EQ(error(R"({"sacn": [1, 0]})"), at + ".sacn[1]: 0 is out of range [1, 128]");
    EXPECT_EQ(error(R"({"sacn": [2, 2]})"), at + ".sacn[1]: universe 2 given twice");
    EXPECT_EQ(error(R"({"sacn": 2})"), at + ".sacn: expected an array, got 2");
    EXPECT_EQ(error(R"({"dmx": []})"), at + ": unknown field \"dmx\"");
}

// Two types whose wheels name one image, built-in or the show's own, load it once.
TEST_F(IoTest, TypesSharingAGoboLoadItOnce) {
    fs::create_directories(dir() / "types/gobos");
    fs::copy_file(gobo_dir / "dots.png", dir() / "types/gobos/shared.png");
    for (const char* name : {"a", "b"})
        write_text(dir() / "types" / (std::string(name) + ".json"), R"({"manufacturer": "Test", "name": "T",
          "gobo_wheels": [{"slots": [{"name": "Star", "gobo": "star"}, {"name": "Mine", "gobo": "gobos/shared.png"}]}],
          "modes": [{"name": "Dimmer", "channels": [{"slot": 1, "attribute": "Dimmer"}]}]})");
    write_text(dir() / "venue.json", minimal_venue);
    write_text(dir() / "show.json", R"({"venue": "venue.json", "rig": {
        "fixture_types": {"a": "types/a.json", "b": "types/b.json"},
        "fixtures": [{"number": 1, "name": "A", "type": "a", "address": 1, "look": {"gobo1": "Mine"}},
                     {"number": 2, "name": "B", "type": "b", "address": 2, "look": {"gobo1": "Mine"}}]}})");
    auto show = io::load_show(dir() / "show.json", gobo_dir);
    ASSERT_TRUE(show) << show.error().message;
    const std::string mine = (dir() / "types/gobos/shared.png").string();
    std::vector<std::string> names;
    for (const Gobo& g : show->gobos) names.push_back(g.name);
    EXPECT_EQ(names, (std::vector<std::string>{"open", "star", mine}));
    const std::vector<Spot> spots = frame_spots(*show, 0.0, 0.0);
    ASSERT_EQ(spots.size(), 2u);
    EXPECT_EQ(spots[0].gobo, mine);
    EXPECT_EQ(spots[0].gobo_index, 2u);
    EXPECT_EQ(spots[1].gobo_index, 2u);
}

// ---------------------------------------------------------------------------------------------
// Custom gobos

TEST_F(IoTest, CustomGoboRelativeToTheShowIsDecodedToLinear) {
    // 3 x 2 RGB: sRGB 128 grey, black, white / red, 64, 255 128 0.
    const std::vector<std::uint8_t> bytes = {128, 128, 128, 0, 0, 0, 255, 255, 255, 255, 0, 0, 64, 64, 64, 255, 128, 0};
    write_png(dir() / "my gobos/grey.png", 3, 2, 3, bytes);
    auto show = io::load_show(write_own_gobo_show("my gobos/grey.png"), gobo_dir);
    ASSERT_TRUE(show) << show.error().message;
    ASSERT_EQ(show->gobos.size(), 2u);  // open, then the wheel's
    const Gobo& gobo = show->gobos[1];
    EXPECT_EQ(gobo.name, (dir() / "my gobos/grey.png").string());
    EXPECT_EQ(frame_spots(*show, 0.0, 0.0).at(0).gobo_index, 1u);
    ASSERT_EQ(gobo.image.width, 3);
    ASSERT_EQ(gobo.image.height, 2);
    ASSERT_EQ(gobo.image.channels, 3);
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(gobo.image.at(0, 0, c), 0.2158f, 2e-4f) << "channel " << c;
        EXPECT_NEAR(gobo.image.at(1, 0, c), 0.0f, 1e-6f);
        EXPECT_NEAR(gobo.image.at(2, 0, c), 1.0f, 1e-6f);
        EXPECT_NEAR(gobo.image.at(1, 1, c), 0.0513f, 2e-4f);  // sRGB 64
    }
    // Rows stay top to bottom, channels in order.
    EXPECT_NEAR(gobo.image.at(0, 1, 0), 1.0f, 1e-6f);
    EXPECT_NEAR(gobo.image.at(0, 1, 1), 0.0f, 1e-6f);
    EXPECT_NEAR(gobo.image.at(2, 1, 1), 0.2158f, 2e-4f);
    EXPECT_NEAR(gobo.image.at(2, 1, 2), 0.0f, 1e-6f);
}

TEST_F(IoTest, GreyCustomGoboBecomesThreeEqualChannels) {
    write_png(dir() / "g.png", 2, 1, 1, {128, 255});
    auto show = io::load_show(write_own_gobo_show("g.png"), gobo_dir);
    ASSERT_TRUE(show) << show.error().message;
    const Image& image = show->gobos.at(1).image;
    ASSERT_EQ(image.channels, 3);
    ASSERT_EQ(image.width, 2);
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(image.at(0, 0, c), 0.2158f, 2e-4f);
        EXPECT_NEAR(image.at(1, 0, c), 1.0f, 1e-6f);
    }
}

// ---------------------------------------------------------------------------------------------
// Hardening: every bad input of a show or venue file is one line naming the file, the JSON path
// and (a short excerpt of) the value. (The show's own numbers are the rig's: RigTest below.)

struct BadInput {
    std::string json;      // a look (show tests) or an object (venue tests)
    std::string expected;  // the message after "FILE: "
};

TEST_F(IoTest, DuplicateTopLevelField) {
    write_text(dir() / "venue.json", minimal_venue);
    write_text(dir() / "show.json", R"({"venue": "venue.json", "house_lux": 1, "venue": "other.json"})");
    EXPECT_EQ(load_error(dir() / "show.json"), show_file() + ": duplicate field \"venue\"");
}

// Messages quote a short excerpt of what they name, however large it is.
TEST_F(IoTest, MessagesQuoteShortExcerpts) {
    // (A look's long keys and values: RigTest.MessagesQuoteShortExcerptsOfALook.)
    const std::string long_key(1000000, 'k');
    // A string never closed (the error is at the end of the file, column 76 + 1000000 + 1): nlohmann's
    // "last read" would be the rest of the file.
    write_text(dir() / "show.json", R"({"venue": "venue.json", "rig": {"fixture_types": {}, "fixtures": [{"name": ")" +
                                        std::string(1000000, 'n'));
    EXPECT_EQ(load_error(dir() / "show.json"),
              show_file() +
                  ":1:1000077: malformed JSON: syntax error while parsing value - invalid string: missing "
                  "closing quote; last read: '\"" +
                  std::string(36, 'n') + "...'");
    // In a path too: a long key is cut where it appears.
    write_text(dir() / "venue.json", R"({"materials": {")" + long_key + R"(": {"albedo": 2}},
        "objects": [{"name": "deck", "type": "box"}], "cameras": [{"name": "foh", "position": [0, -10, 3]}]})");
    write_text(dir() / "show.json", R"({"venue": "venue.json"})");
    EXPECT_EQ(load_error(dir() / "show.json"),
              venue_file() + ": materials." + std::string(37, 'k') + "....albedo: expected [x, y, z], got 2");
}

// A device, a FIFO or a directory named as a file is refused before it is opened: /dev/zero was
// read until memory ran out, a FIFO would block.
TEST_F(IoTest, VenueThatIsNotARegularFile) {
    const auto venue_error = [&](const std::string& venue) {
        write_text(dir() / "show.json", R"({"venue": ")" + venue + R"("})");
        return load_error(dir() / "show.json");
    };
    EXPECT_EQ(venue_error("/dev/zero"), "/dev/zero: not a regular file (a character device)");
    test::make_fifo(dir() / "fifo.json");
    EXPECT_EQ(venue_error("fifo.json"), (dir() / "fifo.json").string() + ": not a regular file (a FIFO)");
    fs::create_directory(dir() / "venues");
    EXPECT_EQ(venue_error("venues"), (dir() / "venues").string() + ": not a regular file (a directory)");
}

TEST_F(IoTest, HugeShowFileIsRefusedBeforeItIsRead) {
    test::make_sparse_file(dir() / "show.json", (std::uintmax_t(16) << 20) + 1);
    EXPECT_EQ(load_error(dir() / "show.json"),
              show_file() + ": too large: 16777217 bytes, more than the 16 MiB a JSON file may have");
}

TEST_F(IoTest, BadVenueNumbers) {
    const std::vector<BadInput> table = {
        {R"({"name": "o", "type": "box", "size": [0, 1, 1]})",
         "objects[0].size: [0,1,1] has a component outside (0, 1000]"},
        {R"({"name": "o", "type": "box", "size": [1, -2, 1]})",
         "objects[0].size: [1,-2,1] has a component outside (0, 1000]"},
        {R"({"name": "o", "type": "box", "size": [1, 1, 1e308]})",
         "objects[0].size: [1,1,1e+308] has a component outside (0, 1000]"},
        {R"({"name": "o", "type": "plane", "size": [0, 2]})",
         "objects[0].size: [0,2] has a component outside (0, 1000]"},
        {R"({"name": "o", "type": "plane", "size": [-1, 2]})",
         "objects[0].size: [-1,2] has a component outside (0, 1000]"},
        {R"({"name": "o", "type": "cylinder", "radius": 0})", "objects[0].radius: 0 is out of range (0, 1000]"},
        {R"({"name": "o", "type": "cylinder", "height": 1e308})",
         "objects[0].height: 1e+308 is out of range (0, 1000]"},
        {R"({"name": "o", "type": "sphere", "radius": -1})", "objects[0].radius: -1 is out of range (0, 1000]"},
        {R"({"name": "o", "type": "box", "scale": 0})", "objects[0].scale: 0 is out of range [0.0001, 10000]"},
        {R"({"name": "o", "type": "box", "scale": [1, 0, 1]})",
         "objects[0].scale: [1,0,1] has a component outside [0.0001, 10000]"},
        {R"({"name": "o", "type": "box", "scale": 1e308})", "objects[0].scale: 1e+308 is out of range [0.0001, 10000]"},
        {R"({"name": "o", "type": "box", "position": [0, 0, 1e308]})",
         "objects[0].position: [0,0,1e+308] has a component outside [-1000, 1000]"},
        {R"({"name": "o", "type": "box", "rotation": [1e308, 0, 0]})",
         "objects[0].rotation: [1e+308,0,0] has a component outside [-720, 720]"},
        {R"({"name": "o", "type": "box", "type": "sphere"})", "objects[0]: duplicate field \"type\""},
    };
    for (const BadInput& bad : table) {
        SCOPED_TRACE(bad.json);
        const std::string venue =
            R"({"objects": [)" + bad.json + R"(], "cameras": [{"name": "foh", "position": [0, -10, 3]}]})";
        EXPECT_EQ(load_error(write_show(venue)), venue_file() + ": " + bad.expected);
    }
}

TEST_F(IoTest, BadCameraAndMaterialNumbers) {
    const std::vector<BadInput> table = {
        {R"({"name": "c", "position": [1e308, 0, 0]})",
         "cameras[0].position: [1e+308,0,0] has a component outside [-1000, 1000]"},
        {R"({"name": "c", "target": [0, 0, -1e308]})",
         "cameras[0].target: [0,0,-1e+308] has a component outside [-1000, 1000]"},
        {R"({"name": "c", "fov": 1e308})", "cameras[0].fov: 1e+308 is out of range (0, 180)"},
        {R"({"name": "foh", "position": [0, -9, 3]}, {"name": "side", "position": [9, 0, 3]},
            {"name": "foh", "position": [0, -8, 3]})",
         "cameras[2].name: a second camera named \"foh\" (as cameras[0])"},
    };
    for (const BadInput& bad : table) {
        SCOPED_TRACE(bad.json);
        const std::string venue = R"({"objects": [{"name": "o", "type": "box"}], "cameras": [)" + bad.json + "]}";
        EXPECT_EQ(load_error(write_show(venue)), venue_file() + ": " + bad.expected);
    }
    EXPECT_EQ(load_error(
                  write_show(R"({"materials": {"m": {"roughness": 1e308}}, "objects": [{"name": "o", "type": "box"}],
                                            "cameras": [{"name": "c", "position": [0, -10, 3]}]})")),
              venue_file() + ": materials.m.roughness: 1e+308 is out of range [0, 1]");
    EXPECT_EQ(load_error(write_show(R"({"materials": {"m": {}, "m": {}}, "objects": [{"name": "o", "type": "box"}],
                                            "cameras": [{"name": "c", "position": [0, -10, 3]}]})")),
              venue_file() + ": materials: duplicate field \"m\"");
}

// A show file's own cameras are refused as the venue file's are, naming the show file; and a
// name a venue camera has is refused, since --camera and the stills choose cameras by name.
TEST_F(IoTest, BadSavedCameras) {
    const std::vector<BadInput> table = {
        {R"({"name": "foh", "position": [0, -9, 3]})",
         "cameras[0].name: \"foh\" is a camera of the venue file \"venue.json\" too; a saved camera needs a name of "
         "its own"},
        {R"({"name": "c", "fov": 180})", "cameras[0].fov: 180 is out of range (0, 180)"},
        {R"({"name": "c", "position": [0, 0, 1]})", "cameras[0]: position and target are the same point"},
        {R"({"name": "c", "position": [0, -2000, 1]})",
         "cameras[0].position: [0,-2000,1] has a component outside [-1000, 1000]"},
        {R"({"name": "c", "zoom": 2})", "cameras[0]: unknown field \"zoom\""},
        {R"({"name": "b"}, {"name": "b", "position": [1, -9, 3]})",
         "cameras[1].name: a second camera named \"b\" (as cameras[0])"},
    };
    for (const BadInput& bad : table) {
        SCOPED_TRACE(bad.json);
        write_show();
        write_text(dir_ / "show.json", R"({"venue": "venue.json", "cameras": [)" + bad.json + "]}");
        EXPECT_EQ(load_error(dir_ / "show.json"), show_file() + ": " + bad.expected);
    }
}

// ---------------------------------------------------------------------------------------------
// Meshes

class MeshFileTest : public IoTest {
protected:
    // The error of a venue whose one object is the mesh `file` (relative to the venue).
    std::string mesh_error(const std::string& file) {
        return load_error(write_show(R"({"objects": [{"name": "prop", "type": "mesh", "file": ")" + file +
                                     R"("}], "cameras": [{"name": "foh", "position": [0, -10, 3]}]})"));
    }
    std::string at_mesh(const std::string& file, const std::string& what) const {
        return venue_file() + ": objects[0].file: " + (dir() / file).string() + ": " + what;
    }
};

TEST_F(MeshFileTest, VerticesMustBeFinitePointsOfAVenue) {
    const std::vector<std::pair<std::string, std::string>> table = {
        {"v nan 0 0", "vertex (nan, 0, 0) is not a finite point within 1e6 of the origin"},
        {"v 0 inf 0", "vertex (0, inf, 0) is not a finite point within 1e6 of the origin"},
        {"v 0 0 1e999", "vertex (0, 0, inf) is not a finite point within 1e6 of the origin"},
        {"v 2e6 0 0", "vertex (2e+06, 0, 0) is not a finite point within 1e6 of the origin"},
        {"v 0 0 0\nvn nan 0 1", "normal (nan, 0, 1) is not finite"},
    };
    for (const auto& [vertex, expected] : table) {
        SCOPED_TRACE(vertex);
        const std::string normal = vertex.find("vn") == std::string::npos ? "\nvn 0 0 1" : "";
        write_text(dir() / "bad.obj", vertex + normal + "\nv 1 0 0\nv 0 1 0\nf 1//1 2//1 3//1\n");
        EXPECT_EQ(mesh_error("bad.obj"), at_mesh("bad.obj", expected));
    }
}

TEST_F(MeshFileTest, ADegenerateTriangleIsNotAnError) {
    // The second triangle has no area, so no normal of its own; assimp still gives finite ones.
    write_text(dir() / "flat.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 2 0\nv 3 3 0\nv 4 4 0\nf 1 2 3\nf 4 5 6\n");
    auto mesh = io::load_mesh(dir() / "flat.obj", dir());
    ASSERT_TRUE(mesh) << mesh.error().message;
    EXPECT_EQ(mesh->indices.size(), 6u);
    for (const Vertex& v : mesh->vertices)
        EXPECT_TRUE(std::isfinite(v.normal.x) && std::isfinite(v.normal.y) && std::isfinite(v.normal.z));
}

TEST_F(MeshFileTest, FilesThatAreNotMeshes) {
    // A device is never read: a venue names files inside its folder (PathRuleTest.cpp).
    EXPECT_EQ(mesh_error("/dev/zero"), venue_file() +
                                           ": objects[0].file: \"/dev/zero\" is an absolute path: files are named "
                                           "relative to the venue file's folder, inside it");
    test::make_fifo(dir() / "fifo.obj");
    EXPECT_EQ(mesh_error("fifo.obj"), at_mesh("fifo.obj", "not a regular file (a FIFO)"));
    test::make_sparse_file(dir() / "huge.obj", (std::uintmax_t(256) << 20) + 1);
    EXPECT_EQ(mesh_error("huge.obj"),
              at_mesh("huge.obj", "too large: 268435457 bytes, more than the 256 MiB a mesh file may have"));
    write_text(dir() / "empty.obj", "");
    const std::string message = mesh_error("empty.obj");
    const std::string prefix = at_mesh("empty.obj", "cannot read mesh: ");
    EXPECT_EQ(message.substr(0, prefix.size()), prefix) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

// ---------------------------------------------------------------------------------------------
// Gobo images: every error names the show file and the JSON path that named the image, on one
// line.

// A PNG file of just the signature, a header of the given size and an empty image data chunk:
// enough for a reader to see the size, far too little to decode.
std::string png_header_only(std::uint32_t width, std::uint32_t height) {
    const auto crc32 = [](const std::string& bytes) {
        std::uint32_t crc = 0xFFFFFFFFu;
        for (unsigned char b : bytes) {
            crc ^= b;
            for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
        }
        return ~crc;
    };
    const auto be32 = [](std::uint32_t v) { return std::string{char(v >> 24), char(v >> 16), char(v >> 8), char(v)}; };
    const auto chunk = [&](const std::string& type, const std::string& data) {
        return be32(std::uint32_t(data.size())) + type + data + be32(crc32(type + data));
    };
    const std::string ihdr = be32(width) + be32(height) + std::string{8, 0, 0, 0, 0};  // 8-bit grey
    return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr) + chunk("IDAT", "") + chunk("IEND", "");
}

// A show's own gobo images come through its own fixture type (write_own_gobo_show); the show
// loads them, so its messages name the type as the show does, and the image file.
class GoboFileTest : public IoTest {
protected:
    // The error of a show whose own type's one gobo is the image `file` (relative to the show).
    std::string gobo_error(const std::string& file) { return load_error(write_own_gobo_show(file)); }
    std::string at_gobo(const std::string& file, const std::string& what) const {
        return show_file() + ": rig.fixture_types.own: " + (dir() / file).string() + ": " + what;
    }
    // The image of a show whose own type's one gobo is `file`.
    Image gobo(const std::string& file) {
        auto show = io::load_show(write_own_gobo_show(file), gobo_dir);
        if (!show) {
            ADD_FAILURE() << show.error().message;
            return {};
        }
        return show->gobos.at(show->find_gobo((dir() / file).string()).value_or(0)).image;
    }
};

TEST_F(GoboFileTest, FilesThatAreNotGoboImages) {
    write_text(dir() / "empty.png", "");
    EXPECT_EQ(gobo_error("empty.png"), at_gobo("empty.png", "gobo image is an empty file"));
    // A device is never read: a type names its images inside its folder (PathRuleTest.cpp).
    EXPECT_EQ(gobo_error("/dev/zero"), (dir() / "own.json").string() +
                                           ": gobo_wheels[0].slots[0].gobo: \"/dev/zero\" is an absolute path: files "
                                           "are named relative to the type file's folder, inside it");
    test::make_fifo(dir() / "fifo.png");
    EXPECT_EQ(gobo_error("fifo.png"), at_gobo("fifo.png", "not a regular file (a FIFO)"));
    fs::create_directory(dir() / "folder.png");
    EXPECT_EQ(gobo_error("folder.png"), at_gobo("folder.png", "not a regular file (a directory)"));
    test::make_sparse_file(dir() / "huge.png", (std::uintmax_t(256) << 20) + 1);
    EXPECT_EQ(gobo_error("huge.png"),
              at_gobo("huge.png", "too large: 268435457 bytes, more than the 256 MiB a gobo image may have"));
}

// What the image library says about a file it cannot decode is its own; previs puts it on the
// line that names the show, the JSON path and the file. PNGs are read with libpng itself, which
// says nothing on stderr (CliFilesTest.cpp runs the program on one).
TEST_F(GoboFileTest, CorruptTruncatedAndNonImages) {
    write_text(dir() / "text.png", "this is not a PNG");
    write_text(dir() / "noise.png", std::string("\x89PNG\r\n\x1a\n", 8) + std::string(200, '\x5a'));
    write_png(dir() / "whole.png", 64, 64, 3, std::vector<std::uint8_t>(64 * 64 * 3, 200));
    const std::string whole = read_text(dir() / "whole.png");
    write_text(dir() / "truncated.png", whole.substr(0, 60));
    // The image data's checksum (after its type and data) changed.
    std::string flipped = whole;
    const std::size_t idat = whole.find("IDAT");
    ASSERT_NE(idat, std::string::npos);
    const auto length = std::size_t(std::uint8_t(whole[idat - 2])) << 8 | std::uint8_t(whole[idat - 1]);
    flipped[idat + 4 + length] ^= 0x5a;
    write_text(dir() / "flipped.png", flipped);
    write_text(dir() / "no-end.png", whole.substr(0, whole.size() - 12));  // IEND cut off
    write_text(dir() / "text.svg", "this is not an SVG");
    write_text(dir() / "truncated.svg",
               R"(<svg xmlns="http://www.w3.org/2000/svg" width="8" height="8"><rect width=")");
    const std::vector<std::pair<std::string, std::string>> table = {
        {"text.png", "Not a PNG file"},  // no PNG signature: OpenImageIO's answer
        {"noise.png", "the file ends early (truncated)"},
        {"truncated.png", "the file ends early (truncated)"},
        {"flipped.png", "IDAT: CRC error"},
        {"no-end.png", "the file ends early (truncated)"},
        {"text.svg",
         "XML parse error: Error domain 1 code 4 on line 1 column 1 of data: Start tag expected, '<' not found"},
        {"truncated.svg",
         "XML parse error: Error domain 1 code 77 on line 1 column 75 of data: Premature end of data in tag svg line 1"},
    };
    for (const auto& [file, why] : table) {
        SCOPED_TRACE(file);
        EXPECT_EQ(gobo_error(file), at_gobo(file, "cannot read gobo image: " + why));
    }
}

// OpenImageIO's JPEG reader finishes a JPEG that ends early, the rest of the picture grey, and
// says so only as an error it keeps: the gobo is refused, not drawn half grey.
TEST_F(GoboFileTest, AJpegThatEndsEarlyIsRefused) {
    const fs::path whole = dir() / "whole.jpg";
    {
        auto out = OIIO::ImageOutput::create(whole.string());
        ASSERT_TRUE(out) << OIIO::geterror();
        std::vector<std::uint8_t> pixels(64 * 64 * 3);
        for (std::size_t i = 0; i < pixels.size(); ++i) pixels[i] = std::uint8_t(i * 7);
        ASSERT_TRUE(out->open(whole.string(), OIIO::ImageSpec(64, 64, 3, OIIO::TypeDesc::UINT8)));
        ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, pixels.data()));
        ASSERT_TRUE(out->close());
    }
    ASSERT_EQ(gobo("whole.jpg").width, 64);
    const std::string bytes = read_text(whole);
    write_text(dir() / "truncated.jpg", bytes.substr(0, bytes.size() / 2));
    EXPECT_EQ(gobo_error("truncated.jpg"),
              at_gobo("truncated.jpg", "cannot read gobo image: JPEG error: Premature end of JPEG file (\"" +
                                           (dir() / "truncated.jpg").string() + "\")"));
}

TEST_F(GoboFileTest, HugeImagesAreRefusedBeforeTheyAreDecoded) {
    // 20000 x 20000 aborted the program (bad_alloc); refused from the header alone.
    write_text(dir() / "huge.png", png_header_only(20000, 20000));
    EXPECT_EQ(gobo_error("huge.png"),
              at_gobo("huge.png", "gobo image of 20000 x 20000 pixels is larger than 4096 x 4096"));
    write_text(dir() / "wide.png", png_header_only(4097, 4096));
    EXPECT_EQ(gobo_error("wide.png"),
              at_gobo("wide.png", "gobo image of 4097 x 4096 pixels is larger than 4096 x 4096"));
    // At the bound the header passes and the missing pixels are what fails.
    write_text(dir() / "bound.png", png_header_only(4096, 4096));
    EXPECT_EQ(gobo_error("bound.png"), at_gobo("bound.png", "cannot read gobo image: Not enough image data"));
}

TEST_F(GoboFileTest, AThinStripLoadsWhole) {
    // 1 x 20000 rendered wrongly: the renderer now resamples it into its layer (RendererGLTest).
    std::vector<std::uint8_t> bytes(20000);
    for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = i < 10000 ? 255 : 0;
    write_png(dir() / "strip.png", 1, 20000, 1, bytes);
    const Image image = gobo("strip.png");
    ASSERT_EQ(image.width, 1);
    ASSERT_EQ(image.height, 20000);
    EXPECT_FLOAT_EQ(image.at(0, 9999, 0), 1.0f);
    EXPECT_FLOAT_EQ(image.at(0, 10000, 0), 0.0f);
    EXPECT_FLOAT_EQ(image.aspect(), 1.0f / 20000.0f);
}

// GDTF: transparent is the gobo holder, so the light through a pixel is its colour times its
// alpha; the colour is stored as is (not premultiplied) and decoded from sRGB before that.
TEST_F(GoboFileTest, AlphaMultipliesTheLinearColour) {
    const std::vector<std::uint8_t> rgba = {
        255, 255, 255, 255,  // open
        255, 255, 255, 0,    // white but transparent: the holder, which today let light through
        255, 255, 255, 128,  // half covered
        128, 128, 128, 255,  // sRGB grey
        0,   0,   0,   0,    // transparent black: the holder
        255, 0,   128, 64,   // colour, a quarter covered
    };
    write_png(dir() / "rgba.png", 6, 1, 4, rgba);
    const Image image = gobo("rgba.png");
    ASSERT_EQ(image.channels, 3);
    ASSERT_EQ(image.width, 6);
    const float half = 128.0f / 255.0f, quarter = 64.0f / 255.0f, grey = 0.2158605f;
    const std::vector<glm::vec3> expected = {glm::vec3(1),    glm::vec3(0), glm::vec3(half),
                                             glm::vec3(grey), glm::vec3(0), glm::vec3(quarter, 0, grey * quarter)};
    for (int x = 0; x < 6; ++x)
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(image.at(x, 0, c), expected[std::size_t(x)][c], 1e-5f) << x << " " << c;

    write_png(dir() / "grey_alpha.png", 2, 1, 2, {255, 128, 128, 255});
    const Image grey_alpha = gobo("grey_alpha.png");
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(grey_alpha.at(0, 0, c), half, 1e-5f);
        EXPECT_NEAR(grey_alpha.at(1, 0, c), grey, 1e-5f);
    }
}

// Black shapes on transparency (QLC+'s PNG convention) would silently project nothing.
TEST_F(GoboFileTest, AnAlphaGoboThatLetsNoLightThroughIsAnError) {
    write_png(dir() / "dark.png", 2, 2, 4, {0, 0, 0, 255, 0, 0, 0, 0, 255, 255, 255, 0, 0, 0, 0, 255});
    EXPECT_EQ(gobo_error("dark.png"),
              at_gobo("dark.png",
                      "gobo image lets no light through: its transparent pixels are the gobo holder "
                      "(as in GDTF) and its opaque ones are black"));
}

// QLC+'s gobos are SVG drawings of the metal, black on transparency. Drawn as QLC+ draws them:
// over a white disc (the aperture) on black, fitted into a 512 x 512 square, centred.
TEST_F(GoboFileTest, SvgGobosAreDrawnAsQlcPlusDrawsThem) {
    // The left half is metal, a grey filter sits in the bottom right, the rest is open.
    write_text(dir() / "half.svg", R"(<svg xmlns="http://www.w3.org/2000/svg" width="80" height="80">
        <rect x="0" y="0" width="40" height="80" fill="#000000"/>
        <rect x="40" y="60" width="40" height="20" fill="#808080"/></svg>)");
    const Image image = gobo("half.svg");
    ASSERT_EQ(image.width, io::kSvgGoboSize);
    ASSERT_EQ(image.height, io::kSvgGoboSize);
    ASSERT_EQ(image.channels, 3);
    const float grey = 0.2158605f;  // sRGB 128
    const struct {
        int x, y;
        float value;
    } points[] = {
        {128, 256, 0.0f},                    // metal
        {384, 200, 1.0f},                    // open: transparent in the drawing
        {300, 100, 1.0f}, {400, 440, grey},  // the filter, inside the aperture
        {500, 10, 0.0f},                     // a corner: outside the aperture
        {508, 256, 1.0f},                    // just inside the aperture's edge
    };
    for (const auto& p : points)
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(image.at(p.x, p.y, c), p.value, 2e-3f) << p.x << "," << p.y;

    // A wide drawing is fitted and centred: 160 x 80 fills 512 x 256 at rows 128..383.
    write_text(dir() / "wide.svg", R"(<svg xmlns="http://www.w3.org/2000/svg" width="160" height="80">
        <rect x="0" y="0" width="160" height="80" fill="black"/></svg>)");
    const Image wide = gobo("wide.svg");
    EXPECT_NEAR(wide.at(256, 135, 0), 0.0f, 1e-6f);  // in the drawing
    EXPECT_NEAR(wide.at(256, 376, 0), 0.0f, 1e-6f);
    EXPECT_NEAR(wide.at(256, 120, 0), 1.0f, 1e-6f);  // above it, in the aperture
    EXPECT_NEAR(wide.at(256, 391, 0), 1.0f, 1e-6f);  // below it
}

// ---------------------------------------------------------------------------------------------
// save_image

Image gradient(int width, int height, int channels, float scale = 1.0f) {
    Image image(width, height, channels);
    for (std::size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = scale * float((i * 37) % 101) / 100.0f;
    return image;
}

TEST_F(IoTest, PngRoundTrip) {
    const Image image = gradient(5, 3, 3);
    const fs::path file = dir() / "out.png";
    auto saved = io::save_image(file, image);
    ASSERT_TRUE(saved) << saved.error().message;
    const ReadImage back = read_image(file);
    EXPECT_EQ(back.spec.width, 5);
    EXPECT_EQ(back.spec.height, 3);
    ASSERT_EQ(back.spec.nchannels, 3);
    EXPECT_EQ(back.spec.format, OIIO::TypeDesc::UINT8);
    ASSERT_EQ(back.pixels.size(), image.pixels.size());
    for (std::size_t i = 0; i < image.pixels.size(); ++i)
        EXPECT_NEAR(back.pixels[i], image.pixels[i], 1.0f / 255.0f) << "sample " << i;
    EXPECT_EQ(list_dir(dir()), std::vector<std::string>{"out.png"});  // no temporary left
}

TEST_F(IoTest, SaveReplacesAnExistingFile) {
    const fs::path file = dir() / "out.png";
    write_text(file, "old contents");
    Image image(2, 2, 3);
    std::fill(image.pixels.begin(), image.pixels.end(), 1.0f);
    auto saved = io::save_image(file, image);
    ASSERT_TRUE(saved) << saved.error().message;
    const ReadImage back = read_image(file);
    EXPECT_EQ(back.spec.width, 2);
    ASSERT_FALSE(back.pixels.empty());
    EXPECT_FLOAT_EQ(back.pixels[0], 1.0f);
    EXPECT_EQ(list_dir(dir()), std::vector<std::string>{"out.png"});
}

TEST_F(IoTest, ExrKeepsValuesAboveOne) {
    Image image(2, 1, 3);
    image.pixels = {4.5f, 0.25f, 1.0f, 100.0f, 0.0f, 2.0f};
    const fs::path file = dir() / "out.exr";
    auto saved = io::save_image(file, image);
    ASSERT_TRUE(saved) << saved.error().message;
    const ReadImage back = read_image(file);
    EXPECT_EQ(back.spec.width, 2);
    EXPECT_EQ(back.spec.height, 1);
    ASSERT_EQ(back.spec.nchannels, 3);
    EXPECT_EQ(back.spec.format, OIIO::TypeDesc::HALF);
    ASSERT_EQ(back.pixels.size(), image.pixels.size());
    for (std::size_t i = 0; i < image.pixels.size(); ++i)
        EXPECT_NEAR(back.pixels[i], image.pixels[i], 1e-3f * std::max(1.0f, image.pixels[i]));
}

TEST_F(IoTest, UnsupportedExtension) {
    const fs::path file = dir() / "out.bmp";
    auto saved = io::save_image(file, gradient(2, 2, 3));
    ASSERT_FALSE(saved);
    EXPECT_EQ(saved.error().message, file.string() + ": unsupported image extension \".bmp\" (use .png, .jpg or .exr)");
    EXPECT_TRUE(list_dir(dir()).empty());
}

TEST_F(IoTest, EncodingFollowsTheExtension) {
    EXPECT_EQ(io::encoding_for("a.png"), io::ImageEncoding::display8);
    EXPECT_EQ(io::encoding_for("a.JPG"), io::ImageEncoding::display8);
    EXPECT_EQ(io::encoding_for("a.jpeg"), io::ImageEncoding::display8);
    EXPECT_EQ(io::encoding_for("a.exr"), io::ImageEncoding::linear_half);
    auto none = io::encoding_for("picture");
    ASSERT_FALSE(none);
    EXPECT_EQ(none.error().message, "picture: unsupported image extension \"\" (use .png, .jpg or .exr)");
}

TEST_F(IoTest, SaveIntoAMissingDirectoryFailsAndLeavesNothing) {
    const fs::path file = dir() / "no such dir" / "out.png";
    auto saved = io::save_image(file, gradient(2, 2, 3));
    ASSERT_FALSE(saved);
    const std::string prefix = file.string() + ": cannot save: ";
    EXPECT_EQ(saved.error().message.substr(0, prefix.size()), prefix) << saved.error().message;
    EXPECT_FALSE(fs::exists(dir() / "no such dir"));
    EXPECT_TRUE(list_dir(dir()).empty());
}

TEST_F(IoTest, FailedRenameLeavesTheTargetIntactAndNoTemporary) {
    // The target is a non-empty directory: the image is written, the final rename fails.
    const fs::path file = dir() / "out.png";
    write_text(file / "keep.txt", "precious");
    auto saved = io::save_image(file, gradient(2, 2, 3));
    ASSERT_FALSE(saved);
    const std::string prefix = file.string() + ": cannot save: ";
    EXPECT_EQ(saved.error().message.substr(0, prefix.size()), prefix) << saved.error().message;
    EXPECT_EQ(list_dir(dir()), std::vector<std::string>{"out.png"});
    EXPECT_EQ(read_text(file / "keep.txt"), "precious");
}

TEST_F(IoTest, FailedWriteLeavesAnExistingTargetIntact) {
    // A name the file system takes (250 bytes), whose longer temporary name beside it it refuses.
    const fs::path file = dir() / (std::string(246, 'a') + ".png");
    write_text(file, "previous image");
    ASSERT_TRUE(fs::exists(file));
    auto saved = io::save_image(file, gradient(2, 2, 3));
    if (saved) GTEST_SKIP() << "the file system took the long temporary name; nothing failed";
    const std::string prefix = file.string() + ": cannot save: ";
    EXPECT_EQ(saved.error().message.substr(0, prefix.size()), prefix) << saved.error().message;
    EXPECT_EQ(read_text(file), "previous image");
    EXPECT_EQ(list_dir(dir()), std::vector<std::string>{file.filename().string()});
}

// ---------------------------------------------------------------------------------------------
// The rig: fixture types, patch and looks

TEST(DemoShow, RigHasSixteenHeadsInTwoUniverses) {
    auto show = io::load_show(demo_show);
    ASSERT_TRUE(show) << show.error().message;
    const Rig& rig = show->rig;
    EXPECT_GE(rig.fixtures.size(), 16u);
    EXPECT_GE(rig.types.size(), 3u);
    ASSERT_EQ(show->fixture_states.size(), rig.fixtures.size());
    std::set<int> universes;
    std::set<std::size_t> types;
    int prisms = 0, lit = 0;
    for (std::size_t i = 0; i < rig.fixtures.size(); ++i) {
        universes.insert(rig.fixtures[i].universe);
        types.insert(rig.fixtures[i].type);
        prisms += show->fixture_states[i].prism_slot != 0;
        // Every light is lit; the hazer throws none.
        lit += show->fixture_states[i].dimmer > 0.0f && rig.types[rig.fixtures[i].type].luminous_flux_lm > 0.0f;
    }
    EXPECT_EQ(universes, (std::set<int>{1, 2}));
    EXPECT_EQ(types.size(), rig.types.size()) << "every type is used";
    EXPECT_GE(prisms, 1);
    EXPECT_EQ(lit, int(rig.fixtures.size()) - 1) << "a dark head in the demo";
    EXPECT_TRUE(validate_patch(rig));

    // Every gobo any wheel can show is loaded, once.
    std::set<std::string> names;
    for (const Gobo& g : show->gobos) EXPECT_TRUE(names.insert(g.name).second) << g.name;
    EXPECT_TRUE(names.count("open"));
    for (const FixtureType& type : rig.types)
        for (const Wheel& wheel : type.gobo_wheels)
            for (const WheelSlot& slot : wheel.slots)
                EXPECT_TRUE(slot.gobo.empty() || names.count(slot.gobo)) << slot.gobo;

    // The renderer's spots: one per fixture under its name, names unique.
    const std::vector<Spot> spots = frame_spots(*show, 0.0, 1.0 / 30.0);
    ASSERT_EQ(spots.size(), rig.fixtures.size());
    std::set<std::string> spot_names;
    for (const Spot& s : spots) {
        EXPECT_TRUE(spot_names.insert(s.name).second) << s.name;
        ASSERT_LT(s.gobo_index, show->gobos.size());
        EXPECT_EQ(show->gobos[s.gobo_index].name, s.gobo) << s.name;
        EXPECT_LT(s.optics.gobo2.value_or(0), show->gobos.size()) << s.name;
        if (s.name != "Hazer") {
            EXPECT_GT(s.intensity * s.candela, 0.0f) << s.name;
        }
    }
    for (std::size_t i = 0; i < rig.fixtures.size(); ++i) EXPECT_EQ(spots[i].name, rig.fixtures[i].name);
}

// The ten gobo spots the demo had, hung as fixed profiles: FOH 1-8 on the FOH truss as 111-118
// at 1/201-208, BACK 1-2 on the back truss as 211-212 at 2/201-202, their focus, zoom, gobo and
// colour in their looks, each at a quarter.
TEST(DemoShow, TheOldSpotsAreFixedProfiles) {
    auto show = io::load_show(demo_show);
    ASSERT_TRUE(show) << show.error().message;
    const Rig& rig = show->rig;
    std::vector<int> numbers;
    for (std::size_t i = 0; i < rig.fixtures.size(); ++i) {
        const Fixture& f = rig.fixtures[i];
        if (rig.types[f.type].name.rfind("Fixed Profile 750", 0) != 0) continue;
        numbers.push_back(f.number);
        const bool foh = f.number < 200;
        EXPECT_EQ(f.name, (foh ? "FOH " : "BACK ") + std::to_string(f.number % 10)) << f.number;
        EXPECT_EQ(f.mode, "Dimmer") << f.name;
        EXPECT_EQ(f.universe, foh ? 1 : 2) << f.name;
        EXPECT_EQ(f.address, 200 + f.number % 10) << f.name;
        EXPECT_FLOAT_EQ(f.position.y, foh ? -1.5f : 2.5f) << f.name;
        EXPECT_FLOAT_EQ(f.position.z, 6.095f) << f.name;
        EXPECT_FLOAT_EQ(show->fixture_states[i].dimmer, 0.25f) << f.name;
    }
    EXPECT_EQ(numbers, (std::vector<int>{111, 112, 113, 114, 115, 116, 117, 118, 211, 212}));

    // FOH 1 as the spot was (at z 6.2, pan -41.7, tilt 29.7), hung 10.5 cm lower and tilted to land
    // where it did: 22 deg, the star, a warm gel.
    const auto foh1 =
        std::find_if(rig.fixtures.begin(), rig.fixtures.end(), [](const Fixture& f) { return f.number == 111; });
    ASSERT_NE(foh1, rig.fixtures.end());
    const std::size_t i = std::size_t(foh1 - rig.fixtures.begin());
    EXPECT_EQ(foh1->position, glm::vec3(-5.25f, -1.5f, 6.095f));
    const Spot spot = frame_spots(*show, 0.0, 1.0 / 30.0).at(i);
    EXPECT_EQ(spot.name, "FOH 1");
    EXPECT_FLOAT_EQ(spot.pan_deg, -41.7f);
    EXPECT_FLOAT_EQ(spot.tilt_deg, 30.19f);
    EXPECT_FLOAT_EQ(spot.beam_angle_deg, 22.0f);
    EXPECT_EQ(spot.gobo, "star");
    EXPECT_EQ(spot.color, glm::vec3(1.0f, 0.75f, 0.45f));
    EXPECT_FLOAT_EQ(spot.intensity, 0.25f);
    // 6,000 lm in a 22 deg beam of a 28.05 deg field (photometry.hpp).
    EXPECT_NEAR(spot.field_angle_deg, 28.046f, 1e-3f);
    EXPECT_NEAR(spot.candela, 51054.8f, 1.0f);
}

// Every fixture of the demo hangs from its truss with its base 5 mm under the truss's underside:
// straight up from the lens, the truss is half the type's body height (the base's top, as the
// bodies are drawn) plus 5 mm away. The base never cuts into the truss.
TEST(DemoShow, EveryLightHangsJustUnderItsTruss) {
    auto show = io::load_show(demo_show);
    ASSERT_TRUE(show) << show.error().message;
    ASSERT_EQ(show->rig.fixtures.size(), 27u);
    for (const Fixture& f : show->rig.fixtures) {
        if (f.number == 301) continue;  // the hazer stands on the floor (DemoShow.HasALightHazeAndAHazer)
        EXPECT_EQ(f.mounting_deg, mounting_deg(Mounting::hung)) << f.name;
        const auto hit = raycast(show->venue, Ray{f.position, {0.0f, 0.0f, 1.0f}});
        ASSERT_TRUE(hit) << f.name;
        EXPECT_EQ(show->venue.objects[hit->object].name, f.position.y < 0.0f ? "front truss" : "back truss") << f.name;
        EXPECT_NEAR(hit->distance, 0.5f * show->rig.types[f.type].body_size.z + 0.005f, 1e-5f) << f.name;
    }
}

class RigTest : public IoTest {
protected:
    // A show on the minimal venue with `rig` (a JSON object) on line 3.
    fs::path write_rig_show(const std::string& rig) {
        write_text(dir() / "venue.json", minimal_venue);
        const fs::path show = dir() / "show.json";
        write_text(show, "{\n  \"venue\": \"venue.json\",\n  \"rig\": " + rig + "\n}\n");
        return show;
    }

    // A rig of the built-in types as "spot", "beam" and "small" and the given fixtures.
    fs::path write_fixtures(const std::string& fixtures) {
        return write_rig_show(R"({"fixture_types": {"spot": "profile_1200", "beam": "beam_190", "small": "spot_60"},
                                  "fixtures": [)" +
                              fixtures + "]}");
    }

    // A show whose one fixture's look is `look`, all on line 3: `  "rig": ` and the rig take the
    // first 120 columns, so the look starts in column 121.
    fs::path write_one_line_look(const std::string& look) {
        return write_rig_show(
            R"({"fixture_types": {"s": "spot_60"}, "fixtures": [{"number": 1, "name": "S", "type": "s", )"
            R"("address": 1, "look": )" +
            look + "}]}");
    }

    // The error of a rig with one profile fixture whose look is `look` (a JSON object).
    std::string look_error(const std::string& look, const std::string& type = "spot") {
        return load_error(write_fixtures(R"({"number": 1, "name": "S", "type": ")" + type +
                                         R"(", "address": 1, "position": [0, 0, 6], "look": )" + look + "}"));
    }

    Result<Show> load(const fs::path& show) { return io::load_show(show, gobo_dir); }
};

TEST_F(RigTest, FixturesWithTheirPatchAndLooks) {
    auto show = load(write_fixtures(R"(
      {"number": 101, "name": "Spot 1", "type": "spot", "mode": "Basic", "universe": 2, "address": 10,
       "position": [1, -1.5, 6.2], "mounting": [0, 0, 90],
       "look": {"pan": -30, "tilt": 45.5, "zoom": 20, "dimmer": 0.7, "color": [1, 0.5, 0.25],
                "gobo1": "Dots", "gobo1_rotation": 30, "gobo1_spin_rpm": -12, "gobo2": 4,
                "gobo2_rotation": 5, "gobo2_spin_rpm": 2, "prism": "4-facet linear", "prism_rotation": 90,
                "prism_spin_rpm": 3, "iris": 0.5, "focus": 0.25, "frost": 0.1, "strobe_hz": 8}},
      {"number": 102, "name": "Beam 1", "type": "beam", "address": 1, "look": {"color": "Cyan", "prism": 1}})"));
    ASSERT_TRUE(show) << show.error().message;
    ASSERT_EQ(show->rig.types.size(), 3u);
    // Types in the order of their show names: beam, small, spot.
    EXPECT_EQ(show->rig.types[0].name, "Beam 190 (modelled on a Clay Paky Sharpy class beam)");
    EXPECT_EQ(show->rig.types[2].name, "Profile 1200 (modelled on a Robe BMFL Spot class profile)");
    ASSERT_EQ(show->rig.fixtures.size(), 2u);
    ASSERT_EQ(show->fixture_states.size(), 2u);

    const Fixture& f = show->rig.fixtures[0];
    EXPECT_EQ(f.number, 101);
    EXPECT_EQ(f.name, "Spot 1");
    EXPECT_EQ(f.type, 2u);
    EXPECT_EQ(f.mode, "Basic");
    EXPECT_EQ(f.universe, 2);
    EXPECT_EQ(f.address, 10);
    EXPECT_EQ(f.position, glm::vec3(1.0f, -1.5f, 6.2f));
    EXPECT_EQ(f.mounting_deg, glm::vec3(0.0f, 0.0f, 90.0f));

    const FixtureState& s = show->fixture_states[0];
    EXPECT_FLOAT_EQ(s.pan_deg, -30.0f);
    EXPECT_FLOAT_EQ(s.tilt_deg, 45.5f);
    EXPECT_FLOAT_EQ(s.zoom_deg, 20.0f);
    EXPECT_FLOAT_EQ(s.dimmer, 0.7f);
    EXPECT_EQ(s.color, glm::vec3(1.0f, 0.5f, 0.25f));
    EXPECT_EQ(s.gobos[0].slot, 2);  // Open, Star, Dots
    EXPECT_FLOAT_EQ(s.gobos[0].rotation_deg, 30.0f);
    EXPECT_FLOAT_EQ(s.gobos[0].spin_rpm, -12.0f);
    EXPECT_EQ(s.gobos[1].slot, 4);
    EXPECT_FLOAT_EQ(s.gobos[1].rotation_deg, 5.0f);
    EXPECT_FLOAT_EQ(s.gobos[1].spin_rpm, 2.0f);
    EXPECT_EQ(s.prism_slot, 2);
    EXPECT_FLOAT_EQ(s.prism_rotation_deg, 90.0f);
    EXPECT_FLOAT_EQ(s.prism_spin_rpm, 3.0f);
    EXPECT_FLOAT_EQ(s.iris, 0.5f);
    EXPECT_FLOAT_EQ(s.focus, 0.25f);
    EXPECT_FLOAT_EQ(s.frost, 0.1f);
    EXPECT_EQ(s.shutter, ShutterMode::strobe);
    EXPECT_FLOAT_EQ(s.strobe_hz, 8.0f);

    // The beam: its first mode, colour from its wheel, the prism by index, the rest at home.
    const Fixture& b = show->rig.fixtures[1];
    EXPECT_EQ(b.mode, "Standard");
    EXPECT_EQ(b.universe, 1);
    const FixtureState& bs = show->fixture_states[1];
    const FixtureType& beam = show->rig.types[0];
    ASSERT_TRUE(beam.color_wheel);
    EXPECT_EQ(beam.color_wheel->slots[std::size_t(bs.color_slot)].name, "Cyan");
    EXPECT_EQ(bs.color, beam.color_wheel->slots[std::size_t(bs.color_slot)].color);
    EXPECT_EQ(bs.prism_slot, 1);
    const FixtureState home = home_state(beam, *beam.find_mode("Standard"));
    EXPECT_EQ(bs.pan_deg, home.pan_deg);
    EXPECT_EQ(bs.tilt_deg, home.tilt_deg);
    EXPECT_EQ(bs.dimmer, home.dimmer);
    EXPECT_EQ(bs.zoom_deg, 3.8f);  // no Zoom channel: the fixed beam

    // As spots: one per fixture, the gobos by name.
    const std::vector<Spot> spots = frame_spots(*show, 0.0, 0.0);
    ASSERT_EQ(spots.size(), 2u);
    EXPECT_EQ(spots[0].gobo, "dots");
    EXPECT_EQ(show->gobos[spots[0].gobo_index].name, "dots");
    ASSERT_TRUE(spots[0].optics.gobo2);
    EXPECT_EQ(show->gobos[*spots[0].optics.gobo2].name, "lines");  // static wheel slot 4
    EXPECT_EQ(spots[0].optics.prism_facets, 4);
    EXPECT_TRUE(spots[0].optics.prism_linear);
    EXPECT_EQ(spots[1].gobo, "open");
    EXPECT_EQ(spots[1].optics.prism_facets, 8);
}

TEST_F(RigTest, NoLookIsTheHomeState) {
    auto show = load(write_fixtures(R"({"number": 1, "name": "S", "type": "spot", "mode": "Extended", "address": 1})"));
    ASSERT_TRUE(show) << show.error().message;
    const FixtureType& type = show->rig.types[show->rig.fixtures[0].type];
    const FixtureState home = home_state(type, *type.find_mode("Extended"));
    const FixtureState& s = show->fixture_states[0];
    EXPECT_EQ(s.pan_deg, home.pan_deg);
    EXPECT_EQ(s.tilt_deg, home.tilt_deg);
    EXPECT_EQ(s.zoom_deg, home.zoom_deg);
    EXPECT_EQ(s.dimmer, 0.0f);
    EXPECT_EQ(s.gobos[0].slot, 0);
    EXPECT_EQ(s.shutter, ShutterMode::open);
    EXPECT_EQ(show->rig.fixtures[0].position, glm::vec3(0.0f));
}

// A hazer's look sets its output and fan; its home state has both off. A light's look may not
// give them: nothing would show them and no saved look could write them back.
TEST_F(RigTest, AHazersLookSetsItsOutputAndFan) {
    const std::string types = R"({"fixture_types": {"h": "hazer", "spot": "profile_1200"}, "fixtures": [)";
    auto show = load(write_rig_show(types + R"({"number": 1, "name": "H", "type": "h", "address": 1,
        "look": {"haze_output": 0.6, "fan": 0.25}}, {"number": 2, "name": "G", "type": "h", "address": 4}]})"));
    ASSERT_TRUE(show) << show.error().message;
    EXPECT_EQ(show->fixture_states[0].haze_output, 0.6f);
    EXPECT_EQ(show->fixture_states[0].fan, 0.25f);
    EXPECT_EQ(show->fixture_states[1].haze_output, 0.0f);
    EXPECT_EQ(show->fixture_states[1].fan, 0.0f);
    // 40 x 0.6 x (0.5 + 0.5 x 0.25)
    EXPECT_FLOAT_EQ(frame_atmosphere(*show, show->fixture_states).haze_percent, 15.0f);

    const auto error = [&](const std::string& fixture) { return load_error(write_rig_show(types + fixture + "]}")); };
    EXPECT_EQ(error(R"({"number": 1, "name": "H", "type": "h", "address": 1, "look": {"haze_output": 1.5}})"),
              show_file() + ": rig.fixtures[0].look.haze_output: 1.5 is out of range [0, 1]");
    EXPECT_EQ(error(R"({"number": 1, "name": "H", "type": "h", "address": 1, "look": {"fan": "high"}})"),
              show_file() + ": rig.fixtures[0].look.fan: expected a number, got \"high\"");
    EXPECT_EQ(error(R"({"number": 1, "name": "S", "type": "spot", "address": 1, "look": {"haze_output": 0}})"),
              show_file() + ": rig.fixtures[0].look.haze_output: fixture type \"spot\" is not a hazer");
    EXPECT_EQ(error(R"({"number": 1, "name": "S", "type": "spot", "address": 1, "look": {"fan": 1}})"),
              show_file() + ": rig.fixtures[0].look.fan: fixture type \"spot\" is not a hazer");
}

TEST_F(RigTest, AimSolvesPanAndTiltFromHome) {
    auto show = load(write_fixtures(R"({"number": 1, "name": "S", "type": "spot", "address": 1,
                                        "position": [2, -1.5, 6.2], "look": {"aim": [-0.6, -1.0, 1.2]}})"));
    ASSERT_TRUE(show) << show.error().message;
    const Fixture& f = show->rig.fixtures[0];
    const FixtureType& type = show->rig.types[f.type];
    const FixtureState home = home_state(type, *type.find_mode(f.mode));
    const auto expected = aim_at(f, type, {-0.6f, -1.0f, 1.2f}, {home.pan_deg, home.tilt_deg});
    ASSERT_TRUE(expected);
    EXPECT_EQ(show->fixture_states[0].pan_deg, expected->pan_deg);
    EXPECT_EQ(show->fixture_states[0].tilt_deg, expected->tilt_deg);
    // Hung at pan = tilt = 0 the beam points down: this target needs a real tilt.
    EXPECT_GT(std::abs(expected->tilt_deg), 10.0f);
}

TEST_F(RigTest, TypeFileRelativeToTheShow) {
    fs::create_directories(dir() / "types");
    fs::copy_file(source_dir / "lighting/profiles/spot_60.json", dir() / "types/small.json");
    auto show = load(write_rig_show(R"({"fixture_types": {"mine": "types/small.json"},
        "fixtures": [{"number": 7, "name": "Mine", "type": "mine", "address": 100, "look": {"gobo1": "Star"}}]})"));
    ASSERT_TRUE(show) << show.error().message;
    ASSERT_EQ(show->rig.types.size(), 1u);
    EXPECT_EQ(show->rig.fixtures[0].mode, "8-channel");
    EXPECT_EQ(show->fixture_states[0].gobos[0].slot, 1);
    EXPECT_FLOAT_EQ(show->fixture_states[0].zoom_deg, 16.0f);
}

TEST_F(RigTest, WheelGobosAreLoadedOnceInWheelOrder) {
    auto show = load(write_rig_show(R"({"fixture_types": {"small": "spot_60"},
        "fixtures": [{"number": 1, "name": "A", "type": "small", "address": 1, "look": {"gobo1": "Star"}},
                     {"number": 2, "name": "B", "type": "small", "address": 9, "look": {"gobo1": "Star"}}]})"));
    ASSERT_TRUE(show) << show.error().message;
    std::vector<std::string> names;
    for (const Gobo& g : show->gobos) names.push_back(g.name);
    // Open first, then the wheel's images in wheel order, however many fixtures show them.
    EXPECT_EQ(names, (std::vector<std::string>{"open", "star", "dots", "breakup", "window", "lines", "color", "arrow",
                                               "letter_f"}));
    const std::vector<Spot> spots = frame_spots(*show, 0.0, 0.0);
    ASSERT_EQ(spots.size(), 2u);
    EXPECT_EQ(spots[0].gobo_index, 1u);
    EXPECT_EQ(spots[1].gobo_index, 1u);
}

TEST_F(RigTest, EmptyRigLoadsNothing) {
    auto show = load(write_rig_show(R"({"fixture_types": {}, "fixtures": []})"));
    ASSERT_TRUE(show) << show.error().message;
    EXPECT_TRUE(show->rig.types.empty());
    EXPECT_TRUE(show->rig.fixtures.empty());
    EXPECT_TRUE(show->gobos.empty());
}

// Rig errors: each with its exact message.

TEST_F(RigTest, UnknownRigField) {
    EXPECT_EQ(load_error(write_rig_show(R"({"fixture_types": {}, "fixtures": [], "fixture": []})")),
              show_file() + ": rig: unknown field \"fixture\"");
}

TEST_F(RigTest, MissingFixtureTypes) {
    EXPECT_EQ(load_error(write_rig_show(R"({"fixtures": []})")),
              show_file() + ": rig: missing field \"fixture_types\"");
}

TEST_F(RigTest, MissingFixtures) {
    EXPECT_EQ(load_error(write_rig_show(R"({"fixture_types": {}})")),
              show_file() + ": rig: missing field \"fixtures\"");
}

TEST_F(RigTest, FixtureTypesNotAnObject) {
    EXPECT_EQ(load_error(write_rig_show(R"({"fixture_types": ["spot_60"], "fixtures": []})")),
              show_file() + ": rig.fixture_types: expected an object, got [\"spot_60\"]");
}

TEST_F(RigTest, FixturesNotAnArray) {
    EXPECT_EQ(load_error(write_rig_show(R"({"fixture_types": {}, "fixtures": {}})")),
              show_file() + ": rig.fixtures: expected an array, got {}");
}

TEST_F(RigTest, UnknownBuiltinType) {
    EXPECT_EQ(load_error(write_rig_show(R"({"fixture_types": {"spot": "profile_9000"}, "fixtures": []})")),
              show_file() + ": rig.fixture_types.spot: unknown fixture type \"profile_9000\" (no file " +
                  (io::builtin_profile_dir() / "profile_9000.json").string() + ")");
}

TEST_F(RigTest, MissingTypeFileRelativeToTheShow) {
    EXPECT_EQ(load_error(write_rig_show(R"({"fixture_types": {"x": "types/none.json"}, "fixtures": []})")),
              show_file() + ": rig.fixture_types.x: unknown fixture type \"types/none.json\" (no file " +
                  (dir() / "types/none.json").string() + ")");
}

TEST_F(RigTest, TypeNameNotAString) {
    EXPECT_EQ(load_error(write_rig_show(R"({"fixture_types": {"x": 3}, "fixtures": []})")),
              show_file() + ": rig.fixture_types.x: expected a string, got 3");
}

TEST_F(RigTest, BrokenTypeFileNamesItself) {
    write_text(dir() / "types/bad.json", R"({"manufacturer": "x", "name": "Bad", "modes": []})");
    const std::string message =
        load_error(write_rig_show(R"({"fixture_types": {"bad": "types/bad.json"}, "fixtures": []})"));
    const std::string prefix = (dir() / "types/bad.json").string() + ": ";
    EXPECT_EQ(message.substr(0, prefix.size()), prefix) << message;
}

TEST_F(RigTest, UnknownFixtureField) {
    EXPECT_EQ(load_error(write_fixtures(R"({"number": 1, "name": "S", "type": "spot", "address": 1, "adress": 2})")),
              show_file() + ": rig.fixtures[0]: unknown field \"adress\"");
}

TEST_F(RigTest, FixtureWithoutNumber) {
    EXPECT_EQ(load_error(write_fixtures(R"({"name": "S", "type": "spot", "address": 1})")),
              show_file() + ": rig.fixtures[0]: missing field \"number\"");
}

TEST_F(RigTest, FixtureNumberNotWhole) {
    EXPECT_EQ(load_error(write_fixtures(R"({"number": 1.5, "name": "S", "type": "spot", "address": 1})")),
              show_file() + ": rig.fixtures[0].number: expected a whole number, got 1.5");
}

TEST_F(RigTest, FixtureNumberZero) {
    EXPECT_EQ(load_error(write_fixtures(R"({"number": 0, "name": "S", "type": "spot", "address": 1})")),
              show_file() + ": rig.fixtures[0].number: 0 is out of range [1, 999999]");
}

TEST_F(RigTest, FixtureWithoutName) {
    EXPECT_EQ(load_error(write_fixtures(R"({"number": 1, "type": "spot", "address": 1})")),
              show_file() + ": rig.fixtures[0]: missing field \"name\"");
}

TEST_F(RigTest, FixtureWithAnEmptyName) {
    EXPECT_EQ(load_error(write_fixtures(R"({"number": 1, "name": "", "type": "spot", "address": 1})")),
              show_file() + ": rig.fixtures[0].name: expected a non-empty string, got \"\"");
}

TEST_F(RigTest, UnknownFixtureType) {
    EXPECT_EQ(load_error(write_fixtures(R"({"number": 1, "name": "S", "type": "wash", "address": 1})")),
              show_file() +
                  ": rig.fixtures[0].type: unknown fixture type \"wash\" "
                  "(fixture_types: \"beam\", \"small\", \"spot\")");
}

TEST_F(RigTest, FixtureWithoutAddress) {
    EXPECT_EQ(load_error(write_fixtures(R"({"number": 1, "name": "S", "type": "spot"})")),
              show_file() + ": rig.fixtures[0]: missing field \"address\"");
}

TEST_F(RigTest, AddressPastTheUniverse) {
    EXPECT_EQ(load_error(write_fixtures(R"({"number": 1, "name": "S", "type": "spot", "address": 513})")),
              show_file() + ": rig.fixtures[0].address: 513 is out of range [1, 512]");
}

TEST_F(RigTest, UniverseZero) {
    EXPECT_EQ(load_error(write_fixtures(R"({"number": 1, "name": "S", "type": "spot", "universe": 0, "address": 1})")),
              show_file() + ": rig.fixtures[0].universe: 0 is out of range [1, 63999]");
}

TEST_F(RigTest, PositionNotAVector) {
    EXPECT_EQ(load_error(
                  write_fixtures(R"({"number": 1, "name": "S", "type": "spot", "address": 1, "position": [1, 2]})")),
              show_file() + ": rig.fixtures[0].position: expected [x, y, z], got [1,2]");
}

TEST_F(RigTest, DuplicateFixtureName) {
    EXPECT_EQ(load_error(write_fixtures(R"({"number": 1, "name": "S", "type": "spot", "address": 1},
                                           {"number": 2, "name": "S", "type": "spot", "address": 100})")),
              show_file() + ": rig.fixtures[1].name: name \"S\" is already used by rig.fixtures[0]");
}

// The light limit (docs/show-format.md, "Limits"): 16,384 fixtures load, one more is refused
// before any is read, with one line.
TEST_F(RigTest, MoreLightsThanTheLimitAreRefused) {
    const auto fixtures = [](int count) {
        std::string list;
        for (int i = 0; i < count; ++i)
            list += std::string(i ? "," : "") + "{\"number\": " + std::to_string(i + 1) + ", \"name\": \"S" +
                    std::to_string(i + 1) + "\", \"type\": \"spot\", \"universe\": " + std::to_string(1 + i / 16) +
                    ", \"address\": " + std::to_string(1 + 32 * (i % 16)) + "}";
        return list;
    };
    const auto show = load(write_fixtures(fixtures(16384)));
    ASSERT_TRUE(show) << show.error().message;
    EXPECT_EQ(show->rig.fixtures.size(), 16384u);
    EXPECT_EQ(load_error(write_fixtures(fixtures(16385))),
              show_file() + ": rig.fixtures: 16385 lights, more than the 16384 a show may have");
}

TEST_F(RigTest, PatchOverlap) {
    // Extended is 32 slots: 1..32 and 20..51 share 20..32.
    EXPECT_EQ(load_error(write_fixtures(R"({"number": 101, "name": "S1", "type": "spot", "address": 1},
                                           {"number": 102, "name": "S2", "type": "spot", "address": 20})")),
              show_file() + ": rig.fixtures: fixtures 101 \"S1\" and 102 \"S2\" overlap in universe 1 at slots 20..32");
}

TEST_F(RigTest, SameAddressInAnotherUniverseIsFine) {
    auto show = load(write_fixtures(R"({"number": 101, "name": "S1", "type": "spot", "address": 1},
                                       {"number": 102, "name": "S2", "type": "spot", "universe": 2, "address": 1})"));
    ASSERT_TRUE(show) << show.error().message;
}

TEST_F(RigTest, PatchDuplicateNumber) {
    EXPECT_EQ(load_error(write_fixtures(R"({"number": 101, "name": "S1", "type": "spot", "address": 1},
                                           {"number": 101, "name": "S2", "type": "spot", "address": 100})")),
              show_file() + ": rig.fixtures: fixture 101 \"S2\": duplicate fixture number, also used by \"S1\"");
}

TEST_F(RigTest, PatchUnknownMode) {
    EXPECT_EQ(load_error(
                  write_fixtures(R"({"number": 101, "name": "S1", "type": "spot", "mode": "Full", "address": 1})")),
              show_file() +
                  ": rig.fixtures: fixture 101 \"S1\": unknown mode \"Full\" for type "
                  "\"Profile 1200 (modelled on a Robe BMFL Spot class profile)\" (modes: \"Extended\", \"Basic\")");
}

TEST_F(RigTest, PatchFootprintPastTheUniverse) {
    EXPECT_EQ(load_error(write_fixtures(R"({"number": 101, "name": "S1", "type": "spot", "address": 500})")),
              show_file() + ": rig.fixtures: fixture 101 \"S1\": footprint 500..531 ends past slot 512");
}

TEST_F(RigTest, UnknownLookField) {
    EXPECT_EQ(look_error(R"({"gobo": "Star"})"), show_file() + ": rig.fixtures[0].look: unknown field \"gobo\"");
}

TEST_F(RigTest, LookNotAnObject) {
    EXPECT_EQ(look_error("[]"), show_file() + ": rig.fixtures[0].look: expected an object, got []");
}

TEST_F(RigTest, PanOutsideTheTypesRange) {
    EXPECT_EQ(look_error(R"({"pan": 300})"),
              show_file() + ": rig.fixtures[0].look.pan: 300 is out of range [-270, 270]");
}

TEST_F(RigTest, TiltOutsideTheTypesRange) {
    EXPECT_EQ(look_error(R"({"tilt": -126})", "beam"),
              show_file() + ": rig.fixtures[0].look.tilt: -126 is out of range [-125, 125]");
}

TEST_F(RigTest, PanOfTheWrongType) {
    EXPECT_EQ(look_error(R"({"pan": "left"})"),
              show_file() + ": rig.fixtures[0].look.pan: expected a number, got \"left\"");
}

TEST_F(RigTest, AimWithPan) {
    EXPECT_EQ(look_error(R"({"aim": [0, 0, 0], "pan": 10})"),
              show_file() + ": rig.fixtures[0].look.aim: give either \"aim\" or \"pan\" and \"tilt\", not both");
}

TEST_F(RigTest, AimNotAPoint) {
    EXPECT_EQ(look_error(R"({"aim": [1, 2]})"),
              show_file() + ": rig.fixtures[0].look.aim: expected [x, y, z], got [1,2]");
}

TEST_F(RigTest, AimOutOfReach) {
    // Straight up from a hung beam needs tilt 180; it tilts 125 either way.
    EXPECT_EQ(look_error(R"({"aim": [0, 0, 10]})", "beam"),
              show_file() + ": rig.fixtures[0].look.aim: [0,0,10] is out of the fixture's pan and tilt range");
}

TEST_F(RigTest, AimAtTheLens) {
    EXPECT_EQ(look_error(R"({"aim": [0, 0, 6]})"),
              show_file() + ": rig.fixtures[0].look.aim: [0,0,6] is out of the fixture's pan and tilt range");
}

TEST_F(RigTest, ZoomOutsideTheTypesRange) {
    EXPECT_EQ(look_error(R"({"zoom": 60})"), show_file() + ": rig.fixtures[0].look.zoom: 60 is out of range [5.5, 55]");
}

TEST_F(RigTest, ZoomOnAFixedBeam) {
    EXPECT_EQ(look_error(R"({"zoom": 10})", "beam"),
              show_file() + ": rig.fixtures[0].look.zoom: 10 is out of range [3.8, 3.8]");
}

TEST_F(RigTest, DimmerAboveOne) {
    EXPECT_EQ(look_error(R"({"dimmer": 1.5})"),
              show_file() + ": rig.fixtures[0].look.dimmer: 1.5 is out of range [0, 1]");
}

TEST_F(RigTest, IrisBelowZero) {
    EXPECT_EQ(look_error(R"({"iris": -0.1})"),
              show_file() + ": rig.fixtures[0].look.iris: -0.1 is out of range [0, 1]");
}

TEST_F(RigTest, FocusAboveOne) {
    EXPECT_EQ(look_error(R"({"focus": 2})"), show_file() + ": rig.fixtures[0].look.focus: 2 is out of range [0, 1]");
}

TEST_F(RigTest, FrostAboveOne) {
    EXPECT_EQ(look_error(R"({"frost": 1.01})"),
              show_file() + ": rig.fixtures[0].look.frost: 1.01 is out of range [0, 1]");
}

TEST_F(RigTest, StrobeTooFast) {
    EXPECT_EQ(look_error(R"({"strobe_hz": 200})"),
              show_file() + ": rig.fixtures[0].look.strobe_hz: 200 is out of range [0, 100]");
}

TEST_F(RigTest, ColorComponentAboveOne) {
    EXPECT_EQ(look_error(R"({"color": [1, 2, 0]})"),
              show_file() + ": rig.fixtures[0].look.color: [1,2,0] has a component outside [0, 1]");
}

TEST_F(RigTest, UnknownColourWheelSlot) {
    EXPECT_EQ(look_error(R"({"color": "Teal"})", "small"),
              show_file() +
                  ": rig.fixtures[0].look.color: unknown slot \"Teal\" of the colour wheel (\"Open\", "
                  "\"Red\", \"Orange\", \"Yellow\", \"Green\", \"Cyan\", \"Blue\", \"Magenta\", \"Pink\")");
}

TEST_F(RigTest, ColourWheelSlotPastTheWheel) {
    EXPECT_EQ(look_error(R"({"color": 9})", "small"),
              show_file() + ": rig.fixtures[0].look.color: 9 is out of range [0, 8] of the colour wheel");
}

TEST_F(RigTest, UnknownGoboSlot) {
    EXPECT_EQ(look_error(R"({"gobo1": "Stars"})", "small"),
              show_file() +
                  ": rig.fixtures[0].look.gobo1: unknown slot \"Stars\" of the first gobo wheel (\"Open\", "
                  "\"Star\", \"Dots\", \"Breakup\", \"Window\", \"Lines\", \"Stained glass\", \"Arrow\", "
                  "\"Letter F\")");
}

TEST_F(RigTest, GoboSlotPastTheWheel) {
    EXPECT_EQ(look_error(R"({"gobo1": 9})", "small"),
              show_file() + ": rig.fixtures[0].look.gobo1: 9 is out of range [0, 8] of the first gobo wheel");
}

TEST_F(RigTest, GoboSlotOfTheWrongType) {
    EXPECT_EQ(look_error(R"({"gobo1": true})"),
              show_file() + ": rig.fixtures[0].look.gobo1: expected a slot number or name, got true");
}

TEST_F(RigTest, GoboRotationOfTheWrongType) {
    EXPECT_EQ(look_error(R"({"gobo1_rotation": "fast"})"),
              show_file() + ": rig.fixtures[0].look.gobo1_rotation: expected a number, got \"fast\"");
}

TEST_F(RigTest, SecondGoboOnATypeWithOneWheel) {
    EXPECT_EQ(look_error(R"({"gobo2": "Dots"})", "small"),
              show_file() + ": rig.fixtures[0].look.gobo2: fixture type \"small\" has no second gobo wheel");
}

TEST_F(RigTest, PrismOnATypeWithoutOne) {
    EXPECT_EQ(look_error(R"({"prism": 1})", "small"),
              show_file() + ": rig.fixtures[0].look.prism: fixture type \"small\" has no prism wheel");
}

TEST_F(RigTest, UnknownPrismSlot) {
    EXPECT_EQ(look_error(R"({"prism": "5-facet"})"),
              show_file() +
                  ": rig.fixtures[0].look.prism: unknown slot \"5-facet\" of the prism wheel (\"Open\", "
                  "\"3-facet circular\", \"4-facet linear\")");
}

TEST_F(RigTest, ErrorNamesTheFixturesIndex) {
    EXPECT_EQ(load_error(write_fixtures(R"({"number": 1, "name": "A", "type": "small", "address": 1},
                                           {"number": 2, "name": "B", "type": "small", "address": 9, "look": {"dimmer": 3}})")),
              show_file() + ": rig.fixtures[1].look.dimmer: 3 is out of range [0, 1]");
}

TEST_F(RigTest, BadLookAndPlaceNumbers) {
    const std::vector<BadInput> table = {
        {R"({"pan": 1e308})", "look.pan: 1e+308 is out of range [-270, 270]"},
        {R"({"tilt": -1e308})", "look.tilt: -1e+308 is out of range [-135, 135]"},
        {R"({"zoom": 1e308})", "look.zoom: 1e+308 is out of range [5.5, 55]"},
        {R"({"aim": [1e308, 0, 0]})", "look.aim: [1e+308,0,0] has a component outside [-1000, 1000]"},
        {R"({"gobo1_rotation": 1e308})", "look.gobo1_rotation: 1e+308 is out of range [-720, 720]"},
        {R"({"gobo2_spin_rpm": -1e308})", "look.gobo2_spin_rpm: -1e+308 is out of range [-1000, 1000]"},
        {R"({"prism_rotation": 721})", "look.prism_rotation: 721 is out of range [-720, 720]"},
        {R"({"prism_spin_rpm": 1001})", "look.prism_spin_rpm: 1001 is out of range [-1000, 1000]"},
        {R"({"color": [0, 1e308, 0]})", "look.color: [0,1e+308,0] has a component outside [0, 1]"},
        {R"({"strobe_hz": 1e308})", "look.strobe_hz: 1e+308 is out of range [0, 100]"},
        {R"({"pan": "nan"})", "look.pan: expected a number, got \"nan\""},
        {R"({"color": [1, 1]})", "look.color: expected [x, y, z], got [1,1]"},
        // A typo'd duplicate fails like an unknown field instead of keeping one of the two.
        {R"({"dimmer": 0.5, "dimmer": 1})", "look: duplicate field \"dimmer\""},
    };
    for (const BadInput& bad : table) {
        SCOPED_TRACE(bad.json);
        EXPECT_EQ(look_error(bad.json), show_file() + ": rig.fixtures[0]." + bad.expected);
    }
    EXPECT_EQ(load_error(write_fixtures(
                  R"({"number": 1, "name": "S", "type": "spot", "address": 1, "position": [0, 0, 1e308]})")),
              show_file() + ": rig.fixtures[0].position: [0,0,1e+308] has a component outside [-1000, 1000]");
    EXPECT_EQ(load_error(write_fixtures(
                  R"({"number": 1, "name": "S", "type": "spot", "address": 1, "mounting": [1e308, 0, 0]})")),
              show_file() + ": rig.fixtures[0].mounting: [1e+308,0,0] has a component outside [-720, 720]");
    EXPECT_EQ(load_error(write_fixtures(R"({"number": 1, "name": "S", "type": "spot", "address": 1, "address": 2})")),
              show_file() + ": rig.fixtures[0]: duplicate field \"address\"");
    EXPECT_EQ(load_error(write_fixtures(R"({"number": 1, "name": "A", "type": "small", "address": 1},
        {"number": 2, "name": "B", "type": "small", "address": 9, "look": {"tilt": 1, "color": [1, 1, 1], "tilt": 2}})")),
              show_file() + ": rig.fixtures[1].look: duplicate field \"tilt\"");
}

// A look's zoom may be anything the type's zoom spans, its ends included; a hair past either is
// refused with the range.
TEST_F(RigTest, ZoomAtTheEndsOfTheTypesRange) {
    auto show = load(write_fixtures(R"({"number": 1, "name": "A", "type": "spot", "address": 1, "look": {"zoom": 5.5}},
                                       {"number": 2, "name": "B", "type": "spot", "address": 40, "look": {"zoom": 55}})"));
    ASSERT_TRUE(show) << show.error().message;
    EXPECT_FLOAT_EQ(show->fixture_states[0].zoom_deg, 5.5f);
    EXPECT_FLOAT_EQ(show->fixture_states[1].zoom_deg, 55.0f);
    EXPECT_FLOAT_EQ(frame_spots(*show, 0.0, 0.0).at(1).beam_angle_deg, 55.0f);
    EXPECT_EQ(look_error(R"({"zoom": 5.4})"),
              show_file() + ": rig.fixtures[0].look.zoom: 5.4 is out of range [5.5, 55]");
    EXPECT_EQ(look_error(R"({"zoom": 55.1})"),
              show_file() + ": rig.fixtures[0].look.zoom: 55.1 is out of range [5.5, 55]");
}

// What nlohmann cannot turn into a number: the line and column of the token, as for other
// syntax errors. The look starts in column 121 of line 3 (write_one_line_look).
TEST_F(RigTest, NumbersBeyondADoubleAndNonNumbers) {
    const std::vector<BadInput> table = {
        {R"({"pan": 1e999})", "3:133: number 1e999 is out of range"},
        {R"({"pan": -1e999})", "3:134: number -1e999 is out of range"},
        {R"({"pan": NaN})",
         "3:129: malformed JSON: syntax error while parsing value - invalid literal; last read: '\"pan\": N'"},
        {R"({"pan": -Infinity})",
         "3:130: malformed JSON: syntax error while parsing value - invalid number; expected digit after '-'; last "
         "read: '-I'"},
    };
    for (const BadInput& bad : table) {
        SCOPED_TRACE(bad.json);
        EXPECT_EQ(load_error(write_one_line_look(bad.json)), show_file() + ":" + bad.expected);
    }
}

TEST_F(RigTest, DeepNestingIsRefusedBeforeItIsParsed) {
    // 100,000 levels crashed the program (the stack overflowed). The root, the rig, its fixtures,
    // the fixture and the look are levels 1 to 5, so the bracket that opens level 65 is the pan's
    // 60th, in column 120 + 8 + 60.
    EXPECT_EQ(load_error(write_one_line_look(R"({"pan": )" + test::nested_arrays(100000) + "}")),
              show_file() + ":3:188: nested deeper than 64 levels");
    // Brackets in strings do not count, and 64 levels are parsed (then refused as a pan).
    auto show = load(
        write_fixtures(R"({"number": 1, "name": ")" + std::string(100, '[') + R"(", "type": "small", "address": 1})"));
    ASSERT_TRUE(show) << show.error().message;
    EXPECT_EQ(load_error(write_one_line_look(R"({"pan": )" + test::nested_arrays(59) + "}")),
              show_file() + ": rig.fixtures[0].look.pan: expected a number, got " + std::string(37, '[') + "...");
}

// Messages quote a short excerpt of what they name, however large it is.
TEST_F(RigTest, MessagesQuoteShortExcerptsOfALook) {
    EXPECT_EQ(look_error(R"({")" + std::string(1000000, 'k') + R"(": 1})"),
              show_file() + ": rig.fixtures[0].look: unknown field \"" + std::string(77, 'k') + "...\"");
    EXPECT_EQ(look_error(R"({"pan": ")" + std::string(1000000, 'p') + R"("})"),
              show_file() + ": rig.fixtures[0].look.pan: expected a number, got \"" + std::string(36, 'p') + "...");
}

TEST_F(RigTest, TypeFileThatIsNotARegularFile) {
    EXPECT_EQ(load_error(write_rig_show(R"({"fixture_types": {"x": "/dev/zero"}, "fixtures": []})")),
              "/dev/zero: not a regular file (a character device)");
}

TEST_F(RigTest, UnknownTopLevelFieldStillListsRig) {
    write_text(dir() / "venue.json", minimal_venue);
    write_text(dir() / "show.json", R"({ "venue": "venue.json", "rigs": {} })");
    EXPECT_EQ(load_error(dir() / "show.json"), show_file() + ": unknown field \"rigs\"");
}


}  // namespace
