// Multi-cell fixtures in the model: a pixel bar's per-cell channels decode into its cells' levels
// and colours (a master dimmer multiplying them) and encode back, the cells fade as one
// parameter, each cell makes one spot at its place and direction with its share of the flux,
// the rig's light count sums the cells, and "N.k" selects a fixture's cell k. Literal frames in,
// literal values out. Needs no GL.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "previs/core/cell_spots.hpp"
#include "previs/core/dmx.hpp"
#include "previs/core/fixture_numbers.hpp"
#include "previs/core/fixture_spot.hpp"
#include "previs/core/light_count.hpp"
#include "previs/core/param.hpp"
#include "previs/core/projector.hpp"
#include "previs/core/show.hpp"
#include "previs/core/transform.hpp"
#include "rig_builders.hpp"

namespace previs {
namespace {

DmxChannel level_channel(Attribute a, int offset, std::optional<int> cell) {
    DmxChannel c;
    c.attribute = a;
    c.coarse = offset;
    c.ranges = {{0, 255, RangeKind::linear, 0, 1, 0}};
    c.cell = cell;
    return c;
}

// Four cells 0.2 m apart along X, the outer two turned 30 degrees about Y towards the middle; a master
// dimmer, then RGB a cell (13 slots).
void expect_near(glm::vec3 actual, glm::vec3 expected) {
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(actual[i], expected[i], 1e-5f) << "component " << i;
}

FixtureType four_cell_bar() {
    FixtureType t;
    t.name = "Bar";
    t.dimmer_curve = DimmerCurve::linear;
    t.luminous_flux_lm = 8000.0f;
    t.zoom_min_deg = t.zoom_max_deg = 20.0f;
    for (int k = 0; k < 4; ++k) {
        FixtureCell cell;
        cell.name = "Pixel " + std::to_string(k + 1);
        cell.position = {-0.3f + 0.2f * float(k), 0.0f, -0.05f};
        const float out = k == 0 ? -30.0f : k == 3 ? 30.0f : 0.0f;
        cell.orientation = euler_rotation({0.0f, out, 0.0f});
        cell.flux_share = k < 2 ? 0.3f : 0.2f;
        t.cells.push_back(cell);
    }
    DmxMode mode{"13ch", 13, {level_channel(Attribute::Dimmer, 0, std::nullopt)}};
    for (int k = 0; k < 4; ++k)
        for (int c = 0; c < 3; ++c)
            mode.channels.push_back(level_channel(std::array{Attribute::ColorAdd_R, Attribute::ColorAdd_G,
                                                             Attribute::ColorAdd_B}[std::size_t(c)],
                                                  1 + 3 * k + c, k));
    t.modes.push_back(mode);
    return t;
}

TEST(Cells, PerCellChannelsDecodeIntoTheCellsAndTheMasterStaysTheFixtures) {
    const FixtureType t = four_cell_bar();
    const std::vector<std::uint8_t> frame{204, 255, 0, 0, 0, 255, 0, 0, 0, 0, 255, 255, 255};
    const FixtureState s = decode(t, t.modes[0], frame);
    EXPECT_FLOAT_EQ(s.dimmer, 0.8f);
    EXPECT_EQ(s.color, glm::vec3(1.0f));  // no colour channel of the whole fixture
    ASSERT_EQ(s.cells.size(), 4u);
    EXPECT_EQ(s.cells[0], (CellState{1.0f, {1, 0, 0}}));
    EXPECT_EQ(s.cells[1], (CellState{1.0f, {0, 1, 0}}));
    EXPECT_EQ(s.cells[2], (CellState{1.0f, {0, 0, 0}}));
    EXPECT_EQ(s.cells[3], (CellState{1.0f, {1, 1, 1}}));
    EXPECT_EQ(mode_params(t.modes[0]), param_bit(Param::Dimmer) | param_bit(Param::Cells));
}

TEST(Cells, EncodeWritesEachCellsChannels) {
    const FixtureType t = four_cell_bar();
    FixtureState s;
    s.dimmer = 1.0f;
    s.cells = {{1, {1, 0, 0}}, {1, {0, 0.2f, 0}}, {1, {0, 0, 1}}, {1, {1, 1, 1}}};
    std::vector<std::uint8_t> frame(13, 7);
    encode(t, t.modes[0], s, param_bit(Param::Cells), frame);
    EXPECT_EQ(frame, (std::vector<std::uint8_t>{7, 255, 0, 0, 0, 51, 0, 0, 0, 255, 255, 255, 255}));
    encode(t, t.modes[0], s, param_bit(Param::Dimmer), frame);
    EXPECT_EQ(frame[0], 255);
    EXPECT_EQ(decode(t, t.modes[0], frame).cells, s.cells);
}

TEST(Cells, FadeCellByCell) {
    FixtureState from, to, out;
    from.cells = {{0, {1, 1, 1}}, {1, {1, 0, 0}}};
    to.cells = {{1, {0, 0, 1}}, {0, {1, 0, 0}}};
    out = from;
    blend_param(Param::Cells, to, 0.25f, out);
    EXPECT_EQ(out.cells[0], (CellState{0.25f, {0.75f, 0.75f, 1}}));
    EXPECT_EQ(out.cells[1], (CellState{0.75f, {1, 0, 0}}));
    EXPECT_FALSE(same_param(Param::Cells, from, to));
    copy_param(Param::Cells, to, out);
    EXPECT_EQ(out.cells, to.cells);
}

TEST(Cells, OneSpotACellAtItsPlaceAndDirection) {
    const FixtureType t = four_cell_bar();
    Fixture f;
    f.name = "Bar";
    f.position = {1.0f, 2.0f, 5.0f};
    FixtureState s = decode(t, t.modes[0], std::vector<std::uint8_t>{255, 255, 0, 0, 0, 255, 0, 0, 0, 0, 0, 0, 0});
    s.zoom_deg = 20.0f;
    const Spot whole = fixture_spot(f, t, s, 0.0, 0.0, [](const std::string&) { return std::size_t(0); });
    std::vector<Spot> spots;
    append_cell_spots(whole, f, t, s, spots);
    ASSERT_EQ(spots.size(), 4u);
    EXPECT_EQ(spots[0].name, "Bar.1");
    expect_near(spots[0].position, {0.7f, 2.0f, 4.95f});
    expect_near(spots[3].position, {1.3f, 2.0f, 4.95f});
    EXPECT_FLOAT_EQ(spots[0].candela, whole.candela * 0.3f);
    EXPECT_FLOAT_EQ(spots[3].candela, whole.candela * 0.2f);
    EXPECT_EQ(spots[0].color, glm::vec3(1, 0, 0));
    EXPECT_EQ(spots[2].color, glm::vec3(0, 0, 0));
    // The first cell's -Z turned -30 degrees about Y: (sin 30, 0, -cos 30); the last's mirrored.
    const glm::vec3 d0 = make_projector(spots[0], 1.0f, {}).direction;
    EXPECT_NEAR(d0.x, 0.5f, 1e-6f);
    EXPECT_NEAR(d0.z, -0.8660254f, 1e-6f);
    EXPECT_NEAR(make_projector(spots[3], 1.0f, {}).direction.x, -0.5f, 1e-6f);
    EXPECT_EQ(make_projector(spots[1], 1.0f, {}).direction, glm::vec3(0, 0, -1));

    // Pan 90 turns the bar and its cells: the first cell goes from -X to -Y of the pivot.
    s.pan_deg = 90.0f;
    spots.clear();
    append_cell_spots(fixture_spot(f, t, s, 0.0, 0.0, [](const std::string&) { return std::size_t(0); }), f, t, s,
                      spots);
    expect_near(spots[0].position, {1.0f, 1.7f, 4.95f});
    // One body for the bar.
    EXPECT_EQ(spots[0].body_size, whole.body_size);
    EXPECT_EQ(spots[1].body_size, glm::vec3(0.0f));
}

TEST(Cells, TheLightCountSumsTheCellsAndFrameSpotsGivesThem) {
    Show show;
    show.gobos.push_back({"open", Image{}});
    show.rig.types = {four_cell_bar(), test::dimmer_type()};
    show.rig.fixtures = {test::fixture(1, "Bar 1", "13ch", 1, 1, 0), test::fixture(2, "D", "1ch", 1, 14, 1),
                         test::fixture(3, "Bar 2", "13ch", 1, 15, 0)};
    show.fixture_states.resize(3);
    EXPECT_EQ(light_count(show.rig), 9u);
    const std::vector<Spot> spots = frame_spots(show, 0.0, 0.0);
    ASSERT_EQ(spots.size(), 9u);
    EXPECT_EQ(spots[3].name, "Bar 1.4");
    EXPECT_EQ(spots[4].name, "D");
    EXPECT_EQ(spots[8].name, "Bar 2.4");
}

TEST(Cells, NDotKSelectsACell) {
    Rig rig;
    rig.types = {four_cell_bar(), test::dimmer_type()};
    rig.fixtures = {test::fixture(101, "Bar", "13ch", 1, 1, 0), test::fixture(102, "D", "1ch", 1, 14, 1)};
    EXPECT_EQ(*select_cells(rig, "101.2, 102"), (std::vector<CellRef>{{0, std::size_t(1)}, {1, std::nullopt}}));
    EXPECT_EQ(*select_cells(rig, "101.2-4, 101"),
              (std::vector<CellRef>{{0, std::nullopt}, {0, std::size_t(1)}, {0, std::size_t(2)}, {0, std::size_t(3)}}));
    EXPECT_EQ(*select_numbered(rig, "101.3"), std::vector<std::size_t>{0});
    EXPECT_EQ(select_cells(rig, "101.5").error().message, "fixture 101 has no cell 5 (cells 1-4)");
    EXPECT_EQ(select_cells(rig, "102.1").error().message, "fixture 102 has no cells");
    EXPECT_EQ(select_cells(rig, "103.1").error().message, "no fixture 103 in the rig");
    EXPECT_EQ(select_cells(rig, "101.0").error().message,
              "\"101.0\" is not a list of fixture numbers such as \"101-104, 201\"");
    EXPECT_EQ(select_cells(rig, "101.x").error().message,
              "\"101.x\" is not a list of fixture numbers such as \"101-104, 201\"");
}

}  // namespace
}  // namespace previs
