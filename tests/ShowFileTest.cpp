// previs::io: show and venue files (the demo, every expected failure with its exact message,
// defaults, custom gobos) and atomic image saves. Needs no GL; files go to a fresh temp folder.
#include <gtest/gtest.h>
#include <unistd.h>

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <atomic>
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
#include "previs/io/fixture_type_file.hpp"
#include "previs/io/image_file.hpp"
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

// Writes an 8-bit PNG of `channels` channels from bytes.
void write_png(const fs::path& file, int width, int height, int channels,
               const std::vector<std::uint8_t>& bytes) {
    ASSERT_EQ(bytes.size(), std::size_t(width) * height * channels);
    fs::create_directories(file.parent_path());
    auto out = OIIO::ImageOutput::create(file.string());
    ASSERT_TRUE(out) << OIIO::geterror();
    OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::UINT8);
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

    // Writes venue.json (minimal unless given) and show.json with `spots` (a JSON array body).
    fs::path write_show(const std::string& spots, const std::string& venue = minimal_venue) {
        write_text(dir_ / "venue.json", venue);
        const fs::path show = dir_ / "show.json";
        write_text(show, "{\n  \"venue\": \"venue.json\",\n  \"spots\": [" + spots + "]\n}\n");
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

    // The error of a show with one spot `spot` (a JSON object) on the minimal venue.
    std::string spot_error(const std::string& spot) { return load_error(write_show(spot)); }

    std::string show_file() const { return (dir_ / "show.json").string(); }
    std::string venue_file() const { return (dir_ / "venue.json").string(); }

};

// ---------------------------------------------------------------------------------------------
// The demo show

TEST(DemoShow, Loads) {
    auto show = io::load_show(demo_show);
    ASSERT_TRUE(show) << show.error().message;

    EXPECT_GE(show->spots.size(), 8u);
    for (std::size_t i = 0; i < show->spots.size(); ++i) {
        ASSERT_LT(show->spots[i].gobo_index, show->gobos.size());
        EXPECT_EQ(show->gobos[show->spots[i].gobo_index].name, show->spots[i].gobo) << show->spots[i].name;
    }

    ASSERT_EQ(show->venue.cameras.size(), 3u);
    EXPECT_EQ(show->venue.cameras[0].name, "foh");
    EXPECT_EQ(show->venue.cameras[1].name, "side");
    EXPECT_EQ(show->venue.cameras[2].name, "top");
    EXPECT_EQ(show->find_camera("side"), std::optional<std::size_t>(1));
    EXPECT_EQ(show->find_camera("nope"), std::nullopt);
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

    auto deck = std::find_if(venue.objects.begin(), venue.objects.end(),
                             [](const VenueObject& o) { return o.name == "deck"; });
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
    EXPECT_GT(all.max.z, 6.0f);   // the trusses hang above 6 m
    EXPECT_LT(all.max.z, 12.0f);
}

// ---------------------------------------------------------------------------------------------
// Show file errors

TEST_F(IoTest, MissingShowFile) {
    const fs::path show = dir() / "missing.json";
    EXPECT_EQ(load_error(show), show.string() + ": cannot open file");
}

TEST_F(IoTest, MissingCommaNamesLineAndColumn) {
    // Line 3 holds the string "spots" (columns 3..9) that should have been preceded by a comma.
    // nlohmann reports where the offending token ends, so the column is its last character.
    write_text(dir() / "venue.json", minimal_venue);
    const fs::path show = dir() / "show.json";
    write_text(show, "{\n  \"venue\": \"venue.json\"\n  \"spots\": []\n}\n");
    EXPECT_EQ(load_error(show), show.string() +
                                    ":3:9: malformed JSON: syntax error while parsing object - "
                                    "unexpected string literal; expected '}'");
}

TEST_F(IoTest, StrayCommaNamesItsExactColumn) {
    // A one-character error: the second comma is line 2, column 18.
    write_text(dir() / "venue.json", minimal_venue);
    const fs::path show = dir() / "show.json";
    write_text(show, "{\n  \"house_lux\": 3,,\n  \"venue\": \"venue.json\", \"spots\": []\n}\n");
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

TEST_F(IoTest, UnknownGobo) {
    EXPECT_EQ(spot_error(R"({ "name": "A", "gobo": "nosuch" })"),
              show_file() + ": spots[0].gobo: unknown gobo \"nosuch\" (no file " +
                  (gobo_dir / "nosuch.png").string() + ")");
}

TEST_F(IoTest, UnknownGoboPathRelativeToTheShow) {
    EXPECT_EQ(spot_error(R"({ "name": "A", "gobo": "mine/none.png" })"),
              show_file() + ": spots[0].gobo: unknown gobo \"mine/none.png\" (no file " +
                  (dir() / "mine/none.png").string() + ")");
}

TEST_F(IoTest, BeamAngleZeroIsOutOfRange) {
    EXPECT_EQ(spot_error(R"({ "name": "A", "beam_angle": 0 })"),
              show_file() + ": spots[0].beam_angle: 0 is out of range (0, 180)");
}

TEST_F(IoTest, BeamAngle180IsOutOfRange) {
    EXPECT_EQ(spot_error(R"({ "name": "A", "beam_angle": 180 })"),
              show_file() + ": spots[0].beam_angle: 180 is out of range (0, 180)");
}

TEST_F(IoTest, BeamAngle190IsOutOfRange) {
    EXPECT_EQ(spot_error(R"({ "name": "A", "beam_angle": 190 })"),
              show_file() + ": spots[0].beam_angle: 190 is out of range (0, 180)");
}

TEST_F(IoTest, BeamAngleJustInsideTheRangeLoads) {
    auto show = io::load_show(write_show(R"({ "name": "A", "beam_angle": 179.5 }, { "name": "B", "beam_angle": 0.5 })"),
                              gobo_dir);
    ASSERT_TRUE(show) << show.error().message;
    EXPECT_FLOAT_EQ(show->spots[0].beam_angle_deg, 179.5f);
    EXPECT_FLOAT_EQ(show->spots[1].beam_angle_deg, 0.5f);
}

TEST_F(IoTest, ErrorNamesTheSpotsIndex) {
    EXPECT_EQ(spot_error(R"({ "name": "A" }, { "name": "B" }, { "name": "C", "beam_angle": 190 })"),
              show_file() + ": spots[2].beam_angle: 190 is out of range (0, 180)");
}

TEST_F(IoTest, UnknownSpotField) {
    EXPECT_EQ(spot_error(R"({ "name": "A", "beam_angel": 20 })"),
              show_file() + ": spots[0]: unknown field \"beam_angel\"");
}

TEST_F(IoTest, UnknownTopLevelField) {
    write_text(dir() / "venue.json", minimal_venue);
    write_text(dir() / "show.json", R"({ "venue": "venue.json", "spots": [], "exposure": 3 })");
    EXPECT_EQ(load_error(dir() / "show.json"), show_file() + ": unknown field \"exposure\"");
}

// DESIGN.md: an error names the file, the JSON path and the value.
TEST_F(IoTest, ColorComponentAboveOneNamesTheValue) {
    EXPECT_EQ(spot_error(R"({ "name": "A", "color": [1, 1.5, 1] })"),
              show_file() + ": spots[0].color: [1,1.5,1] has a component outside [0, 1]");
}

TEST_F(IoTest, ColorWithTwoComponents) {
    EXPECT_EQ(spot_error(R"({ "name": "A", "color": [1, 1] })"),
              show_file() + ": spots[0].color: expected [x, y, z], got [1,1]");
}

TEST_F(IoTest, PanOfTheWrongType) {
    EXPECT_EQ(spot_error(R"({ "name": "A", "pan": "ninety" })"),
              show_file() + ": spots[0].pan: expected a number, got \"ninety\"");
}

TEST_F(IoTest, IntensityAboveOne) {
    EXPECT_EQ(spot_error(R"({ "name": "A", "intensity": 1.5 })"),
              show_file() + ": spots[0].intensity: 1.5 is out of range [0, 1]");
}

TEST_F(IoTest, SpotWithoutName) {
    EXPECT_EQ(spot_error(R"({ "pan": 10 })"), show_file() + ": spots[0]: missing field \"name\"");
}

TEST_F(IoTest, DuplicateSpotName) {
    EXPECT_EQ(spot_error(R"({ "name": "A" }, { "name": "B" }, { "name": "A" })"),
              show_file() + ": spots[2].name: duplicate spot name \"A\"");
}

TEST_F(IoTest, MissingSpots) {
    write_text(dir() / "venue.json", minimal_venue);
    write_text(dir() / "show.json", R"({ "venue": "venue.json" })");
    EXPECT_EQ(load_error(dir() / "show.json"), show_file() + ": missing field \"spots\"");
}

TEST_F(IoTest, MissingVenueFile) {
    write_text(dir() / "show.json", R"({ "venue": "nowhere.json", "spots": [] })");
    EXPECT_EQ(load_error(dir() / "show.json"), (dir() / "nowhere.json").string() + ": cannot open file");
}

// ---------------------------------------------------------------------------------------------
// Venue file errors (reported through load_show, naming the venue file)

TEST_F(IoTest, VenueUnknownMaterial) {
    const std::string venue = R"({
  "objects": [ { "name": "deck", "type": "box", "material": "steel" } ],
  "cameras": [ { "name": "foh", "position": [0, -10, 3] } ]
})";
    EXPECT_EQ(load_error(write_show("", venue)),
              venue_file() + ": objects[0].material: unknown material \"steel\"");
}

TEST_F(IoTest, VenueUnknownObjectType) {
    const std::string venue = R"({
  "objects": [ { "name": "deck", "type": "box" }, { "name": "thing", "type": "cube" } ],
  "cameras": [ { "name": "foh", "position": [0, -10, 3] } ]
})";
    EXPECT_EQ(load_error(write_show("", venue)),
              venue_file() + ": objects[1].type: unknown object type \"cube\" (box, plane, cylinder, sphere or mesh)");
}

TEST_F(IoTest, VenueMissingMeshFile) {
    const std::string venue = R"({
  "objects": [ { "name": "prop", "type": "mesh", "file": "meshes/nope.obj" } ],
  "cameras": [ { "name": "foh", "position": [0, -10, 3] } ]
})";
    EXPECT_EQ(load_error(write_show("", venue)),
              venue_file() + ": objects[0].file: " + (dir() / "meshes/nope.obj").string() +
                  ": mesh file not found");
}

TEST_F(IoTest, VenueWithoutCameras) {
    const std::string venue = R"({ "objects": [ { "name": "deck", "type": "box" } ] })";
    EXPECT_EQ(load_error(write_show("", venue)), venue_file() + ": the venue has no cameras");
}

TEST_F(IoTest, VenueWithAnEmptyCameraList) {
    const std::string venue = R"({ "objects": [ { "name": "deck", "type": "box" } ], "cameras": [] })";
    EXPECT_EQ(load_error(write_show("", venue)), venue_file() + ": the venue has no cameras");
}

TEST_F(IoTest, VenueMalformedJson) {
    const std::string venue = "{\n  \"objects\": [\n    { \"name\": \"deck\" \"type\": \"box\" }\n  ]\n}\n";
    const std::string message = load_error(write_show("", venue));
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

TEST_F(IoTest, OmittedSpotFieldsTakeTheirDefaults) {
    write_text(dir() / "venue.json", minimal_venue);
    write_text(dir() / "show.json", R"({ "venue": "venue.json", "spots": [ { "name": "bare" } ] })");
    auto show = io::load_show(dir() / "show.json", gobo_dir);
    ASSERT_TRUE(show) << show.error().message;
    EXPECT_FLOAT_EQ(show->exposure_ev100, 6.0f);
    EXPECT_FLOAT_EQ(show->house_lux, 8.0f);
    ASSERT_EQ(show->spots.size(), 1u);
    const Spot& s = show->spots[0];
    EXPECT_EQ(s.name, "bare");
    EXPECT_EQ(s.position, glm::vec3(0.0f));
    EXPECT_EQ(s.mounting_deg, glm::vec3(0.0f));
    EXPECT_FLOAT_EQ(s.pan_deg, 0.0f);
    EXPECT_FLOAT_EQ(s.tilt_deg, 0.0f);
    EXPECT_FLOAT_EQ(s.beam_angle_deg, 25.0f);
    EXPECT_EQ(s.gobo, "open");
    EXPECT_EQ(s.color, glm::vec3(1.0f));
    EXPECT_FLOAT_EQ(s.intensity, 1.0f);
    EXPECT_FLOAT_EQ(s.candela, 20000.0f);
    EXPECT_FLOAT_EQ(s.edge_softness, 0.15f);
    ASSERT_EQ(show->gobos.size(), 1u);
    EXPECT_EQ(show->gobos[0].name, "open");
    EXPECT_EQ(show->spots[0].gobo_index, 0u);
}

TEST_F(IoTest, GivenFieldsOverrideTheDefaults) {
    auto show = io::load_show(write_show(R"({ "name": "A", "position": [1, 2, 3], "pan": 45, "tilt": -30,
        "beam_angle": 12, "gobo": "star", "color": [0.5, 0.25, 1], "intensity": 0.5,
        "candela": 1000, "edge_softness": 0.5, "mounting": [180, 0, 0] })"),
                              gobo_dir);
    ASSERT_TRUE(show) << show.error().message;
    const Spot& s = show->spots.at(0);
    EXPECT_EQ(s.position, glm::vec3(1, 2, 3));
    EXPECT_EQ(s.mounting_deg, glm::vec3(180, 0, 0));
    EXPECT_FLOAT_EQ(s.pan_deg, 45.0f);
    EXPECT_FLOAT_EQ(s.tilt_deg, -30.0f);
    EXPECT_FLOAT_EQ(s.beam_angle_deg, 12.0f);
    EXPECT_EQ(s.gobo, "star");
    EXPECT_EQ(s.color, glm::vec3(0.5f, 0.25f, 1.0f));
    EXPECT_FLOAT_EQ(s.intensity, 0.5f);
    EXPECT_FLOAT_EQ(s.candela, 1000.0f);
    EXPECT_FLOAT_EQ(s.edge_softness, 0.5f);
}

TEST_F(IoTest, SpotsSharingAGoboLoadItOnce) {
    auto show = io::load_show(
        write_show(R"({ "name": "A", "gobo": "star" }, { "name": "B" }, { "name": "C", "gobo": "star" })"),
        gobo_dir);
    ASSERT_TRUE(show) << show.error().message;
    ASSERT_EQ(show->gobos.size(), 2u);
    EXPECT_EQ(show->gobos[0].name, "star");
    EXPECT_EQ(show->gobos[1].name, "open");
    EXPECT_EQ(show->spots[0].gobo_index, 0u);
    EXPECT_EQ(show->spots[1].gobo_index, 1u);
    EXPECT_EQ(show->spots[2].gobo_index, 0u);
}

// ---------------------------------------------------------------------------------------------
// Custom gobos

TEST_F(IoTest, CustomGoboRelativeToTheShowIsDecodedToLinear) {
    // 3 x 2 RGB: sRGB 128 grey, black, white / red, 64, 255 128 0.
    const std::vector<std::uint8_t> bytes = {128, 128, 128, 0,  0,  0,  255, 255, 255,
                                             255, 0,   0,   64, 64, 64, 255, 128, 0};
    write_png(dir() / "my gobos/grey.png", 3, 2, 3, bytes);
    auto show = io::load_show(write_show(R"({ "name": "A", "gobo": "my gobos/grey.png" })"), gobo_dir);
    ASSERT_TRUE(show) << show.error().message;
    ASSERT_EQ(show->gobos.size(), 1u);
    const Gobo& gobo = show->gobos[0];
    EXPECT_EQ(gobo.name, "my gobos/grey.png");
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
    auto show = io::load_show(write_show(R"({ "name": "A", "gobo": "g.png" })"), gobo_dir);
    ASSERT_TRUE(show) << show.error().message;
    const Image& image = show->gobos.at(0).image;
    ASSERT_EQ(image.channels, 3);
    ASSERT_EQ(image.width, 2);
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(image.at(0, 0, c), 0.2158f, 2e-4f);
        EXPECT_NEAR(image.at(1, 0, c), 1.0f, 1e-6f);
    }
}

TEST_F(IoTest, UnreadableCustomGoboFails) {
    write_text(dir() / "broken.png", "this is not a PNG");
    auto show = io::load_show(write_show(R"({ "name": "A", "gobo": "broken.png" })"), gobo_dir);
    ASSERT_FALSE(show);
    const std::string prefix = (dir() / "broken.png").string() + ": cannot read gobo image: ";
    EXPECT_EQ(show.error().message.substr(0, prefix.size()), prefix) << show.error().message;
}

// ---------------------------------------------------------------------------------------------
// save_image

Image gradient(int width, int height, int channels, float scale = 1.0f) {
    Image image(width, height, channels);
    for (std::size_t i = 0; i < image.pixels.size(); ++i)
        image.pixels[i] = scale * float((i * 37) % 101) / 100.0f;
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
        lit += show->fixture_states[i].dimmer > 0.0f;
    }
    EXPECT_EQ(universes, (std::set<int>{1, 2}));
    EXPECT_EQ(types.size(), rig.types.size()) << "every type is used";
    EXPECT_GE(prisms, 1);
    EXPECT_EQ(lit, int(rig.fixtures.size())) << "a dark head in the demo";
    EXPECT_TRUE(validate_patch(rig));

    // Every gobo any wheel can show is loaded, once.
    std::set<std::string> names;
    for (const Gobo& g : show->gobos) EXPECT_TRUE(names.insert(g.name).second) << g.name;
    EXPECT_TRUE(names.count("open"));
    for (const FixtureType& type : rig.types)
        for (const Wheel& wheel : type.gobo_wheels)
            for (const WheelSlot& slot : wheel.slots)
                EXPECT_TRUE(slot.gobo.empty() || names.count(slot.gobo)) << slot.gobo;

    // The renderer's spots: the plain ones, then one per head under its name, names unique.
    const std::vector<Spot> spots = frame_spots(*show, 0.0, 1.0 / 30.0);
    ASSERT_EQ(spots.size(), show->spots.size() + rig.fixtures.size());
    std::set<std::string> spot_names;
    for (const Spot& s : spots) {
        EXPECT_TRUE(spot_names.insert(s.name).second) << s.name;
        ASSERT_LT(s.gobo_index, show->gobos.size());
        EXPECT_EQ(show->gobos[s.gobo_index].name, s.gobo) << s.name;
        EXPECT_LT(s.optics.gobo2.value_or(0), show->gobos.size()) << s.name;
        EXPECT_GT(s.intensity * s.candela, 0.0f) << s.name;
    }
    for (std::size_t i = 0; i < rig.fixtures.size(); ++i)
        EXPECT_EQ(spots[show->spots.size() + i].name, rig.fixtures[i].name);
}

class RigTest : public IoTest {
protected:
    // A show on the minimal venue with `rig` (a JSON object) and `spots` (a JSON array body).
    fs::path write_rig_show(const std::string& rig, const std::string& spots = "") {
        write_text(dir() / "venue.json", minimal_venue);
        const fs::path show = dir() / "show.json";
        write_text(show, "{\n  \"venue\": \"venue.json\",\n  \"spots\": [" + spots + "],\n  \"rig\": " + rig + "\n}\n");
        return show;
    }

    // A rig of the built-in types as "spot", "beam" and "small" and the given fixtures.
    fs::path write_fixtures(const std::string& fixtures, const std::string& spots = "") {
        return write_rig_show(R"({"fixture_types": {"spot": "profile_1200", "beam": "beam_190", "small": "spot_60"},
                                  "fixtures": [)" + fixtures + "]}",
                              spots);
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

    // As spots: the plain ones first (none here), the gobos by name.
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

TEST_F(RigTest, WheelGobosAreLoadedOnceBesideTheSpots) {
    auto show = load(write_rig_show(R"({"fixture_types": {"small": "spot_60"}, "fixtures": []})",
                                    R"({"name": "A", "gobo": "star"}, {"name": "B", "gobo": "star"})"));
    ASSERT_TRUE(show) << show.error().message;
    std::vector<std::string> names;
    for (const Gobo& g : show->gobos) names.push_back(g.name);
    // The spots' gobo first (their indices stay), then open and the wheel's images in wheel order.
    EXPECT_EQ(names, (std::vector<std::string>{"star", "open", "dots", "breakup", "window", "lines", "color",
                                               "arrow", "letter_f"}));
    EXPECT_EQ(show->spots[0].gobo_index, 0u);
    EXPECT_EQ(show->spots[1].gobo_index, 0u);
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
              show_file() + ": rig.fixtures[0].type: unknown fixture type \"wash\" "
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
    EXPECT_EQ(load_error(write_fixtures(R"({"number": 1, "name": "S", "type": "spot", "address": 1, "position": [1, 2]})")),
              show_file() + ": rig.fixtures[0].position: expected [x, y, z], got [1,2]");
}

TEST_F(RigTest, FixtureNamedLikeASpot) {
    EXPECT_EQ(load_error(write_fixtures(R"({"number": 1, "name": "FOH", "type": "spot", "address": 1})",
                                        R"({"name": "FOH"})")),
              show_file() + ": rig.fixtures[0].name: name \"FOH\" is already used by spots[0]");
}

TEST_F(RigTest, DuplicateFixtureName) {
    EXPECT_EQ(load_error(write_fixtures(R"({"number": 1, "name": "S", "type": "spot", "address": 1},
                                           {"number": 2, "name": "S", "type": "spot", "address": 100})")),
              show_file() + ": rig.fixtures[1].name: name \"S\" is already used by rig.fixtures[0]");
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
    EXPECT_EQ(load_error(write_fixtures(R"({"number": 101, "name": "S1", "type": "spot", "mode": "Full", "address": 1})")),
              show_file() + ": rig.fixtures: fixture 101 \"S1\": unknown mode \"Full\" for type "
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
    EXPECT_EQ(look_error(R"({"pan": 300})"), show_file() + ": rig.fixtures[0].look.pan: 300 is out of range [-270, 270]");
}

TEST_F(RigTest, TiltOutsideTheTypesRange) {
    EXPECT_EQ(look_error(R"({"tilt": -126})", "beam"),
              show_file() + ": rig.fixtures[0].look.tilt: -126 is out of range [-125, 125]");
}

TEST_F(RigTest, PanOfTheWrongType) {
    EXPECT_EQ(look_error(R"({"pan": "left"})"), show_file() + ": rig.fixtures[0].look.pan: expected a number, got \"left\"");
}

TEST_F(RigTest, AimWithPan) {
    EXPECT_EQ(look_error(R"({"aim": [0, 0, 0], "pan": 10})"),
              show_file() + ": rig.fixtures[0].look.aim: give either \"aim\" or \"pan\" and \"tilt\", not both");
}

TEST_F(RigTest, AimNotAPoint) {
    EXPECT_EQ(look_error(R"({"aim": [1, 2]})"), show_file() + ": rig.fixtures[0].look.aim: expected [x, y, z], got [1,2]");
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
    EXPECT_EQ(look_error(R"({"dimmer": 1.5})"), show_file() + ": rig.fixtures[0].look.dimmer: 1.5 is out of range [0, 1]");
}

TEST_F(RigTest, IrisBelowZero) {
    EXPECT_EQ(look_error(R"({"iris": -0.1})"), show_file() + ": rig.fixtures[0].look.iris: -0.1 is out of range [0, 1]");
}

TEST_F(RigTest, FocusAboveOne) {
    EXPECT_EQ(look_error(R"({"focus": 2})"), show_file() + ": rig.fixtures[0].look.focus: 2 is out of range [0, 1]");
}

TEST_F(RigTest, FrostAboveOne) {
    EXPECT_EQ(look_error(R"({"frost": 1.01})"), show_file() + ": rig.fixtures[0].look.frost: 1.01 is out of range [0, 1]");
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
              show_file() + ": rig.fixtures[0].look.color: unknown slot \"Teal\" of the colour wheel (\"Open\", "
                            "\"Red\", \"Orange\", \"Yellow\", \"Green\", \"Cyan\", \"Blue\", \"Magenta\", \"Pink\")");
}

TEST_F(RigTest, ColourWheelSlotPastTheWheel) {
    EXPECT_EQ(look_error(R"({"color": 9})", "small"),
              show_file() + ": rig.fixtures[0].look.color: 9 is out of range [0, 8] of the colour wheel");
}

TEST_F(RigTest, UnknownGoboSlot) {
    EXPECT_EQ(look_error(R"({"gobo1": "Stars"})", "small"),
              show_file() + ": rig.fixtures[0].look.gobo1: unknown slot \"Stars\" of the first gobo wheel (\"Open\", "
                            "\"Star\", \"Dots\", \"Breakup\", \"Window\", \"Lines\", \"Stained glass\", \"Arrow\", "
                            "\"Letter F\")");
}

TEST_F(RigTest, GoboSlotPastTheWheel) {
    EXPECT_EQ(look_error(R"({"gobo1": 9})", "small"), show_file() + ": rig.fixtures[0].look.gobo1: 9 is out of range [0, 8] of the first gobo wheel");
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
              show_file() + ": rig.fixtures[0].look.prism: unknown slot \"5-facet\" of the prism wheel (\"Open\", "
                            "\"3-facet circular\", \"4-facet linear\")");
}

TEST_F(RigTest, ErrorNamesTheFixturesIndex) {
    EXPECT_EQ(load_error(write_fixtures(R"({"number": 1, "name": "A", "type": "small", "address": 1},
                                           {"number": 2, "name": "B", "type": "small", "address": 9, "look": {"dimmer": 3}})")),
              show_file() + ": rig.fixtures[1].look.dimmer: 3 is out of range [0, 1]");
}

TEST_F(RigTest, UnknownTopLevelFieldStillListsRig) {
    write_text(dir() / "venue.json", minimal_venue);
    write_text(dir() / "show.json", R"({ "venue": "venue.json", "spots": [], "rigs": {} })");
    EXPECT_EQ(load_error(dir() / "show.json"), show_file() + ": unknown field \"rigs\"");
}


}  // namespace
