// `previs fixture FILE` and the import losses the headless commands print, through the real
// binary: a type file written here described line by line, a Capture stub GDTF's losses, a mode
// it lacks and a file it cannot read refused in one line, and `render` of a show using the stub
// printing the type's loss line once on stderr (every loss with --verbose).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli_test_support.hpp"
#include "temp_dir_test.hpp"
#include "test_files.hpp"
#include "zip_archive.hpp"

namespace fs = std::filesystem;
using namespace previs::test;

namespace {

const fs::path source_dir = PREVIS_SOURCE_DIR;
const fs::path demo_venue = source_dir / "venues/demo/venue.json";
const std::string binary = PREVIS_BINARY;

// Capture's stub: one Base geometry, no beam, channels Dimmer1..N.
constexpr const char* kStub = R"(<?xml version="1.0" encoding="UTF-8"?>
<GDTF DataVersion="1.1"><FixtureType Name="Stub" Manufacturer="Generic">
<Geometries><Geometry Name="Base"/></Geometries>
<DMXModes><DMXMode Name="Mode 1" Geometry="Base"><DMXChannels>
<DMXChannel DMXBreak="1" Offset="1" Geometry="Base"><LogicalChannel Attribute="Dimmer1"><ChannelFunction Attribute="Dimmer1" DMXFrom="0/1"/></LogicalChannel></DMXChannel>
<DMXChannel DMXBreak="1" Offset="2" Geometry="Base"><LogicalChannel Attribute="Dimmer2"><ChannelFunction Attribute="Dimmer2" DMXFrom="0/1"/></LogicalChannel></DMXChannel>
</DMXChannels></DMXMode></DMXModes></FixtureType></GDTF>)";

class FixtureCliTest : public TempDirTest {
protected:
    FixtureCliTest() : TempDirTest("previs-fixture-cli-") {}

    fs::path stub() {
        const auto bytes = previs::io::zip_bytes({{"description.xml", kStub}}, "stub.gdtf");
        EXPECT_TRUE(bytes) << bytes.error().message;
        const fs::path file = dir() / "stub.gdtf";
        write_text(file, bytes ? *bytes : "");
        return file;
    }
    Outcome previs(const std::string& args) { return run_binary(binary, args, dir()); }
};

TEST_F(FixtureCliTest, DescribesATypeFileItsModesChannelsAndWheels) {
    write_text(dir() / "own.json", R"({"manufacturer": "Test", "name": "Own",
      "physical": {"pan_range": 540, "tilt_range": 270, "zoom": [12, 30], "luminous_flux": 9000},
      "color": {"wheel": {"name": "Colours", "slots": [{"name": "Red", "color": [1, 0, 0]}]}},
      "modes": [{"name": "Basic", "channels": [
        {"slot": 1, "attribute": "Dimmer"},
        {"slot": 2, "attribute": "Color1", "ranges": [{"dmx": [0, 127], "kind": "slot", "slot": 0},
                                                      {"dmx": [128, 255], "kind": "slot", "slot": 1}]}]}]})");
    const Outcome r = previs("fixture " + quote(dir() / "own.json"));
    EXPECT_EQ(r.status, 0) << r;
    EXPECT_EQ(r.err, "");
    EXPECT_EQ(r.out,
              "Own by Test\n"
              "beam: 12 to 30 degrees, field 12.973 to 32.432 degrees, 9000 lm\n"
              "pan: 540 degrees at 240 degrees/s, tilt: 270 degrees at 200 degrees/s\n"
              "colour mixing: none\n"
              "colour wheel \"Colours\": 2 slots\n"
              "  0 Open\n"
              "  1 Red: colour 1, 0, 0\n"
              "modes (1): \"Basic\" 2 slots\n"
              "mode \"Basic\": 2 slots, 2 channels previs drives\n"
              "  slot 1: Dimmer, default 0\n"
              "    0-255: 0 to 100 %\n"
              "  slot 2: Color1, default 0\n"
              "    0-127: slot 0 Open\n"
              "    128-255: slot 1 Red\n"
              "losses: none\n");
}

TEST_F(FixtureCliTest, AStubGdtfSaysWhatItLacks) {
    const fs::path file = stub();
    const Outcome r = previs("fixture " + quote(file) + " --mode 'Mode 1'");
    EXPECT_EQ(r.status, 0) << r;
    EXPECT_EQ(r.err, "");
    EXPECT_EQ(r.out,
              "Stub by Generic\n"
              "beam: none (the type throws no light)\n"
              "pan: 0 degrees at 240 degrees/s, tilt: 0 degrees at 200 degrees/s\n"
              "colour mixing: none\n"
              "modes (1): \"Mode 1\" 2 slots\n"
              "mode \"Mode 1\": 2 slots, 0 channels previs drives\n"
              "losses (3):\n"
              "  a stub GDTF without beam or attributes: replace it with the manufacturer's file\n"
              "  channels not modelled (2): Dimmer1, Dimmer2\n"
              "  no beam geometry (the fixture throws no light) (1): Stub\n");
}

TEST_F(FixtureCliTest, AModeTheFileLacksOrAFileItCannotReadIsOneLine) {
    const fs::path file = stub();
    const Outcome no_mode = previs("fixture " + quote(file) + " --mode Extended");
    EXPECT_EQ(no_mode.status, 1) << no_mode;
    EXPECT_EQ(no_mode.out, "");
    EXPECT_EQ(no_mode.err, "previs: --mode: " + file.string() + " has no mode \"Extended\" (its modes: \"Mode 1\")\n");
    const Outcome missing = previs("fixture " + quote(dir() / "missing.gdtf"));
    EXPECT_EQ(missing.status, 1) << missing;
    EXPECT_EQ(missing.err, "previs: " + (dir() / "missing.gdtf").string() + ": no such GDTF file\n");
}

// A show of two fixtures of the stub: its loss line once, not once a fixture; all of it with
// --verbose.
TEST_F(FixtureCliTest, RenderPrintsEachTypesLossesOnce) {
    stub();
    const fs::path show = dir() / "show.json";
    write_text(show, R"({"venue": ")" + demo_venue.string() + R"(", "rig": {"fixture_types": {"capture": "stub.gdtf"},
      "fixtures": [{"number": 1, "name": "A", "type": "capture", "address": 1},
                   {"number": 2, "name": "B", "type": "capture", "address": 3}]}})");
    const std::string render = "render " + quote(show) + " --size 64x36 --out " + quote(dir() / "out.png");
    const Outcome brief = previs(render);
    EXPECT_EQ(brief.status, 0) << brief;
    EXPECT_EQ(brief.err,
              "previs: type \"capture\" (stub.gdtf): a stub GDTF without beam or attributes: replace it with the "
              "manufacturer's file; and 2 more (--verbose lists them)\n");
    const Outcome verbose = previs(render + " --verbose");
    EXPECT_EQ(verbose.status, 0) << verbose;
    EXPECT_EQ(verbose.err,
              "previs: type \"capture\" (stub.gdtf): 3 kinds of loss:\n"
              "  a stub GDTF without beam or attributes: replace it with the manufacturer's file\n"
              "  channels not modelled (2): Dimmer1, Dimmer2\n"
              "  no beam geometry (the fixture throws no light) (1): Stub\n");
}

}  // namespace
