// previs::io: GDTF fixture types of several beams. Every Beam instance is a cell at its own place
// and direction after every Matrix down the geometry tree, GeometryReferences included, with the
// channels its mode gives it; decoded from literal DMX frames into literal spots. The archives
// are written here with the structure of real files (an Astera AX2-100 pixel bar, a Robe Tetra2,
// a ROXX Cluster B4 whose lenses face +Y, an SGM P-6 floor unit shooting along +Z). Needs no GL.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "previs/core/cell_spots.hpp"
#include "previs/core/dmx.hpp"
#include "previs/core/fixture_spot.hpp"
#include "previs/core/projector.hpp"
#include "previs/io/fixture_type_file.hpp"
#include "temp_dir_test.hpp"
#include "test_files.hpp"
#include "zip_archive.hpp"

namespace fs = std::filesystem;
using namespace previs;

namespace {

class GdtfCells : public test::TempDirTest {
protected:
    GdtfCells() : TempDirTest("previs-gdtf-cells-") {}

    // A GDTF of these geometries and DMX channels (the insides of <Geometries> and <DMXChannels>).
    FixtureType load(const std::string& geometries, const std::string& channels) {
        const std::string xml = R"(<?xml version="1.0" encoding="UTF-8"?>
<GDTF DataVersion="1.2"><FixtureType Name="Bar" LongName="Bar" Manufacturer="Test">
<Geometries>)" + geometries + R"(</Geometries>
<DMXModes><DMXMode Name="Mode" Geometry="Base"><DMXChannels>)" +
                                channels + R"(</DMXChannels></DMXMode></DMXModes></FixtureType></GDTF>)";
        auto bytes = io::zip_bytes({{"description.xml", xml}}, "test");
        EXPECT_TRUE(bytes) << bytes.error().message;
        const fs::path file = dir() / "t.gdtf";
        test::write_text(file, bytes ? *bytes : "");
        auto type = io::load_fixture_type(file);
        if (!type) {
            ADD_FAILURE() << type.error().message;
            return {};
        }
        return *type;
    }
};

// A DMX channel of `attribute` at `offset` for `geometry`, 0..255 onto 0..1.
std::string channel(const std::string& geometry, int offset, const std::string& attribute) {
    return R"(<DMXChannel DMXBreak="1" Offset=")" + std::to_string(offset) + R"(" Geometry=")" + geometry +
           R"("><LogicalChannel Attribute=")" + attribute + R"("><ChannelFunction Name="F" Attribute=")" + attribute +
           R"(" DMXFrom="0/1" Default="0/1" PhysicalFrom="0" PhysicalTo="1"/></LogicalChannel></DMXChannel>)";
}

std::string axis_channel(const std::string& geometry, int offset, const std::string& attribute, int degrees) {
    const std::string half = std::to_string(degrees / 2);
    return R"(<DMXChannel DMXBreak="1" Offset=")" + std::to_string(offset) + R"(" Geometry=")" + geometry +
           R"("><LogicalChannel Attribute=")" + attribute + R"("><ChannelFunction Name="F" Attribute=")" + attribute +
           R"(" DMXFrom="0/1" Default="0/1" PhysicalFrom="-)" + half + R"(" PhysicalTo=")" + half +
           R"("/></LogicalChannel></DMXChannel>)";
}

// A Position: rows of the rotation, the translation (metres) in the fourth column.
std::string position(glm::vec3 t, const char* rows = "{1,0,0,X}{0,1,0,Y}{0,0,1,Z}") {
    std::string m = rows;
    const auto put = [&](const char* key, float v) { m.replace(m.find(key), 1, std::to_string(v)); };
    put("X", t.x);
    put("Y", t.y);
    put("Z", t.z);
    return m + "{0,0,0,1}";
}
// -Z turned onto +Y (90 degrees about X), and onto +Z (180 degrees about X).
constexpr const char* kFacingY = "{1,0,0,X}{0,0,-1,Y}{0,1,0,Z}";
constexpr const char* kFacingUp = "{1,0,0,X}{0,-1,0,Y}{0,0,-1,Z}";

Spot whole_spot(const FixtureType& type, const FixtureState& state, const Fixture& f) {
    return fixture_spot(f, type, state, 0.0, 0.0, [](const std::string&) { return std::size_t(0); });
}

std::vector<Spot> spots_of(const FixtureType& type, const FixtureState& state, const Fixture& f) {
    std::vector<Spot> spots;
    append_cell_spots(whole_spot(type, state, f), f, type, state, spots);
    return spots;
}

void expect_near(glm::vec3 actual, glm::vec3 expected) {
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(actual[i], expected[i], 1e-5f) << "component " << i;
}

// The Astera AX2-100's structure: a Base with a master dimmer and 16 GeometryReferences to one
// Pixel geometry holding a Beam, each pixel's RGB placed by its Break's DMX offset.
TEST_F(GdtfCells, APixelBarIsSixteenCellsFromOneFrame) {
    std::string references;
    for (int k = 0; k < 16; ++k)
        references += R"(<GeometryReference Name="Pixel )" + std::to_string(k + 1) +
                      R"(" Geometry="Pixel" Position=")" + position({-0.46875f + 0.0625f * float(k), 0, 0}) +
                      R"("><Break DMXBreak="1" DMXOffset=")" + std::to_string(2 + 3 * k) + R"("/></GeometryReference>)";
    const std::string geometries =
        R"(<Geometry Name="Base">)" + references + R"(</Geometry>
<Geometry Name="Pixel" Position=")" +
        position({5, 5, 5}) +
        R"("><Beam Name="PixelBeam" BeamAngle="20" FieldAngle="30" LuminousFlux="100" Position=")" +
        position({0, 0, -0.02f}) + R"("/></Geometry>)";
    const FixtureType type =
        load(geometries, channel("Base", 1, "Dimmer") + channel("Pixel", 1, "ColorAdd_R") +
                             channel("Pixel", 2, "ColorAdd_G") + channel("Pixel", 3, "ColorAdd_B"));
    ASSERT_EQ(type.cells.size(), 16u);
    EXPECT_EQ(type.cells[0].name, "Pixel 1");
    EXPECT_EQ(type.cells[15].name, "Pixel 16");
    EXPECT_FLOAT_EQ(type.luminous_flux_lm, 1600.0f);
    EXPECT_FLOAT_EQ(type.cells[3].flux_share, 1.0f / 16.0f);
    EXPECT_EQ(type.import_losses, std::vector<std::string>{});
    const DmxMode& mode = type.modes[0];
    EXPECT_EQ(mode.footprint, 49);
    ASSERT_EQ(mode.channels.size(), 49u);
    EXPECT_EQ(mode.channels[0].attribute, Attribute::Dimmer);
    EXPECT_EQ(mode.channels[0].cell, std::nullopt);
    EXPECT_EQ(mode.channels[46].attribute, Attribute::ColorAdd_R);
    EXPECT_EQ(mode.channels[46].cell, 15);
    EXPECT_EQ(mode.channels[46].coarse, 46);

    // Dimmer at 50 %; pixel 1 red, pixel 2 white, pixel 16 blue, the rest dark.
    std::vector<std::uint8_t> frame(49, 0);
    frame[0] = 128;
    frame[1] = 255;
    frame[4] = frame[5] = frame[6] = 255;
    frame[48] = 255;
    const FixtureState state = decode(type, mode, frame, home_state(type, mode));
    Fixture f;
    f.name = "Bar 1";
    f.position = {2.0f, 1.0f, 6.0f};
    const std::vector<Spot> spots = spots_of(type, state, f);
    ASSERT_EQ(spots.size(), 16u);
    expect_near(spots[0].position, {1.53125f, 1.0f, 5.98f});
    expect_near(spots[1].position, {1.59375f, 1.0f, 5.98f});
    expect_near(spots[15].position, {2.46875f, 1.0f, 5.98f});
    EXPECT_EQ(spots[0].color, glm::vec3(1, 0, 0));
    EXPECT_EQ(spots[1].color, glm::vec3(1, 1, 1));
    EXPECT_EQ(spots[2].color, glm::vec3(0, 0, 0));
    EXPECT_EQ(spots[15].color, glm::vec3(0, 0, 1));
    EXPECT_FLOAT_EQ(spots[0].intensity, 128.0f / 255.0f);
    EXPECT_EQ(spots[0].name, "Bar 1.1");
    EXPECT_EQ(spots[15].name, "Bar 1.16");
    // Each pixel throws its sixteenth of the bar's light; one body for the bar.
    EXPECT_FLOAT_EQ(spots[5].candela, whole_spot(type, state, f).candela / 16.0f);
    EXPECT_NE(spots[0].body_size, glm::vec3(0.0f));
    EXPECT_EQ(spots[1].body_size, glm::vec3(0.0f));
    expect_near(make_projector(spots[7], 1.0f, {}).direction, {0, 0, -1});
}

// A Robe Tetra2's structure: a bar on a tilting yoke, its beams GeometryReferences on the head,
// each with its own dimmer and RGBW, tilt for the whole bar.
TEST_F(GdtfCells, ATiltingBarTurnsItsCellsWithTheHead) {
    std::string references;
    for (int k = 0; k < 3; ++k)
        references += R"(<GeometryReference Name="Beam )" + std::to_string(k + 1) + R"(" Geometry="Cell" Position=")" +
                      position({-0.2f + 0.2f * float(k), 0, -0.05f}) + R"("><Break DMXBreak="1" DMXOffset=")" +
                      std::to_string(2 + 5 * k) + R"("/></GeometryReference>)";
    const std::string geometries = R"(<Geometry Name="Base"><Axis Name="Head" Position=")" + position({0, 0, -0.1f}) +
                                   R"(">)" + references + R"(</Axis></Geometry>
<Geometry Name="Cell"><Beam Name="Lens" BeamAngle="4" FieldAngle="6" LuminousFlux="500"/></Geometry>)";
    const FixtureType type = load(geometries, axis_channel("Head", 1, "Tilt", 180) + channel("Cell", 1, "Dimmer") +
                                                  channel("Cell", 2, "ColorAdd_R") + channel("Cell", 3, "ColorAdd_G") +
                                                  channel("Cell", 4, "ColorAdd_B") + channel("Cell", 5, "ColorAdd_W"));
    ASSERT_EQ(type.cells.size(), 3u);
    EXPECT_EQ(type.import_losses, std::vector<std::string>{});
    expect_near(type.cells[2].position, {0.2f, 0.0f, -0.05f});  // in the head's frame
    const DmxMode& mode = type.modes[0];
    EXPECT_EQ(mode.footprint, 16);
    // Tilt +90 degrees; beam 1 full white, beam 3 at 20 % green.
    std::vector<std::uint8_t> frame(16, 0);
    frame[0] = 255;
    frame[1] = 255;
    frame[5] = 255;
    frame[11] = 51;
    frame[13] = 255;
    const FixtureState state = decode(type, mode, frame, home_state(type, mode));
    EXPECT_FLOAT_EQ(state.tilt_deg, 90.0f);
    Fixture f;
    f.position = {0.0f, 0.0f, 5.0f};
    const std::vector<Spot> spots = spots_of(type, state, f);
    ASSERT_EQ(spots.size(), 3u);
    // Tilted about X by 90 degrees, the head's -Z points along +Y: the lenses sit 5 cm along it.
    expect_near(spots[0].position, {-0.2f, 0.05f, 5.0f});
    expect_near(spots[2].position, {0.2f, 0.05f, 5.0f});
    expect_near(make_projector(spots[2], 1.0f, {}).direction, {0, 1, 0});
    EXPECT_EQ(spots[0].color, glm::vec3(1, 1, 1));
    EXPECT_FLOAT_EQ(spots[0].intensity, 1.0f);
    EXPECT_EQ(spots[1].intensity, 0.0f);
    EXPECT_EQ(spots[2].color, glm::vec3(0, 1, 0));
    EXPECT_FLOAT_EQ(spots[2].intensity, 0.2f);
}

// A ROXX Cluster B4: four lenses whose geometry faces +Y (the Beams themselves unturned, inside a
// turned geometry): each beam leaves along its own -Z, +Y in the fixture.
TEST_F(GdtfCells, AClusterWhoseLensesFacePlusY) {
    std::string lenses;
    for (int k = 0; k < 4; ++k)
        lenses += R"(<Geometry Name="Lens )" + std::to_string(k + 1) + R"(" Position=")" +
                  position({-0.15f + 0.1f * float(k), 0.08f, 0.0f}, kFacingY) + R"("><Beam Name="Beam )" +
                  std::to_string(k + 1) + R"(" BeamAngle="10" FieldAngle="14" LuminousFlux="2000"/></Geometry>)";
    const FixtureType type = load(R"(<Geometry Name="Base">)" + lenses + "</Geometry>",
                                  channel("Base", 1, "Dimmer") + channel("Beam 2", 2, "Dimmer"));
    ASSERT_EQ(type.cells.size(), 4u);
    EXPECT_EQ(type.cells[1].name, "Beam 2");
    const DmxMode& mode = type.modes[0];
    ASSERT_EQ(mode.channels.size(), 2u);
    EXPECT_EQ(mode.channels[1].cell, 1);  // a channel of one beam's geometry: that cell's
    const FixtureState state = decode(type, mode, std::vector<std::uint8_t>{255, 0}, home_state(type, mode));
    Fixture f;
    f.position = {0.0f, 0.0f, 1.0f};
    const std::vector<Spot> spots = spots_of(type, state, f);
    ASSERT_EQ(spots.size(), 4u);
    expect_near(spots[3].position, {0.15f, 0.08f, 1.0f});
    for (const Spot& s : spots) expect_near(make_projector(s, 1.0f, {}).direction, {0, 1, 0});
    EXPECT_FLOAT_EQ(spots[0].intensity, 1.0f);
    EXPECT_EQ(spots[1].intensity, 0.0f);
    EXPECT_FLOAT_EQ(spots[2].candela, spots[0].candela);
}

// An SGM P-6: a floor unit whose one beam points along +Z. One cell, turned, and lit.
TEST_F(GdtfCells, AFloorUnitShootsUp) {
    const FixtureType type = load(
        R"(<Geometry Name="Base"><Beam Name="Beam" BeamAngle="20" FieldAngle="30" LuminousFlux="9000" Position=")" +
            position({0, 0, 0.12f}, kFacingUp) + R"("/></Geometry>)",
        channel("Base", 1, "Dimmer"));
    ASSERT_EQ(type.cells.size(), 1u);
    EXPECT_FLOAT_EQ(type.cells[0].flux_share, 1.0f);
    EXPECT_FLOAT_EQ(type.luminous_flux_lm, 9000.0f);
    EXPECT_EQ(type.import_losses, std::vector<std::string>{});
    const FixtureState state =
        decode(type, type.modes[0], std::vector<std::uint8_t>{255}, home_state(type, type.modes[0]));
    Fixture f;
    const std::vector<Spot> spots = spots_of(type, state, f);
    ASSERT_EQ(spots.size(), 1u);
    expect_near(spots[0].position, {0.0f, 0.0f, 0.12f});
    expect_near(make_projector(spots[0], 1.0f, {}).direction, {0, 0, 1});
    EXPECT_FLOAT_EQ(spots[0].intensity, 1.0f);
    EXPECT_GT(spots[0].candela, 0.0f);
}

// One beam along the head's -Z keeps the single-light model (no cells), as every moving head.
TEST_F(GdtfCells, OneBeamDownIsNoCell) {
    const FixtureType type = load(
        R"(<Geometry Name="Base"><Beam Name="Beam" BeamAngle="20" FieldAngle="30" LuminousFlux="9000"/></Geometry>)",
        channel("Base", 1, "Dimmer"));
    EXPECT_TRUE(type.cells.empty());
    EXPECT_EQ(type.cell_count(), 1u);
}

}  // namespace
