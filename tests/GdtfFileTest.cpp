// previs::io: GDTF fixture types. The three real files of tests/data/exchange (SOURCES.md there)
// load to what their description.xml says, decoded DMX is checked against literal values, and
// archives that cannot be used are refused with their exact one-line messages. Needs no GL.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "previs/core/dmx.hpp"
#include "previs/core/fixture_spot.hpp"
#include "previs/io/gdtf_file.hpp"
#include "previs/io/fixture_type_file.hpp"
#include "temp_dir_test.hpp"
#include "test_files.hpp"
#include "gdtf_common.hpp"
#include "zip_archive.hpp"

namespace fs = std::filesystem;
using namespace previs;

namespace {

const fs::path exchange = fs::path(PREVIS_SOURCE_DIR) / "tests/data/exchange";
const fs::path robe = exchange / "Robe@Robin_Viva_CMY@libMVRgdtf-BugInChannelSetDmxJumps.gdtf";
const fs::path clay_paky = exchange / "Clay_Paky@Alpha_Spot_QWO_800@libMVRgdtf-allWorking.gdtf";
const fs::path beskyd = exchange / "BlenderDMX@BeskydBeam@version10.gdtf";

FixtureType load(const fs::path& file) {
    auto type = io::load_fixture_type(file);
    if (!type) {
        ADD_FAILURE() << type.error().message;
        return {};
    }
    return *type;
}

const DmxChannel* channel(const DmxMode& mode, Attribute a) {
    for (const DmxChannel& c : mode.channels)
        if (c.attribute == a) return &c;
    return nullptr;
}

// The mode's footprint at the channel's defaults, with `values` written over it (slot from 1).
std::vector<std::uint8_t> footprint(const DmxMode& mode, std::vector<std::pair<int, std::uint8_t>> values) {
    std::vector<std::uint8_t> dmx(std::size_t(mode.footprint), 0);
    for (const DmxChannel& c : mode.channels) {
        if (c.fine) {
            dmx[std::size_t(c.coarse)] = std::uint8_t(c.default_value >> 8);
            dmx[std::size_t(*c.fine)] = std::uint8_t(c.default_value & 0xFF);
        } else {
            dmx[std::size_t(c.coarse)] = std::uint8_t(c.default_value);
        }
    }
    for (auto [slot, v] : values) dmx[std::size_t(slot - 1)] = v;
    return dmx;
}

}  // namespace

TEST(GdtfFile, RobeVivaLoadsItsModesWheelsAndModel) {
    const FixtureType t = load(robe);
    EXPECT_EQ(t.manufacturer, "Robe lighting s.r.o.");
    EXPECT_EQ(t.name, "ROBIN Viva CMY\u2122");
    ASSERT_EQ(t.modes.size(), 2u);
    EXPECT_EQ(t.modes[0].name, "Mode 1 - Standard 16 bit");
    EXPECT_EQ(t.modes[0].footprint, 32);
    EXPECT_EQ(t.modes[1].name, "Mode 2 - Reduced 8 bit");
    EXPECT_EQ(t.modes[1].footprint, 26);
    EXPECT_FLOAT_EQ(t.pan_range_deg, 540.0f);
    EXPECT_FLOAT_EQ(t.tilt_range_deg, 270.0f);
    // The zoom channel runs 55 -> 5 degrees in this file (SOURCES.md: sources disagree).
    EXPECT_FLOAT_EQ(t.zoom_min_deg, 5.0f);
    EXPECT_FLOAT_EQ(t.zoom_max_deg, 55.0f);
    EXPECT_FLOAT_EQ(t.luminous_flux_lm, 12040.0f);
    EXPECT_TRUE(t.cmy);
    EXPECT_FALSE(t.rgb);

    // Wheels: the GDTF slots, the first ("Open") as previs's open slot 0, each gobo with its image.
    ASSERT_EQ(t.gobo_wheels.size(), 2u);
    EXPECT_EQ(t.gobo_wheels[0].name, "Gobo1");
    EXPECT_EQ(t.gobo_wheels[0].slots.size(), 10u);
    EXPECT_EQ(t.gobo_wheels[0].slots[0].name, "Open");
    EXPECT_EQ(t.gobo_wheels[0].slots[1].name, "G01");
    EXPECT_EQ(t.gobo_wheels[1].name, "Gobo2");
    EXPECT_EQ(t.gobo_wheels[1].slots.size(), 8u);
    const Gobo* g01 = t.find_gobo_image(t.gobo_wheels[0].slots[1].gobo);
    ASSERT_NE(g01, nullptr);
    EXPECT_EQ(g01->name, robe.string() + "/wheels/99014836_1.png");
    EXPECT_GT(g01->image.width, 0);
    EXPECT_EQ(g01->image.width, 512);  // 1024 x 1024 in the file, filtered down
    EXPECT_EQ(g01->image.height, 512);
    EXPECT_EQ(t.gobo_images.size(), 16u);
    ASSERT_TRUE(t.color_wheel);
    EXPECT_EQ(t.color_wheel->slots.size(), 7u);
    EXPECT_EQ(t.color_wheel->slots[1].name, "Deep red");
    // CIE 0.7025, 0.2937, 2.44 % in linear sRGB: a red filter passing about 15 % of red.
    EXPECT_NEAR(t.color_wheel->slots[1].color.x, 0.151f, 0.002f);
    EXPECT_LT(t.color_wheel->slots[1].color.y, 0.001f);
    ASSERT_TRUE(t.prism_wheel);  // made from the prism channel's sets: the file has no prism wheel
    ASSERT_EQ(t.prism_wheel->slots.size(), 2u);
    EXPECT_EQ(t.prism_wheel->slots[1].facets, 6);
    EXPECT_TRUE(t.prism_wheel->slots[1].linear_prism);

    // The body: base, yoke and head meshes from models/3ds, placed by the geometry tree.
    ASSERT_TRUE(t.model);
    EXPECT_FALSE(t.model->base.indices.empty());
    EXPECT_FALSE(t.model->yoke.indices.empty());
    EXPECT_FALSE(t.model->head.indices.empty());
    EXPECT_FLOAT_EQ(t.model->yoke_in_base[3][2], -0.092f);
    EXPECT_FLOAT_EQ(t.model->head_in_yoke[3][2], -0.273f);
    EXPECT_FLOAT_EQ(t.model->beam_in_head[3][2], -0.285f);
    // Meshes fitted to the models' sizes: the head is 0.282 x 0.214 x 0.463 m.
    const Aabb head = t.model->head.bounds();
    EXPECT_NEAR(head.max.x - head.min.x, 0.282f, 1e-4f);
    EXPECT_NEAR(head.max.z - head.min.z, 0.463f, 1e-4f);
}

TEST(GdtfFile, RobeVivaDecodesLiteralDmx) {
    const FixtureType t = load(robe);
    ASSERT_EQ(t.modes.size(), 2u);
    const DmxMode& mode = t.modes[0];
    const DmxChannel* pan = channel(mode, Attribute::Pan);
    ASSERT_NE(pan, nullptr);
    EXPECT_EQ(pan->coarse, 0);
    EXPECT_EQ(pan->fine, 1);
    EXPECT_EQ(pan->default_value, 32768u);
    // Pan 192/0 = 49152 of 65535 across -270..270 degrees.
    FixtureState s = decode(t, mode, footprint(mode, {{1, 192}, {2, 0}}));
    EXPECT_NEAR(s.pan_deg, -270.0f + 540.0f * 49152.0f / 65535.0f, 1e-3f);
    // Gobo 1 (slot 16) at 8..17 is "Gobo1", the wheel's second slot: previs slot 1 (G01).
    s = decode(t, mode, footprint(mode, {{16, 10}}));
    EXPECT_EQ(s.gobos[0].slot, 1);
    s = decode(t, mode, footprint(mode, {{16, 81}}));
    EXPECT_EQ(s.gobos[0].slot, 9);
    s = decode(t, mode, footprint(mode, {{16, 3}}));
    EXPECT_EQ(s.gobos[0].slot, 0);
    // The shutter rests open (32): a look's dimmer lights the fixture.
    EXPECT_EQ(channel(mode, Attribute::Shutter1)->default_value, 32u);
    s = decode(t, mode, footprint(mode, {{31, 255}, {32, 255}}));
    EXPECT_FLOAT_EQ(s.dimmer, 1.0f);
    EXPECT_EQ(s.shutter, ShutterMode::open);
    s = decode(t, mode, footprint(mode, {{30, 10}}));
    EXPECT_EQ(s.shutter, ShutterMode::closed);
}

TEST(GdtfFile, ClayPakyNumbersItsWheelSlotsFromZero) {
    const FixtureType t = load(clay_paky);
    ASSERT_EQ(t.modes.size(), 1u);
    const DmxMode& mode = t.modes[0];
    EXPECT_EQ(mode.name, "Standard Mode (32 ch)");
    EXPECT_EQ(mode.footprint, 32);
    // WheelSlotIndex 1 ("Gobo 1", DMX 8..15) is the wheel's second slot (named "Gobo1"), as
    // index 2 is in files that number from 1.
    ASSERT_EQ(t.gobo_wheels.size(), 2u);
    EXPECT_EQ(t.gobo_wheels[0].slots.size(), 9u);
    EXPECT_EQ(t.gobo_wheels[0].slots[1].name, "Gobo1");
    FixtureState s = decode(t, mode, footprint(mode, {{11, 8}}));
    EXPECT_EQ(s.gobos[0].slot, 1);
    s = decode(t, mode, footprint(mode, {{11, 0}}));
    EXPECT_EQ(s.gobos[0].slot, 0);  // "Open"
    // MediaFileName "Clay Paky/00591401" is stored as wheels/00591401.png.
    EXPECT_EQ(t.gobo_wheels[0].slots[1].gobo, clay_paky.string() + "/wheels/00591401.png");
    EXPECT_NE(t.find_gobo_image(t.gobo_wheels[0].slots[1].gobo), nullptr);
    // The zoom channel's 55 -> 11 degrees.
    EXPECT_FLOAT_EQ(t.zoom_min_deg, 11.0f);
    EXPECT_FLOAT_EQ(t.zoom_max_deg, 55.0f);
    s = decode(t, mode, footprint(mode, {{22, 0}}));
    EXPECT_FLOAT_EQ(s.zoom_deg, 55.0f);
    // A prism channel without a prism wheel: the wheel from its sets ("3 facet prism").
    ASSERT_TRUE(t.prism_wheel);
    EXPECT_EQ(t.prism_wheel->slots[1].facets, 3);
    EXPECT_FALSE(t.model);  // no model files: the simple body
}

TEST(GdtfFile, BeskydReportsWhatItCannotMapOneLineAKind) {
    const FixtureType t = load(beskyd);
    EXPECT_EQ(t.name, "BeskydBeam");
    ASSERT_EQ(t.modes.size(), 1u);
    EXPECT_EQ(t.modes[0].footprint, 17);
    EXPECT_TRUE(t.rgb);
    EXPECT_FLOAT_EQ(t.cto_kelvin_min, 2500.0f);  // CTO 12000 -> 2500 K
    EXPECT_EQ(t.import_losses,
              (std::vector<std::string>{
                  "channels not modelled (2): PanRotate, TiltRotate",
                  "mode-dependent or repeated channel functions (the first kept) (2): Gobo1Pos, Gobo2Pos",
                  "the lamp's colour temperature (white light drawn) (1): 6000.000000 K",
              }));
    // Both gobo wheels name the same images: one image each.
    EXPECT_EQ(t.gobo_images.size(), 11u);
}

class GdtfArchive : public test::TempDirTest {
protected:
    GdtfArchive() : TempDirTest("previs-gdtf-") {}

    fs::path archive(const std::vector<std::pair<std::string, std::string>>& entries) {
        auto bytes = io::zip_bytes(entries, "test");
        EXPECT_TRUE(bytes) << bytes.error().message;
        const fs::path file = dir() / "t.gdtf";
        test::write_text(file, bytes ? *bytes : "");
        return file;
    }
    std::string error_of(const fs::path& file) {
        auto type = io::load_fixture_type(file);
        EXPECT_FALSE(type);
        return type ? "" : type.error().message;
    }
};

constexpr const char* kMinimal = R"(<?xml version="1.0" encoding="UTF-8"?>
<GDTF DataVersion="1.2"><FixtureType Name="Par" Manufacturer="Test">
<Geometries><Geometry Name="Body"><Beam Name="Beam" BeamAngle="20" FieldAngle="30" LuminousFlux="5000"/></Geometry></Geometries>
<DMXModes><DMXMode Name="1ch" Geometry="Body"><DMXChannels>
<DMXChannel DMXBreak="1" Offset="OFFSET" Geometry="Beam" InitialFunction="Beam_Dimmer.Dimmer.Dimmer">
<LogicalChannel Attribute="Dimmer"><ChannelFunction Name="Dimmer" Attribute="Dimmer" DMXFrom="0/1" Default="0/1" PhysicalFrom="0" PhysicalTo="1"/></LogicalChannel>
</DMXChannel></DMXChannels></DMXMode></DMXModes></FixtureType></GDTF>)";

std::string minimal(const std::string& offset) {
    std::string xml = kMinimal;
    xml.replace(xml.find("OFFSET"), 6, offset);
    return xml;
}

TEST_F(GdtfArchive, AMinimalParLoads) {
    const FixtureType t = load(archive({{"description.xml", minimal("1")}}));
    EXPECT_EQ(t.name, "Par");
    ASSERT_EQ(t.modes.size(), 1u);
    EXPECT_EQ(t.modes[0].footprint, 1);
    EXPECT_FLOAT_EQ(t.pan_range_deg, 0.0f);
    // BeamAngle and FieldAngle are the 50 % and 10 % angles: a fixed 20 deg beam in a 30 deg field.
    EXPECT_FLOAT_EQ(t.zoom_min_deg, 20.0f);
    EXPECT_FLOAT_EQ(t.zoom_max_deg, 20.0f);
    EXPECT_FLOAT_EQ(t.field_to_beam_narrow, 1.5f);
    EXPECT_FLOAT_EQ(t.field_to_beam_wide, 1.5f);
    EXPECT_FLOAT_EQ(t.luminous_flux_lm, 5000.0f);
    EXPECT_FLOAT_EQ(decode(t, t.modes[0], std::vector<std::uint8_t>{255}).dimmer, 1.0f);
}

// A spot with a Zoom channel whose function gives PHYSICAL (its physical range, or nothing).
std::string zoom_spot(const std::string& physical) {
    return R"(<?xml version="1.0" encoding="UTF-8"?>
<GDTF DataVersion="1.2"><FixtureType Name="Spot" Manufacturer="Test">
<Geometries><Geometry Name="Body"><Beam Name="Beam" BeamAngle="25" FieldAngle="32" LuminousFlux="8000"/></Geometry></Geometries>
<DMXModes><DMXMode Name="2ch" Geometry="Body"><DMXChannels>
<DMXChannel DMXBreak="1" Offset="1" Geometry="Beam" InitialFunction="Beam_Dimmer.Dimmer.Dimmer">
<LogicalChannel Attribute="Dimmer"><ChannelFunction Name="Dimmer" Attribute="Dimmer" DMXFrom="0/1" Default="0/1" PhysicalFrom="0" PhysicalTo="1"/></LogicalChannel>
</DMXChannel>
<DMXChannel DMXBreak="1" Offset="2" Geometry="Beam" InitialFunction="Beam_Zoom.Zoom.Zoom">
<LogicalChannel Attribute="Zoom"><ChannelFunction Name="Zoom" Attribute="Zoom" DMXFrom="0/1" Default="0/1" )" +
           physical + R"(/></LogicalChannel>
</DMXChannel></DMXChannels></DMXMode></DMXModes></FixtureType></GDTF>)";
}

// A Zoom channel left at the spec's default physical range (0..1, absent or written) was a 0.1 to
// 1 degree pin-spot (Vectorworks' "Custom@" GDTFs, an SGM G-7 Spot): it is a zoom of unknown
// range, so the Beam's 25 deg beam in its 32 deg field stays, and a loss line says so. A Zoom
// with a range zooms the beam over it, the field keeping the Beam's ratio.
TEST_F(GdtfArchive, AZoomWithoutAPhysicalRangeKeepsTheBeamsAngles) {
    for (const std::string physical : {"", R"(PhysicalFrom="0" PhysicalTo="1")"}) {
        SCOPED_TRACE(physical);
        const FixtureType t = load(archive({{"description.xml", zoom_spot(physical)}}));
        EXPECT_FLOAT_EQ(t.zoom_min_deg, 25.0f);
        EXPECT_FLOAT_EQ(t.zoom_max_deg, 25.0f);
        EXPECT_FLOAT_EQ(t.field_to_beam_narrow, 1.28f);
        EXPECT_FLOAT_EQ(t.field_to_beam_wide, 1.28f);
        const DmxMode& mode = t.modes.at(0);
        EXPECT_FLOAT_EQ(decode(t, mode, std::vector<std::uint8_t>{255, 0}).zoom_deg, 25.0f);
        EXPECT_FLOAT_EQ(decode(t, mode, std::vector<std::uint8_t>{255, 255}).zoom_deg, 25.0f);
        EXPECT_EQ(t.import_losses,
                  (std::vector<std::string>{
                      "Zoom without a physical range (the Beam's BeamAngle and FieldAngle used) (1): Zoom"}));
    }
    const FixtureType t = load(archive({{"description.xml", zoom_spot(R"(PhysicalFrom="10" PhysicalTo="40")")}}));
    EXPECT_FLOAT_EQ(t.zoom_min_deg, 10.0f);
    EXPECT_FLOAT_EQ(t.zoom_max_deg, 40.0f);
    EXPECT_FLOAT_EQ(t.field_to_beam_wide, 1.28f);
    EXPECT_FLOAT_EQ(decode(t, t.modes.at(0), std::vector<std::uint8_t>{255, 255}).zoom_deg, 40.0f);
    EXPECT_TRUE(t.import_losses.empty());
}

TEST_F(GdtfArchive, UnusableArchivesAreRefusedWithOneLine) {
    const fs::path not_zip = dir() / "t.gdtf";
    test::write_text(not_zip, "<GDTF/>");
    EXPECT_EQ(error_of(not_zip), not_zip.string() + ": not a GDTF file: not a zip archive");

    EXPECT_EQ(error_of(archive({{"thumbnail.png", "x"}})),
              (dir() / "t.gdtf").string() + ": not a GDTF file: no description.xml in the archive");

    const std::string whole = test::read_text(robe);
    const fs::path truncated = dir() / "truncated.gdtf";
    test::write_text(truncated, whole.substr(0, whole.size() / 2));
    EXPECT_EQ(error_of(truncated), truncated.string() + ": not a GDTF file: not a zip archive");

    EXPECT_EQ(error_of(dir() / "missing.gdtf"), (dir() / "missing.gdtf").string() + ": no such GDTF file");
}

// A GDTF's names are bounded as a show's are (kMaxNameBytes): a 300-byte mode name is refused.
TEST_F(GdtfArchive, ANameOverTheBoundIsRefused) {
    std::string xml = minimal("1");
    xml.replace(xml.find("Name=\"1ch\""), 10, "Name=\"" + std::string(300, 'm') + "\"");
    EXPECT_EQ(error_of(archive({{"description.xml", xml}})),
              (dir() / "t.gdtf").string() + ": description.xml: GDTF/FixtureType[Name=Par]: mode name: 300 bytes \"" +
                  std::string(77, 'm') + "...\": at most 255");
}

TEST_F(GdtfArchive, BadXmlNamesTheFileAndTheElement) {
    const std::string file = (dir() / "t.gdtf").string();
    EXPECT_EQ(error_of(archive({{"description.xml", "<GDTF><FixtureType>"}})),
              file + ": description.xml: not XML: Start-end tags mismatch at byte 18");
    EXPECT_EQ(error_of(archive({{"description.xml", "<Fixture/>"}})),
              file + ": description.xml: Fixture: expected the element <GDTF>");
    EXPECT_EQ(error_of(archive({{"description.xml", minimal("1,x")}})),
              file +
                  ": description.xml: GDTF/FixtureType[Name=Par]/DMXModes/DMXMode[Name=1ch]/DMXChannels/"
                  "DMXChannel: Offset: expected DMX offsets 1..512 such as \"1,2\", got \"1,x\"");
    EXPECT_EQ(error_of(archive({{"description.xml", minimal("513")}})),
              file +
                  ": description.xml: GDTF/FixtureType[Name=Par]/DMXModes/DMXMode[Name=1ch]/DMXChannels/"
                  "DMXChannel: Offset: expected DMX offsets 1..512 such as \"1,2\", got \"513\"");
    std::string no_modes = minimal("1");
    no_modes.replace(no_modes.find("<DMXModes>"), no_modes.find("</DMXModes>") + 11 - no_modes.find("<DMXModes>"), "");
    EXPECT_EQ(error_of(archive({{"description.xml", no_modes}})),
              file + ": description.xml: GDTF/FixtureType[Name=Par]: no <DMXMode>");
}

// A par whose modes are `modes` (each a <DMXMode> element), as kMinimal's.
std::string with_modes(const std::string& modes) {
    std::string xml = minimal("1");
    const std::size_t from = xml.find("<DMXModes>") + 10;
    xml.replace(from, xml.find("</DMXModes>") - from, modes);
    return xml;
}

const std::string kEmptyMode = R"(<DMXMode Name="9 CH" Geometry="Body"><DMXChannels/></DMXMode>)";
// Dimmer and Zoom both on slot 1.
const std::string kTwinMode = R"(<DMXMode Name="Twin" Geometry="Body"><DMXChannels>
<DMXChannel DMXBreak="1" Offset="1" Geometry="Beam"><LogicalChannel Attribute="Dimmer"><ChannelFunction Name="Dimmer" Attribute="Dimmer" DMXFrom="0/1" PhysicalFrom="0" PhysicalTo="1"/></LogicalChannel></DMXChannel>
<DMXChannel DMXBreak="1" Offset="1" Geometry="Beam"><LogicalChannel Attribute="Zoom"><ChannelFunction Name="Zoom" Attribute="Zoom" DMXFrom="0/1" PhysicalFrom="10" PhysicalTo="30"/></LogicalChannel></DMXChannel>
</DMXChannels></DMXMode>)";

// An ADJ Mega TriPar Profile Plus ships a "9 CH" mode with no channels beside its good ones:
// that mode is left out with a loss line, the others load.
TEST_F(GdtfArchive, AnUnusableModeIsLeftOutWithALossLine) {
    std::string good = minimal("1");
    good = good.substr(good.find("<DMXMode "), good.find("</DMXMode>") + 10 - good.find("<DMXMode "));
    const FixtureType t = load(archive({{"description.xml", with_modes(kEmptyMode + good + kTwinMode)}}));
    ASSERT_EQ(t.modes.size(), 1u);
    EXPECT_EQ(t.modes[0].name, "1ch");
    EXPECT_EQ(t.import_losses, (std::vector<std::string>{
                                   "DMX modes previs cannot patch (left out) (2): 9 CH: no DMX channel, Twin: slot 1 "
                                   "used by two channels, Dimmer and Zoom",
                               }));
}

// With no mode left, the file is refused in one line naming each mode and why.
TEST_F(GdtfArchive, AFileWithNoUsableModeNamesEachModeAndWhy) {
    EXPECT_EQ(error_of(archive({{"description.xml", with_modes(kEmptyMode + kTwinMode)}})),
              (dir() / "t.gdtf").string() +
                  ": description.xml: GDTF/FixtureType[Name=Par]: no DMX mode previs can patch: \"9 CH\" (no DMX "
                  "channel), \"Twin\" (slot 1 used by two channels, Dimmer and Zoom)");
}

// Capture writes stub GDTFs into its MVRs: one Base geometry, no beam, channels Dimmer1..N. The
// first loss line says so, and what to do.
constexpr const char* kCaptureStub = R"(<?xml version="1.0" encoding="UTF-8"?>
<GDTF DataVersion="1.1"><FixtureType Name="Stub" Manufacturer="Generic">
<Geometries><Geometry Name="Base"/></Geometries>
<DMXModes><DMXMode Name="Mode 1" Geometry="Base"><DMXChannels>
<DMXChannel DMXBreak="1" Offset="1" Geometry="Base"><LogicalChannel Attribute="Dimmer1"><ChannelFunction Attribute="Dimmer1" DMXFrom="0/1"/></LogicalChannel></DMXChannel>
<DMXChannel DMXBreak="1" Offset="2" Geometry="Base"><LogicalChannel Attribute="Dimmer2"><ChannelFunction Attribute="Dimmer2" DMXFrom="0/1"/></LogicalChannel></DMXChannel>
<DMXChannel DMXBreak="1" Offset="3" Geometry="Base"><LogicalChannel Attribute="Dimmer3"><ChannelFunction Attribute="Dimmer3" DMXFrom="0/1"/></LogicalChannel></DMXChannel>
</DMXChannels></DMXMode></DMXModes></FixtureType></GDTF>)";

TEST_F(GdtfArchive, ACaptureStubSaysToReplaceItWithTheManufacturersFile) {
    const FixtureType t = load(archive({{"description.xml", kCaptureStub}}));
    ASSERT_EQ(t.modes.size(), 1u);
    EXPECT_EQ(t.modes[0].footprint, 3);  // patched as the MVR says, ready for the swap
    EXPECT_EQ(t.import_losses, (std::vector<std::string>{
                                   "a stub GDTF without beam or attributes: replace it with the manufacturer's file",
                                   "channels not modelled (3): Dimmer1, Dimmer2, Dimmer3",
                                   "no beam geometry (the fixture throws no light) (1): Stub",
                               }));
    // A par with its beam is no stub, though its one channel is a dimmer.
    EXPECT_EQ(load(archive({{"description.xml", minimal("1")}})).import_losses, std::vector<std::string>{});
}

TEST(GdtfValues, DmxValuesMirrorOrShiftIntoTheChannelsResolution) {
    using io::gdtf::parse_dmx_value;
    EXPECT_EQ(parse_dmx_value("255/1", 2), 65535u);
    EXPECT_EQ(parse_dmx_value("255/1s", 2), 65280u);
    EXPECT_EQ(parse_dmx_value("128/1", 2), 32896u);
    EXPECT_EQ(parse_dmx_value("32768/2", 1), 128u);
    EXPECT_EQ(parse_dmx_value("1/1", 3), 0x010101u);
    EXPECT_EQ(parse_dmx_value("256/1", 1), std::nullopt);
    EXPECT_EQ(parse_dmx_value("None", 1), std::nullopt);
}

// Every built-in type written as a GDTF (for MVR exports) reads back as the same type: what the
// designer set (names, physical data, wheels, modes) survives; what GDTF cannot say is listed.
TEST(GdtfWriter, BuiltInTypesReadBackTheSame) {
    const fs::path profiles = fs::path(PREVIS_SOURCE_DIR) / "lighting/profiles";
    const fs::path gobo_dir = fs::path(PREVIS_SOURCE_DIR) / "gobos";
    for (const auto& entry : fs::directory_iterator(profiles)) {
        SCOPED_TRACE(entry.path().filename().string());
        auto original = io::load_fixture_type(entry.path(), gobo_dir);
        ASSERT_TRUE(original) << original.error().message;
        std::vector<Gobo> gobos;
        for (const Wheel& w : original->gobo_wheels)
            for (const WheelSlot& s : w.slots)
                if (!s.gobo.empty()) gobos.push_back({s.gobo, Image(4, 4, 3)});
        auto bytes = io::gdtf_bytes(*original, gobos, entry.path().stem().string());
        ASSERT_TRUE(bytes) << bytes.error().message;
        auto back = io::read_gdtf_type(*bytes, "back.gdtf");
        ASSERT_TRUE(back) << back.error().message;
        EXPECT_EQ(back->manufacturer, original->manufacturer);
        EXPECT_EQ(back->name, original->name);
        EXPECT_NEAR(back->luminous_flux_lm, original->luminous_flux_lm, 1e-3f * original->luminous_flux_lm);
        // One Beam holds one ratio of field to beam: the widest zoom's.
        EXPECT_NEAR(back->field_to_beam_wide, original->field_to_beam_wide, 1e-4f);
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(back->body_size[k], original->body_size[k], 1e-5f);
        EXPECT_EQ(back->cmy, original->cmy);
        EXPECT_EQ(back->rgb, original->rgb);
        EXPECT_FLOAT_EQ(back->haze_percent, original->haze_percent);
        // A fixed profile's travel too (focused by hand: virtual Pan and Tilt channels).
        EXPECT_FLOAT_EQ(back->pan_range_deg, original->pan_range_deg);
        EXPECT_FLOAT_EQ(back->tilt_range_deg, original->tilt_range_deg);
        ASSERT_EQ(back->gobo_wheels.size(), original->gobo_wheels.size());
        for (std::size_t w = 0; w < back->gobo_wheels.size(); ++w) {
            ASSERT_EQ(back->gobo_wheels[w].slots.size(), original->gobo_wheels[w].slots.size());
            for (std::size_t s = 0; s < back->gobo_wheels[w].slots.size(); ++s)
                EXPECT_EQ(back->gobo_wheels[w].slots[s].name, original->gobo_wheels[w].slots[s].name);
        }
        ASSERT_EQ(bool(back->color_wheel), bool(original->color_wheel));
        if (back->color_wheel) {
            for (std::size_t s = 0; s < back->color_wheel->slots.size(); ++s)
                for (int k = 0; k < 3; ++k)
                    EXPECT_NEAR(back->color_wheel->slots[s].color[k], original->color_wheel->slots[s].color[k], 1e-4f);
        }
        ASSERT_EQ(bool(back->prism_wheel), bool(original->prism_wheel));
        if (back->prism_wheel) {
            EXPECT_EQ(back->prism_wheel->slots, original->prism_wheel->slots);
        }
        ASSERT_EQ(back->modes.size(), original->modes.size());
        for (std::size_t m = 0; m < back->modes.size(); ++m) {
            const DmxMode& a = back->modes[m];
            const DmxMode& b = original->modes[m];
            EXPECT_EQ(a.name, b.name);
            EXPECT_EQ(a.footprint, b.footprint);
            // Decoded alike at every value of every channel, alone, over the defaults.
            for (const DmxChannel& c : b.channels)
                for (std::uint32_t v = 0; v <= 255; v += 5) {
                    std::vector<std::uint8_t> dmx = footprint(b, {{c.coarse + 1, std::uint8_t(v)}});
                    const FixtureState x = decode(*original, b, dmx), y = decode(*back, a, dmx);
                    EXPECT_NEAR(x.pan_deg, y.pan_deg, 1e-2f) << attribute_name(c.attribute) << " " << v;
                    EXPECT_NEAR(x.tilt_deg, y.tilt_deg, 1e-2f) << attribute_name(c.attribute) << " " << v;
                    EXPECT_NEAR(x.dimmer, y.dimmer, 2e-3f) << attribute_name(c.attribute) << " " << v;
                    EXPECT_NEAR(x.zoom_deg, y.zoom_deg, 1e-2f) << attribute_name(c.attribute) << " " << v;
                    EXPECT_EQ(x.shutter, y.shutter) << attribute_name(c.attribute) << " " << v;
                    EXPECT_NEAR(x.strobe_hz, y.strobe_hz, 1e-3f) << attribute_name(c.attribute) << " " << v;
                    EXPECT_EQ(x.gobos[0].slot, y.gobos[0].slot) << attribute_name(c.attribute) << " " << v;
                    EXPECT_EQ(x.gobos[1].slot, y.gobos[1].slot) << attribute_name(c.attribute) << " " << v;
                    EXPECT_NEAR(x.gobos[0].spin_rpm, y.gobos[0].spin_rpm, 1e-2f)
                        << attribute_name(c.attribute) << " " << v;
                    EXPECT_NEAR(x.gobos[0].shake_hz, y.gobos[0].shake_hz, 1e-3f)
                        << attribute_name(c.attribute) << " " << v;
                    EXPECT_EQ(x.prism_slot, y.prism_slot) << attribute_name(c.attribute) << " " << v;
                    for (int k = 0; k < 3; ++k)
                        EXPECT_NEAR(x.color[k], y.color[k], 2e-3f) << attribute_name(c.attribute) << " " << v;
                    EXPECT_NEAR(x.iris, y.iris, 1e-3f) << attribute_name(c.attribute) << " " << v;
                    EXPECT_NEAR(x.haze_output, y.haze_output, 1e-3f) << attribute_name(c.attribute) << " " << v;
                }
        }
    }
}
