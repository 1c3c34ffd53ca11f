// previs::io's QLC+ reader: the real Clay Paky Sharpy from QLC+'s library (tests/data/exchange)
// to literal values, the mapping of presets, groups and capabilities on small definitions, the
// losses it reports, the exact messages of files it cannot use, and the Open Fixture Library's
// answer.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "previs/core/photometry.hpp"
#include "previs/core/dmx.hpp"
#include "previs/core/fixture_spot.hpp"
#include "previs/core/manual_focus.hpp"
#include "previs/io/fixture_type_file.hpp"
#include "previs/io/gobo_file.hpp"
#include "previs/io/qxf_file.hpp"
#include "previs/io/show_file.hpp"
#include "qlcplus_dir.hpp"
#include "temp_dir_test.hpp"
#include "test_files.hpp"

namespace fs = std::filesystem;
using namespace previs;
using previs::test::QlcplusDir;
using previs::test::write_text;

namespace {

const fs::path exchange_dir = fs::path(PREVIS_SOURCE_DIR) / "tests/data/exchange";
const fs::path sharpy_dir = exchange_dir / "qlcplus-sharpy";

class Qxf : public test::TempDirTest {
protected:
    Qxf() : TempDirTest("previs-qxf-") {}

    void SetUp() override {
        TempDirTest::SetUp();
        no_library_.emplace(dir() / "no-qlcplus");
    }
    void TearDown() override {
        no_library_.reset();
        TempDirTest::TearDown();
    }

    // A definition of `body` (channels, modes, physical data) in a file of its own.
    fs::path write_qxf(const std::string& body, const std::string& name = "t.qxf") {
        const fs::path file = dir() / name;
        write_text(file, R"(<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE FixtureDefinition>
<FixtureDefinition xmlns="http://www.qlcplus.org/FixtureDefinition">
 <Creator><Name>Q Light Controller Plus</Name><Version>4.12.6</Version><Author>test</Author></Creator>
 <Manufacturer>Test</Manufacturer>
 <Model>Model</Model>
 <Type>Moving Head</Type>
)" + body + "\n</FixtureDefinition>\n");
        return file;
    }

    FixtureType load(const fs::path& file) {
        auto type = io::load_fixture_type(file);
        if (!type) {
            ADD_FAILURE() << type.error().message;
            return {};
        }
        return std::move(*type);
    }

    std::string error(const fs::path& file) {
        auto type = io::load_fixture_type(file);
        if (type) {
            ADD_FAILURE() << file << " loaded, expected an error";
            return {};
        }
        return type.error().message;
    }

    std::optional<QlcplusDir> no_library_;
};

const DmxChannel* channel(const DmxMode& mode, Attribute a) {
    for (const DmxChannel& c : mode.channels)
        if (c.attribute == a) return &c;
    return nullptr;
}

std::vector<std::uint8_t> footprint_with(const DmxMode& mode, std::vector<std::pair<int, std::uint8_t>> slots) {
    std::vector<std::uint8_t> footprint(std::size_t(mode.footprint), 0);
    for (const auto& [offset, value] : slots) footprint[std::size_t(offset)] = value;
    return footprint;
}

// ---------------------------------------------------------------------------------------------
// The Sharpy

TEST_F(Qxf, SharpyLoadsToItsDataSheet) {
    if (!fs::exists(sharpy_dir)) GTEST_SKIP() << "no " << sharpy_dir;
    const FixtureType type = load(sharpy_dir / "Clay-Paky-Sharpy.qxf");
    EXPECT_EQ(type.manufacturer, "Clay Paky");
    EXPECT_EQ(type.name, "Sharpy");
    ASSERT_EQ(type.modes.size(), 2u);
    EXPECT_EQ(type.modes[0].name, "Standard");
    EXPECT_EQ(type.modes[0].footprint, 16);
    EXPECT_EQ(type.modes[1].name, "Vector");
    EXPECT_EQ(type.modes[1].footprint, 20);
    EXPECT_EQ(type.pan_range_deg, 540.0f);
    EXPECT_EQ(type.tilt_range_deg, 250.0f);
    // Lens 0 to 3.8 degrees: a fixed 3.8 degree beam.
    EXPECT_EQ(type.zoom_min_deg, 3.8f);
    EXPECT_EQ(type.zoom_max_deg, 3.8f);
    EXPECT_EQ(type.luminous_flux_lm, 7950.0f);
    EXPECT_EQ(type.body_size, glm::vec3(0.405f, 0.33f, 0.45f));

    const DmxMode& standard = type.modes[0];
    const DmxChannel* pan = channel(standard, Attribute::Pan);
    ASSERT_NE(pan, nullptr);
    EXPECT_EQ(pan->coarse, 9);
    EXPECT_EQ(pan->fine, 10);
    EXPECT_EQ(pan->default_value, 32768u);
    // Pan 192/0 of 0..65535 over -270..270 degrees.
    const FixtureState state = decode(type, standard, footprint_with(standard, {{9, 192}, {2, 255}, {1, 104}}));
    EXPECT_NEAR(state.pan_deg, 135.0f, 0.01f);
    EXPECT_EQ(state.dimmer, 1.0f);
    EXPECT_EQ(state.shutter, ShutterMode::open);
}

TEST_F(Qxf, SharpyWheelsHoldItsColoursGobosAndPrism) {
    if (!fs::exists(sharpy_dir)) GTEST_SKIP() << "no " << sharpy_dir;
    const FixtureType type = load(sharpy_dir / "Clay-Paky-Sharpy.qxf");
    // White is the open hole; 14 colours; the 15 half colours are losses.
    ASSERT_TRUE(type.color_wheel);
    ASSERT_EQ(type.color_wheel->slots.size(), 15u);
    EXPECT_EQ(type.color_wheel->slots[1].name, "Red");
    // #c41c1a decoded from sRGB.
    EXPECT_NEAR(type.color_wheel->slots[1].color.x, 0.552f, 0.001f);
    EXPECT_NEAR(type.color_wheel->slots[1].color.y, 0.011f, 0.001f);
    EXPECT_NEAR(type.color_wheel->slots[1].color.z, 0.010f, 0.001f);

    ASSERT_EQ(type.gobo_wheels.size(), 1u);
    const Wheel& gobos = type.gobo_wheels[0];
    EXPECT_EQ(gobos.name, "Static Gobo Change");
    ASSERT_EQ(gobos.slots.size(), 18u);  // open and 17 gobos
    const fs::path first = fs::absolute(sharpy_dir / "gobos/ClayPaky/gobo00006.svg").lexically_normal();
    EXPECT_EQ(gobos.slots[1].name, "Gobo 1");
    EXPECT_EQ(gobos.slots[1].gobo, first.string());
    const auto image = io::load_gobo_image(gobos.slots[1].gobo);
    ASSERT_TRUE(image) << image.error().message;
    EXPECT_EQ(image->width, io::kSvgGoboSize);

    const DmxMode& standard = type.modes[0];
    const DmxChannel* gobo = channel(standard, Attribute::Gobo1);
    ASSERT_NE(gobo, nullptr);
    EXPECT_EQ(gobo->coarse, 3);
    EXPECT_EQ(gobo->ranges[1], (DmxRange{4, 7, RangeKind::slot, 0.0f, 1.0f, 1}));
    // "Rotation (Fast 60rpm to slow 5rpm)": the rpm from its words.
    EXPECT_EQ(gobo->ranges[18], (DmxRange{72, 113, RangeKind::spin, 60.0f, 5.0f, 0}));
    EXPECT_EQ(gobo->ranges[19], (DmxRange{114, 117, RangeKind::spin, 0.0f, 0.0f, 0}));
    // Gobo 2 shaking, at rates previs assumes.
    EXPECT_EQ(gobo->ranges[21], (DmxRange{160, 166, RangeKind::shake, 1.0f, 10.0f, 2}));

    const DmxChannel* shutter = channel(standard, Attribute::Shutter1);
    ASSERT_NE(shutter, nullptr);
    EXPECT_EQ(shutter->ranges[0], (DmxRange{0, 3, RangeKind::closed, 0.0f, 1.0f, 0}));
    EXPECT_EQ(shutter->ranges[1], (DmxRange{4, 103, RangeKind::strobe, 1.0f, 12.0f, 0}));
    EXPECT_EQ(shutter->ranges[2], (DmxRange{104, 107, RangeKind::open, 0.0f, 1.0f, 0}));
    ASSERT_TRUE(type.prism_wheel);
    ASSERT_EQ(type.prism_wheel->slots.size(), 2u);
    EXPECT_EQ(type.prism_wheel->slots[1].facets, 3);
    const DmxChannel* prism_turn = channel(standard, Attribute::Prism1PosRotate);
    ASSERT_NE(prism_turn, nullptr);
    EXPECT_EQ(prism_turn->ranges[1], (DmxRange{21, 41, RangeKind::linear, 90.0f, 90.0f, 0}));
}

// Its shutter rests closed at DMX 0 in the file; previs homes it open, so a look's dimmer lights it.
TEST_F(Qxf, SharpyHomesWithTheShutterOpen) {
    if (!fs::exists(sharpy_dir)) GTEST_SKIP() << "no " << sharpy_dir;
    const FixtureType type = load(sharpy_dir / "Clay-Paky-Sharpy.qxf");
    const DmxChannel* shutter = channel(type.modes[0], Attribute::Shutter1);
    ASSERT_NE(shutter, nullptr);
    EXPECT_EQ(shutter->default_value, 104u);
    const FixtureState home = home_state(type, type.modes[0]);
    EXPECT_EQ(home.shutter, ShutterMode::open);
    EXPECT_NEAR(home.pan_deg, 0.0f, 0.01f);  // 32768 of 0..65535
}

TEST_F(Qxf, SharpyReportsWhatItCannotHold) {
    if (!fs::exists(sharpy_dir)) GTEST_SKIP() << "no " << sharpy_dir;
    const FixtureType type = load(sharpy_dir / "Clay-Paky-Sharpy.qxf");
    ASSERT_EQ(type.import_losses.size(), 6u);
    EXPECT_EQ(type.import_losses[0], "1 lamp colour temperature not modelled (white light): 8000 K");
    EXPECT_EQ(type.import_losses[5],
              "8 channels not modelled: Effects Movement, Function, Reset, Lamp Control, Pan - Tilt Time, "
              "Colour Time, Beam Time, Gobo Time");
    EXPECT_EQ(type.import_losses[4],
              "1 prism without a facet count, 3 assumed: Prism Insertion: Prism inserted (0%-100%: 0.36 sec)");
}

// QLC+ names gobos relative to its own gobo folder: without a gobos/ beside the file they come
// from qlcplus_dir()/gobos, and an image in neither is a loss.
TEST_F(Qxf, GobosComeFromTheQlcplusFolder) {
    if (!fs::exists(sharpy_dir)) GTEST_SKIP() << "no " << sharpy_dir;
    const fs::path library = dir() / "qlcplus";
    fs::create_directories(library / "gobos");
    fs::copy(sharpy_dir / "gobos", library / "gobos", fs::copy_options::recursive);
    fs::remove(library / "gobos/ClayPaky/gobo00012.svg");
    fs::copy_file(sharpy_dir / "Clay-Paky-Sharpy.qxf", dir() / "Sharpy.qxf");
    const QlcplusDir qlcplus(library);
    const FixtureType type = load(dir() / "Sharpy.qxf");
    ASSERT_EQ(type.gobo_wheels.size(), 1u);
    EXPECT_EQ(type.gobo_wheels[0].slots[1].gobo, (library / "gobos/ClayPaky/gobo00006.svg").string());
    EXPECT_EQ(type.gobo_wheels[0].slots.size(), 17u);
    EXPECT_NE(std::find(type.import_losses.begin(), type.import_losses.end(),
                        "1 gobo image not found, left out: ClayPaky/gobo00012.svg"),
              type.import_losses.end());
}

// ---------------------------------------------------------------------------------------------
// The mapping

TEST_F(Qxf, AnLedParMixesRgbWithAStrobeChannel) {
    const FixtureType type = load(write_qxf(R"(
 <Channel Name="Dimmer" Preset="IntensityMasterDimmer"/>
 <Channel Name="Red" Preset="IntensityRed"/>
 <Channel Name="Green" Preset="IntensityGreen"/>
 <Channel Name="Blue" Preset="IntensityBlue"/>
 <Channel Name="Amber" Preset="IntensityAmber"/>
 <Channel Name="Strobe" Preset="ShutterStrobeSlowFast"/>
 <Mode Name="6 channel">
  <Channel Number="0">Dimmer</Channel><Channel Number="1">Red</Channel><Channel Number="2">Green</Channel>
  <Channel Number="3">Blue</Channel><Channel Number="4">Amber</Channel><Channel Number="5">Strobe</Channel>
 </Mode>
 <Physical><Bulb Type="LED" Lumens="0" ColourTemperature="0"/><Dimensions Weight="2" Width="200" Height="250" Depth="120"/>
  <Lens Name="Other" DegreesMin="0" DegreesMax="0"/><Focus Type="Fixed" PanMax="0" TiltMax="0"/></Physical>)"));
    EXPECT_TRUE(type.rgb);
    EXPECT_FALSE(type.cmy);
    ASSERT_EQ(type.modes.size(), 1u);
    const DmxMode& mode = type.modes[0];
    EXPECT_EQ(mode.footprint, 6);
    std::vector<Attribute> attributes;
    for (const DmxChannel& c : mode.channels) attributes.push_back(c.attribute);
    EXPECT_EQ(attributes, (std::vector<Attribute>{Attribute::Dimmer, Attribute::ColorAdd_R, Attribute::ColorAdd_G,
                                                  Attribute::ColorAdd_B, Attribute::Shutter1}));
    EXPECT_EQ(mode.channels[4].ranges, (std::vector<DmxRange>{{0, 9, RangeKind::open, 0.0f, 1.0f, 0},
                                                              {10, 255, RangeKind::strobe, 1.0f, 20.0f, 0}}));
    // Fixed, PanMax 0, no Pan or Tilt channel: a PAR focused by hand in a yoke of the built-in
    // par's travel.
    EXPECT_EQ(type.pan_range_deg, 360.0f);
    EXPECT_EQ(type.tilt_range_deg, 270.0f);
    EXPECT_EQ(type.zoom_min_deg, 25.0f);
    EXPECT_EQ(type.zoom_max_deg, 25.0f);
    // QLC+'s lens degrees are beam angles, in a sharp lens's field; a Color Changer's is a wash's.
    EXPECT_EQ(type.field_to_beam_narrow, kDefaultFieldToBeam);
    EXPECT_EQ(type.field_to_beam_wide, kDefaultFieldToBeam);
    std::string wash = test::read_text(dir() / "t.qxf");
    wash.replace(wash.find("<Type>Moving Head</Type>"), 24, "<Type>Color Changer</Type>");
    write_text(dir() / "wash.qxf", wash);
    EXPECT_EQ(load(dir() / "wash.qxf").field_to_beam_wide, kWashFieldToBeam);
    EXPECT_EQ(type.import_losses,
              (std::vector<std::string>{
                  "2 physical values not in the file, assumed: luminous flux 20000 lm, beam angle 25 degrees",
                  "1 rate not in the file, previs's assumed (strobe 1-20 Hz, shake 1-10 Hz, rotation 1-60 rpm): "
                  "Strobe",
                  "1 channel not modelled: Amber"}));
}

// A fixed light's pan and tilt are a focus by hand within its yoke's travel: the file's where it
// gives one, else the built-in par's; a show's look sets it (once refused: "look.tilt: -30 is out
// of range [-0, 0]"), within that travel.
TEST_F(Qxf, AFixedLightIsFocusedByHandInItsYoke) {
    const std::string par = R"(
 <Channel Name="Dimmer" Preset="IntensityMasterDimmer"/>
 <Mode Name="1 channel"><Channel Number="0">Dimmer</Channel></Mode>
 <Physical><Bulb Type="PAR64" Lumens="12000" ColourTemperature="3200"/><Dimensions Weight="2" Width="270" Height="450" Depth="270"/>
  <Lens Name="PAR" DegreesMin="20" DegreesMax="20"/><Focus Type="Fixed" PanMax="PAN" TiltMax="TILT"/></Physical>)";
    const auto with_travel = [&](const std::string& pan, const std::string& tilt) {
        std::string body = par;
        body.replace(body.find("PAN"), 3, pan);
        body.replace(body.find("TILT"), 4, tilt);
        return body;
    };
    const fs::path file = write_qxf(with_travel("0", "0"), "par.qxf");
    const FixtureType type = load(file);
    EXPECT_EQ(type.pan_range_deg, 360.0f);
    EXPECT_EQ(type.tilt_range_deg, 270.0f);
    EXPECT_TRUE(focused_by_hand(type, type.modes[0]));
    const FixtureType given = load(write_qxf(with_travel("180", "90"), "given.qxf"));
    EXPECT_EQ(given.pan_range_deg, 180.0f);
    EXPECT_EQ(given.tilt_range_deg, 90.0f);

    write_text(dir() / "venue.json", R"({"objects": [{"name": "deck", "type": "box", "size": [4, 4, 1]}],
  "cameras": [{"name": "foh", "position": [0, -10, 3], "target": [0, 0, 1]}]})");
    const auto show_with_tilt = [&](const std::string& tilt) {
        write_text(dir() / "show.json", R"({"venue": "venue.json", "rig": {"fixture_types": {"par": "par.qxf"},
  "fixtures": [{"number": 1, "name": "PAR", "type": "par", "address": 1, "look": {"pan": 90, "tilt": )" +
                                            tilt + R"(, "dimmer": 1}}]}})");
        return io::load_show(dir() / "show.json");
    };
    const auto focused = show_with_tilt("-30");
    ASSERT_TRUE(focused) << focused.error().message;
    EXPECT_EQ(focused->fixture_states[0].pan_deg, 90.0f);
    EXPECT_EQ(focused->fixture_states[0].tilt_deg, -30.0f);
    const auto beyond = show_with_tilt("-150");
    ASSERT_FALSE(beyond);
    EXPECT_EQ(beyond.error().message,
              (dir() / "show.json").string() + ": rig.fixtures[0].look.tilt: -150 is out of range [-135, 135]");
}

// Cyan, magenta and yellow without emitters are CMY flags; a fine channel (by preset or by its
// group's byte) makes the pair 16-bit, its ranges and default scaled.
TEST_F(Qxf, CmyAndSixteenBitPairs) {
    const FixtureType type = load(write_qxf(R"(
 <Channel Name="Cyan" Preset="IntensityCyan"/>
 <Channel Name="Magenta"><Group Byte="0">Colour</Group></Channel>
 <Channel Name="Dimmer" Default="255"><Group Byte="0">Intensity</Group>
  <Capability Min="0" Max="250">Dimmer 0-100%</Capability><Capability Min="251" Max="255" Preset="StrobeRandom">Random</Capability>
 </Channel>
 <Channel Name="Dimmer fine"><Group Byte="1">Intensity</Group></Channel>
 <Channel Name="Zoom" Preset="BeamZoomBigSmall"/>
 <Mode Name="Mode 1">
  <Channel Number="0">Dimmer fine</Channel><Channel Number="1">Cyan</Channel><Channel Number="2">Magenta</Channel>
  <Channel Number="3">Dimmer</Channel><Channel Number="4">Zoom</Channel>
 </Mode>
 <Physical><Bulb Type="LED" Lumens="12000" ColourTemperature="0"/><Dimensions Weight="2" Width="0" Height="0" Depth="0"/>
  <Lens Name="Other" DegreesMin="10" DegreesMax="40"/><Focus Type="Head" PanMax="540" TiltMax="270"/></Physical>)"));
    EXPECT_TRUE(type.cmy);
    EXPECT_FALSE(type.rgb);
    const DmxMode& mode = type.modes[0];
    const DmxChannel* dimmer = channel(mode, Attribute::Dimmer);
    ASSERT_NE(dimmer, nullptr);
    EXPECT_EQ(dimmer->coarse, 3);
    EXPECT_EQ(dimmer->fine, 0);
    EXPECT_EQ(dimmer->default_value, 255u * 256u);
    EXPECT_EQ(dimmer->ranges, (std::vector<DmxRange>{{0, 250 * 256 + 255, RangeKind::linear, 0.0f, 1.0f, 0}}));
    ASSERT_NE(channel(mode, Attribute::ColorSub_C), nullptr);
    ASSERT_NE(channel(mode, Attribute::ColorSub_M), nullptr);
    const DmxChannel* zoom = channel(mode, Attribute::Zoom);
    ASSERT_NE(zoom, nullptr);
    EXPECT_EQ(zoom->ranges, (std::vector<DmxRange>{{0, 255, RangeKind::linear, 40.0f, 10.0f, 0}}));
    EXPECT_EQ(type.body_size, glm::vec3(0.4f, 0.3f, 0.6f));  // QLC+'s 0 mm: unknown
    EXPECT_EQ(type.import_losses, std::vector<std::string>{"1 capability not modelled: Dimmer: Random"});
}

// Every head of a bar is a cell, spread along the fixture's width, driven by its own channels;
// a channel outside the heads (the master dimmer) drives the whole bar.
TEST_F(Qxf, EachHeadIsACellAlongTheWidth) {
    const FixtureType type = load(write_qxf(R"(
 <Channel Name="Dimmer" Preset="IntensityMasterDimmer"/>
 <Channel Name="Red 1" Preset="IntensityRed"/><Channel Name="Red 2" Preset="IntensityRed"/>
 <Channel Name="Red 3" Preset="IntensityRed"/><Channel Name="Green 3" Preset="IntensityGreen"/>
 <Mode Name="3 heads">
  <Channel Number="0">Dimmer</Channel><Channel Number="1">Red 1</Channel><Channel Number="2">Red 2</Channel>
  <Channel Number="3">Red 3</Channel><Channel Number="4">Green 3</Channel>
  <Head><Channel>1</Channel></Head><Head><Channel>2</Channel></Head><Head><Channel>3</Channel><Channel>4</Channel></Head>
 </Mode>
 <Physical><Bulb Type="LED" Lumens="3000" ColourTemperature="0"/><Dimensions Weight="5" Width="900" Height="100" Depth="150"/>
  <Lens Name="Other" DegreesMin="20" DegreesMax="20"/><Focus Type="Fixed" PanMax="0" TiltMax="0"/></Physical>)"));
    ASSERT_EQ(type.cells.size(), 3u);
    EXPECT_EQ(type.cells[0].name, "Head 1");
    for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(type.cells[std::size_t(k)].position.x, -0.3f + 0.3f * float(k), 1e-6f) << k;
        EXPECT_EQ(type.cells[std::size_t(k)].position.y, 0.0f);
        EXPECT_EQ(type.cells[std::size_t(k)].position.z, 0.0f);
    }
    EXPECT_FLOAT_EQ(type.cells[2].flux_share, 1.0f / 3.0f);
    const DmxMode& mode = type.modes[0];
    ASSERT_EQ(mode.channels.size(), 5u);
    EXPECT_EQ(mode.channels[0].cell, std::nullopt);
    EXPECT_EQ(mode.channels[1].cell, 0);
    EXPECT_EQ(mode.channels[2].cell, 1);
    EXPECT_EQ(mode.channels[3].cell, 2);
    EXPECT_EQ(mode.channels[4].cell, 2);
    const FixtureState state = decode(type, mode, footprint_with(mode, {{0, 255}, {1, 255}, {3, 255}, {4, 255}}));
    EXPECT_EQ(state.dimmer, 1.0f);
    ASSERT_EQ(state.cells.size(), 3u);
    EXPECT_EQ(state.cells[0].color, glm::vec3(1.0f, 0.0f, 0.0f));
    EXPECT_EQ(state.cells[1].color, glm::vec3(0.0f, 0.0f, 0.0f));
    EXPECT_EQ(state.cells[2].color, glm::vec3(1.0f, 1.0f, 0.0f));
    EXPECT_EQ(type.import_losses, std::vector<std::string>{});
}

// A hazer throws no light; its output and fan, which QLC+ has no presets for, are found by name.
TEST_F(Qxf, AHazersOutputAndFan) {
    const fs::path file = dir() / "hazer.qxf";
    write_text(file, R"(<FixtureDefinition><Manufacturer>Test</Manufacturer><Model>Hazer</Model><Type>Hazer</Type>
 <Channel Name="Haze Duration"><Group Byte="0">Speed</Group></Channel>
 <Channel Name="Fan Speed"><Group Byte="0">Speed</Group><Capability Min="0" Max="255">Fan 0-100%</Capability></Channel>
 <Channel Name="Haze Density"><Group Byte="0">Intensity</Group></Channel>
 <Mode Name="3 channel"><Channel Number="0">Haze Density</Channel><Channel Number="1">Fan Speed</Channel>
  <Channel Number="2">Haze Duration</Channel></Mode>
 <Physical><Bulb Type="" Lumens="0" ColourTemperature="0"/><Dimensions Weight="5" Width="300" Height="250" Depth="500"/>
  <Lens Name="Other" DegreesMin="0" DegreesMax="0"/><Focus Type="Fixed" PanMax="0" TiltMax="0"/></Physical>
</FixtureDefinition>)");
    const FixtureType type = load(file);
    EXPECT_EQ(type.luminous_flux_lm, 0.0f);
    EXPECT_EQ(type.haze_percent, 40.0f);
    EXPECT_EQ(type.pan_range_deg, 0.0f);  // no yoke to focus
    EXPECT_EQ(type.tilt_range_deg, 0.0f);
    const DmxMode& mode = type.modes[0];
    ASSERT_EQ(mode.channels.size(), 2u);
    EXPECT_EQ(mode.channels[0].attribute, Attribute::Haze1);
    EXPECT_EQ(mode.channels[1].attribute, Attribute::Fan1);
    const FixtureState state = decode(type, mode, footprint_with(mode, {{0, 255}, {1, 51}}));
    EXPECT_EQ(state.haze_output, 1.0f);
    EXPECT_EQ(state.fan, 0.2f);
    EXPECT_EQ(type.import_losses,
              (std::vector<std::string>{"1 haze at full output not in the file, assumed: 40 %",
                                        "1 physical value not in the file, assumed: beam angle 25 degrees",
                                        "1 channel not modelled: Haze Duration"}));
}

// ---------------------------------------------------------------------------------------------
// Files it cannot use: one line naming the file and the element.

TEST_F(Qxf, NotXml) {
    const fs::path file = dir() / "broken.qxf";
    write_text(file, "not xml <");
    EXPECT_EQ(error(file), file.string() + ": not XML: Could not determine tag type at byte 8");
}

TEST_F(Qxf, NotAFixtureDefinition) {
    const fs::path file = dir() / "workspace.qxf";
    write_text(file, "<Workspace><Engine/></Workspace>");
    EXPECT_EQ(error(file), file.string() + ": Workspace: not a QLC+ fixture definition (expected <FixtureDefinition>)");
}

TEST_F(Qxf, NoModes) {
    const fs::path file = write_qxf(R"(<Channel Name="Dimmer" Preset="IntensityDimmer"/>)");
    EXPECT_EQ(error(file), file.string() + ": FixtureDefinition: no <Mode>");
}

TEST_F(Qxf, NoChannels) {
    const fs::path file = write_qxf(R"(<Mode Name="1"/>)");
    EXPECT_EQ(error(file), file.string() + ": FixtureDefinition: no <Channel>");
}

// A mode listing no channel takes no slot: left out with a loss line, the others load (as a
// GDTF's); the file is refused only when every mode is so, naming them.
TEST_F(Qxf, AModeWithNoChannelIsLeftOut) {
    const fs::path file = write_qxf(R"(
 <Channel Name="Dimmer" Preset="IntensityDimmer"/>
 <Mode Name="9 CH"/><Mode Name="1"><Channel Number="0">Dimmer</Channel></Mode>)");
    const FixtureType type = load(file);
    ASSERT_EQ(type.modes.size(), 1u);
    EXPECT_EQ(type.modes[0].name, "1");
    EXPECT_EQ(type.import_losses,
              (std::vector<std::string>{"1 physical data not in the file, previs's defaults used: <Physical>",
                                        "1 mode with no <Channel> (left out): 9 CH"}));

    const fs::path none = write_qxf(R"(
 <Channel Name="Dimmer" Preset="IntensityDimmer"/><Mode Name="9 CH"/><Mode Name="Other"></Mode>)",
                                    "none.qxf");
    EXPECT_EQ(error(none), none.string() + ": FixtureDefinition: no <Mode> lists a <Channel>: \"9 CH\", \"Other\"");
}

TEST_F(Qxf, ACapabilityRunningBackwards) {
    const fs::path file = write_qxf(R"(
 <Channel Name="Gobo"><Group Byte="0">Gobo</Group>
  <Capability Min="0" Max="9">Open</Capability><Capability Min="20" Max="10">Star</Capability></Channel>
 <Mode Name="1"><Channel Number="0">Gobo</Channel></Mode>)");
    EXPECT_EQ(error(file),
              file.string() + ": FixtureDefinition/Channel[Name=Gobo]/Capability[2]: Min 20 is above Max 10");
}

TEST_F(Qxf, ACapabilityPastEightBits) {
    const fs::path file = write_qxf(R"(
 <Channel Name="Gobo"><Group Byte="0">Gobo</Group><Capability Min="0" Max="300">Open</Capability></Channel>
 <Mode Name="1"><Channel Number="0">Gobo</Channel></Mode>)");
    EXPECT_EQ(error(file),
              file.string() + ": FixtureDefinition/Channel[Name=Gobo]/Capability: Max: 300 is out of range [0, 255]");
}

TEST_F(Qxf, OverlappingCapabilitiesNameBoth) {
    const fs::path file = write_qxf(R"(
 <Channel Name="Gobo"><Group Byte="0">Gobo</Group>
  <Capability Min="0" Max="9">Open</Capability><Capability Min="5" Max="20">Star</Capability></Channel>
 <Mode Name="1"><Channel Number="0">Gobo</Channel></Mode>)");
    EXPECT_EQ(error(file),
              file.string() +
                  ": FixtureDefinition/Channel[Name=Gobo]/Capability[2]: [5, 20] overlaps Capability[1] [0, 9]");
}

TEST_F(Qxf, AModeWithAGap) {
    const fs::path file = write_qxf(R"(
 <Channel Name="Dimmer" Preset="IntensityDimmer"/><Channel Name="Red" Preset="IntensityRed"/>
 <Mode Name="Gap"><Channel Number="0">Dimmer</Channel><Channel Number="2">Red</Channel></Mode>)");
    EXPECT_EQ(error(file),
              file.string() +
                  ": FixtureDefinition/Mode[Name=Gap]: no channel at Number 1 (the mode's channels run from 0 to 2)");
}

TEST_F(Qxf, ABadNumberInThePhysicalData) {
    const fs::path file = write_qxf(R"(
 <Channel Name="Dimmer" Preset="IntensityDimmer"/><Mode Name="1"><Channel Number="0">Dimmer</Channel></Mode>
 <Physical><Bulb Type="LED" Lumens="lots"/></Physical>)");
    EXPECT_EQ(error(file),
              file.string() + ": FixtureDefinition/Physical/Bulb: Lumens: expected a number, got \"lots\"");
}

// ---------------------------------------------------------------------------------------------
// QLC+'s whole library, where qlcplus-data is installed

// The first thing about a loaded type that decode() and the rest of previs would not expect
// (what the JSON reader refuses), or empty.
std::string malformed(const FixtureType& type) {
    const auto wheel_size = [&](Attribute a) -> std::size_t {
        switch (a) {
            case Attribute::Color1: return type.color_wheel ? type.color_wheel->slots.size() : 0;
            case Attribute::Gobo1: return type.gobo_wheels.size() > 0 ? type.gobo_wheels[0].slots.size() : 0;
            case Attribute::Gobo2: return type.gobo_wheels.size() > 1 ? type.gobo_wheels[1].slots.size() : 0;
            case Attribute::Prism1: return type.prism_wheel ? type.prism_wheel->slots.size() : 0;
            default: return 0;
        }
    };
    if (!(type.zoom_min_deg > 0.0f && type.zoom_min_deg <= type.zoom_max_deg && type.zoom_max_deg < 180.0f))
        return "zoom";
    if (!(type.pan_range_deg >= 0.0f && type.pan_range_deg <= 720.0f && type.tilt_range_deg >= 0.0f &&
          type.tilt_range_deg <= 360.0f))
        return "travel";
    if (!(type.luminous_flux_lm >= 0.0f && type.luminous_flux_lm <= 1e7f)) return "flux";
    for (int i = 0; i < 3; ++i)
        if (!(type.body_size[i] > 0.0f && type.body_size[i] <= 10.0f)) return "body";
    if (type.modes.empty()) return "no mode";
    for (const DmxMode& mode : type.modes) {
        std::vector<int> used(std::size_t(mode.footprint), 0);
        for (const DmxChannel& c : mode.channels) {
            const std::string where = mode.name + " " + std::string(attribute_name(c.attribute));
            if (c.ranges.empty() || c.coarse < 0 || c.coarse >= mode.footprint || c.default_value > c.max_value())
                return where;
            if (++used[std::size_t(c.coarse)] > 1 ||
                (c.fine && (*c.fine >= mode.footprint || ++used[std::size_t(*c.fine)] > 1)))
                return where + ": two channels on one slot";
            for (std::size_t i = 0; i < c.ranges.size(); ++i) {
                const DmxRange& r = c.ranges[i];
                if (r.dmx_from > r.dmx_to || r.dmx_to > c.max_value() ||
                    (i > 0 && r.dmx_from <= c.ranges[i - 1].dmx_to))
                    return where + ": ranges";
                if (r.kind == RangeKind::slot || r.kind == RangeKind::shake)
                    if (r.slot < 0 || std::size_t(r.slot) >= wheel_size(c.attribute)) return where + ": slot";
                const auto within = [&](float lo, float hi) {
                    return r.from >= lo && r.from <= hi && r.to >= lo && r.to <= hi;
                };
                bool ok = true;
                if (r.kind == RangeKind::spin) ok = within(-1000.0f, 1000.0f);
                else if (r.kind == RangeKind::shake || r.kind == RangeKind::strobe) ok = within(0.0f, 100.0f);
                else if (r.kind == RangeKind::linear) {
                    switch (c.attribute) {
                        case Attribute::Pan: ok = within(-type.pan_range_deg / 2, type.pan_range_deg / 2); break;
                        case Attribute::Tilt: ok = within(-type.tilt_range_deg / 2, type.tilt_range_deg / 2); break;
                        case Attribute::Zoom: ok = within(type.zoom_min_deg, type.zoom_max_deg); break;
                        case Attribute::Gobo1PosRotate:
                        case Attribute::Gobo2PosRotate:
                        case Attribute::Prism1PosRotate: ok = within(-720.0f, 720.0f); break;
                        default: ok = within(0.0f, 1.0f);
                    }
                }
                if (!ok) return where + ": physical";
            }
        }
    }
    return {};
}

TEST(QlcplusLibrary, EveryDefinitionLoadsWellFormedAndHomesLit) {
    const fs::path fixtures = io::qlcplus_dir() / "fixtures";
    if (!fs::exists(fixtures)) GTEST_SKIP() << "no " << fixtures << " (qlcplus-data)";
    int files = 0;
    for (const auto& entry : fs::recursive_directory_iterator(fixtures)) {
        if (entry.path().extension() != ".qxf") continue;
        ++files;
        const auto type = io::load_fixture_type(entry.path());
        if (!type) continue;  // tests/bench/qxf_coverage counts these
        EXPECT_EQ(malformed(*type), "") << entry.path();
        // A look's dimmer must light it: the shutter at home lets light out.
        for (const DmxMode& mode : type->modes)
            EXPECT_NE(home_state(*type, mode).shutter, ShutterMode::closed) << entry.path() << " " << mode.name;
    }
    EXPECT_GT(files, 1000);
}

TEST(OpenFixtureLibrary, IsAnsweredWithWhatToExport) {
    const fs::path file = exchange_dir / "ofl-robe-robin-viva-cmy.json";
    if (!fs::exists(file)) GTEST_SKIP() << "no " << file;
    const auto type = io::load_fixture_type(file);
    ASSERT_FALSE(type);
    EXPECT_EQ(type.error().message,
              file.string() +
                  ": an Open Fixture Library file, which previs does not read: export the fixture from the Open "
                  "Fixture Library as GDTF (.gdtf) or QLC+ (.qxf), which previs reads");
}

}  // namespace
