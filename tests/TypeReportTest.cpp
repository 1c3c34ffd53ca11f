// What previs makes of a fixture type, in words (core/type_report.hpp): a type built here
// described line by line, and a show's import losses one line a type or in full.
#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include <string>
#include <vector>

#include "previs/core/show.hpp"
#include "previs/core/type_report.hpp"

namespace previs {
namespace {

FixtureType spot() {
    FixtureType t;
    t.manufacturer = "Test";
    t.name = "Spot";
    t.zoom_min_deg = 10.0f;
    t.zoom_max_deg = 30.0f;
    t.luminous_flux_lm = 12000.0f;
    t.cmy = true;
    t.color_wheel = Wheel{"Colours",
                          {WheelSlot{"Open", "", glm::vec3(1.0f), 0, false},
                           WheelSlot{"Red", "", glm::vec3(1.0f, 0.0f, 0.0f), 0, false}}};
    DmxMode m{"Basic", 4, {}};
    m.channels.push_back({Attribute::Pan, 0, 1, 32768, {{0, 65535, RangeKind::linear, -270.0f, 270.0f, 0}}});
    m.channels.push_back({Attribute::Dimmer, 2, std::nullopt, 0, {{0, 255, RangeKind::linear, 0.0f, 1.0f, 0}}});
    m.channels.push_back({Attribute::Color1,
                          3,
                          std::nullopt,
                          0,
                          {{0, 9, RangeKind::slot, 0, 0, 0},
                           {10, 19, RangeKind::slot, 0, 0, 1},
                           {128, 255, RangeKind::spin, 1.0f, 10.0f, 0}}});
    t.modes.push_back(m);
    t.modes.push_back(DmxMode{"Dimmer only", 1, {m.channels[1]}});
    t.modes.back().channels[0].coarse = 0;
    t.import_losses = {"channels not modelled (1): Control1"};
    return t;
}

TEST(TypeReport, DescribesTheBeamWheelsModesChannelsAndLosses) {
    const FixtureType t = spot();
    EXPECT_EQ(describe_type(t, &t.modes[0]),
              (std::vector<std::string>{
                  "Spot by Test",
                  "beam: 10 to 30 degrees, field 10.811 to 32.432 degrees, 12000 lm",
                  "pan: 540 degrees at 240 degrees/s, tilt: 270 degrees at 200 degrees/s",
                  "colour mixing: CMY",
                  "colour wheel \"Colours\": 2 slots",
                  "  0 Open",
                  "  1 Red: colour 1, 0, 0",
                  "modes (2): \"Basic\" 4 slots, \"Dimmer only\" 1 slot",
                  "mode \"Basic\": 4 slots, 3 channels previs drives",
                  "  slot 1 (fine 2): Pan, default 32768",
                  "    0-65535: -270 to 270 degrees",
                  "  slot 3: Dimmer, default 0",
                  "    0-255: 0 to 100 %",
                  "  slot 4: Color1, default 0",
                  "    0-9: slot 0 Open",
                  "    10-19: slot 1 Red",
                  "    128-255: spin 1 to 10 rpm",
                  "losses (1):",
                  "  channels not modelled (1): Control1",
              }));
    // Without a mode, every mode's channels; a type that throws no light says so; a CTO channel
    // brings the CTO's warmest.
    FixtureType dark = t;
    dark.cto_kelvin_min = 2700.0f;
    dark.modes[1].footprint = 2;
    dark.modes[1].channels.push_back(
        {Attribute::CTO, 1, std::nullopt, 0, {{0, 255, RangeKind::linear, 0.0f, 1.0f, 0}}});
    dark.luminous_flux_lm = 0.0f;
    dark.import_losses.clear();
    const std::vector<std::string> all = describe_type(dark);
    ASSERT_EQ(all.size(), 23u);
    EXPECT_EQ(all[1], "beam: none (the type throws no light)");
    EXPECT_EQ(all[3], "colour mixing: CMY, full CTO 2700 K");
    EXPECT_EQ(all[17], "mode \"Dimmer only\": 2 slots, 2 channels previs drives");
    EXPECT_EQ(all[18], "  slot 1: Dimmer, default 0");
    EXPECT_EQ(all[20], "  slot 2: CTO, default 0");
    EXPECT_EQ(all[21], "    0-255: CTO 0 to 100 %");
    EXPECT_EQ(all[22], "losses: none");
    // A type of cells lists each: its place and beam direction in the head's frame, its share.
    FixtureType bar = t;
    bar.cells = {
        {"Pixel 1", {-0.25f, 0.0f, 0.0f}, glm::mat3(1.0f), 0.5f},
        {"Pixel 2", {0.25f, 0.0f, 0.0f}, glm::mat3(glm::vec3(1, 0, 0), glm::vec3(0, 0, 1), glm::vec3(0, -1, 0)), 0.5f}};
    const std::vector<std::string> cells = describe_type(bar, &bar.modes[0]);
    ASSERT_GE(cells.size(), 5u);
    EXPECT_EQ(cells[2], "cells: 2");
    EXPECT_EQ(cells[3], "  cell 1 \"Pixel 1\": at -0.25, 0, 0 m, beam towards 0, 0, -1, 50 % of the flux");
    EXPECT_EQ(cells[4], "  cell 2 \"Pixel 2\": at 0.25, 0, 0 m, beam towards 0, 1, 0, 50 % of the flux");
}

TEST(TypeReport, ImportLossesOneLineATypeOrInFull) {
    Show show;
    show.rig.types = {FixtureType{}, spot(), spot()};
    show.rig.types[0].name = "Own";
    show.rig.types[2].import_losses.push_back("virtual channels (no DMX offset) (1): Pan");
    show.type_refs = {{"own", "own.json"}, {"Spot", "spots/spot.gdtf"}, {"Spot 2", "spot2.qxf"}};
    EXPECT_EQ(import_loss_report(show, false),
              (std::vector<std::string>{
                  "type \"Spot\" (spots/spot.gdtf): channels not modelled (1): Control1",
                  "type \"Spot 2\" (spot2.qxf): channels not modelled (1): Control1; and 1 more (--verbose lists them)",
              }));
    EXPECT_EQ(import_loss_report(show, true), (std::vector<std::string>{
                                                  "type \"Spot\" (spots/spot.gdtf): 1 kind of loss:",
                                                  "  channels not modelled (1): Control1",
                                                  "type \"Spot 2\" (spot2.qxf): 2 kinds of loss:",
                                                  "  channels not modelled (1): Control1",
                                                  "  virtual channels (no DMX offset) (1): Pan",
                                              }));
}

}  // namespace
}  // namespace previs
