// Building the rig through previs::core's rig edits: the numbers and DMX addresses added fixtures
// take, every conflict refused with its exact message, repatching a selection, deleting, hanging
// on a truss at an exact spacing, the mounting presets, and cue lists following the fixtures.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <memory>

#include "previs/core/fixture_spot.hpp"
#include "previs/core/cue_edit.hpp"
#include "previs/core/rig_edit.hpp"
#include "previs/core/transform.hpp"
#include "rig_builders.hpp"

namespace previs {
namespace {

using test::fixture;
using test::make_type;

// A spot (16 or 36 slots) and a wash (5 slots); 101 at 1.1-16 and 102 at 1.33-48: a gap at 17-32.
Rig make_rig() {
    Rig rig;
    rig.types.push_back(make_type("Spot 16 (modelled on a 16-channel spot)", {{"Basic", 16}, {"Extended", 36}}));
    rig.types.push_back(make_type("Wash", {{"RGBW", 5}}));
    rig.fixtures.push_back(fixture(101, "Key", "Basic", 1, 1));
    rig.fixtures.push_back(fixture(102, "Fill", "Basic", 1, 33));
    return rig;
}

std::string error_of(const Result<RigEdit>& r) { return r ? std::string("(valid)") : r.error().message; }

// Number, name, universe and address of each fixture, e.g. "103 Spot 16 1 @1.17".
std::vector<std::string> patch_of(const std::vector<Fixture>& fixtures) {
    std::vector<std::string> out;
    for (const Fixture& f : fixtures)
        out.push_back(std::to_string(f.number) + " " + f.name + " @" + std::to_string(f.universe) + "." +
                      std::to_string(f.address));
    return out;
}

TEST(RigEdit, AddTakesTheNextNumbersAndTheFirstGaps) {
    const Rig rig = make_rig();
    const auto edit = plan_add(rig, {.type = 0, .mode = "", .count = 3});
    ASSERT_TRUE(edit) << edit.error().message;
    // After the highest number; the first gap (17-32), then after 102's 33-48.
    EXPECT_EQ(patch_of(edit->fixtures),
              (std::vector<std::string>{"101 Key @1.1", "102 Fill @1.33", "103 Spot 16 1 @1.17", "104 Spot 16 2 @1.49",
                                        "105 Spot 16 3 @1.65"}));
    EXPECT_EQ(edit->previous, (FixtureMapping{0, 1, std::nullopt, std::nullopt, std::nullopt}));
    EXPECT_EQ(edit->fixtures[2].mode, "Basic");  // the type's first mode
    EXPECT_EQ(edit->fixtures[2].type, 0u);
}

TEST(RigEdit, AddNamesCountOnAndFixturesStandInARow) {
    Rig rig = make_rig();
    rig.fixtures.push_back(fixture(110, "Wash 4", "RGBW", 2, 1, 1));
    rig.fixtures.push_back(fixture(111, "Wash 4b", "RGBW", 2, 6, 1));  // not "Wash <n>"
    const auto edit = plan_add(
        rig, {.type = 1, .mode = "RGBW", .count = 3, .universe = 2, .position = {0.0f, 2.0f, 6.0f}, .spacing_m = 0.5f});
    ASSERT_TRUE(edit) << edit.error().message;
    EXPECT_EQ(patch_of({edit->fixtures.begin() + 4, edit->fixtures.end()}),
              (std::vector<std::string>{"112 Wash 5 @2.11", "113 Wash 6 @2.16", "114 Wash 7 @2.21"}));
    EXPECT_EQ(edit->fixtures[4].position, glm::vec3(-0.5f, 2.0f, 6.0f));
    EXPECT_EQ(edit->fixtures[5].position, glm::vec3(0.0f, 2.0f, 6.0f));
    EXPECT_EQ(edit->fixtures[6].position, glm::vec3(0.5f, 2.0f, 6.0f));
}

TEST(RigEdit, AddSpillsIntoTheNextUniverse) {
    Rig rig = make_rig();
    rig.types.push_back(make_type("Big", {{"500", 500}}));
    rig.fixtures = {fixture(1, "Big 1", "500", 1, 1, 2), fixture(2, "Big 2", "500", 2, 1, 2)};
    // Universe 1 has 501-512 free (12 slots), universe 2 too: a 16-slot spot goes to universe 3.
    const auto edit = plan_add(rig, {.type = 0, .mode = "Basic", .count = 2});
    ASSERT_TRUE(edit) << edit.error().message;
    EXPECT_EQ(patch_of({edit->fixtures.begin() + 2, edit->fixtures.end()}),
              (std::vector<std::string>{"3 Spot 16 1 @3.1", "4 Spot 16 2 @3.17"}));
    // 5-slot washes fit in the last 12 slots: two in universe 1, the third spills into 2.
    const auto washes = plan_add(rig, {.type = 1, .mode = "RGBW", .count = 3});
    ASSERT_TRUE(washes) << washes.error().message;
    EXPECT_EQ(patch_of({washes->fixtures.begin() + 2, washes->fixtures.end()}),
              (std::vector<std::string>{"3 Wash 1 @1.501", "4 Wash 2 @1.506", "5 Wash 3 @2.501"}));
}

TEST(RigEdit, AddAtTypedNumbersAndAddresses) {
    const Rig rig = make_rig();
    const auto edit =
        plan_add(rig,
                 {.type = 0, .mode = "Extended", .count = 2, .first_number = 301, .universe = 3, .first_address = 100});
    ASSERT_TRUE(edit) << edit.error().message;
    EXPECT_EQ(patch_of({edit->fixtures.begin() + 2, edit->fixtures.end()}),
              (std::vector<std::string>{"301 Spot 16 1 @3.100", "302 Spot 16 2 @3.136"}));
    EXPECT_EQ(edit->fixtures[2].mode, "Extended");
}

TEST(RigEdit, AddConflictsAreRefusedWithTheirMessage) {
    const Rig rig = make_rig();
    const Rig before = rig;
    EXPECT_EQ(error_of(plan_add(rig, {.type = 0, .count = 2, .first_number = 100})),
              "fixture 101 \"Spot 16 2\": duplicate fixture number, also used by \"Key\"");
    EXPECT_EQ(error_of(plan_add(rig, {.type = 0, .count = 1, .first_address = 10})),
              "fixtures 101 \"Key\" and 103 \"Spot 16 1\" overlap in universe 1 at slots 10..16");
    EXPECT_EQ(error_of(plan_add(rig, {.type = 0, .count = 2, .first_address = 490})),
              "fixture 104 \"Spot 16 2\": footprint 506..521 ends past slot 512");
    EXPECT_EQ(error_of(plan_add(rig, {.type = 0, .mode = "Huge"})),
              "fixture 103 \"Spot 16 1\": unknown mode \"Huge\" for type \"Spot 16 (modelled on a 16-channel "
              "spot)\" (modes: \"Basic\", \"Extended\")");
    EXPECT_EQ(error_of(plan_add(rig, {.type = 0, .count = 2, .first_number = 999999})),
              "fixture 1000000 \"Spot 16 2\": number 1000000 is outside 1..999999");
    EXPECT_EQ(error_of(plan_add(rig, {.type = 0, .count = 0})), "count 0 is outside 1..1000");
    EXPECT_EQ(error_of(plan_add(rig, {.type = 0, .count = 1001})), "count 1001 is outside 1..1000");
    EXPECT_EQ(error_of(plan_add(rig, {.type = 0, .universe = 0})), "universe 0 is outside 1..63999");
    EXPECT_EQ(rig, before);
}

TEST(RigEdit, ApplyKeepsLooksAndGivesNewFixturesTheirHomeState) {
    Show show;
    show.rig = make_rig();
    FixtureState lit;
    lit.dimmer = 0.75f;
    lit.pan_deg = 30.0f;
    show.fixture_states = {lit, FixtureState{}};
    const auto edit = plan_add(show.rig, {.type = 1, .mode = "RGBW"});
    ASSERT_TRUE(edit);
    const FixtureMapping previous = apply_rig_edit(show, *edit);
    EXPECT_EQ(previous, (FixtureMapping{0, 1, std::nullopt}));
    ASSERT_EQ(show.rig.fixtures.size(), 3u);
    EXPECT_EQ(show.rig.fixtures[2].name, "Wash 1");
    ASSERT_EQ(show.fixture_states.size(), 3u);
    EXPECT_EQ(show.fixture_states[0], lit);
    EXPECT_EQ(show.fixture_states[2], home_state(show.rig.types[1], show.rig.types[1].modes[0]));
    EXPECT_EQ(show.fixture_states[2].zoom_deg, show.rig.types[1].zoom_min_deg);  // no Zoom channel
}

TEST(RigEdit, RepatchASelection) {
    Rig rig = make_rig();
    rig.fixtures.push_back(fixture(103, "Back", "Basic", 1, 49));
    const std::vector<std::size_t> selection{2, 0};  // taken in rig order: 101, then 103
    const auto moved = plan_patch(rig, selection, {.universe = 2, .address = 200});
    ASSERT_TRUE(moved) << moved.error().message;
    EXPECT_EQ(patch_of(moved->fixtures),
              (std::vector<std::string>{"101 Key @2.200", "102 Fill @1.33", "103 Back @2.216"}));
    EXPECT_EQ(moved->previous, (FixtureMapping{0, 1, 2}));

    const auto renumbered = plan_patch(rig, selection, {.number = 501, .name = "Side"});
    ASSERT_TRUE(renumbered) << renumbered.error().message;
    EXPECT_EQ(patch_of(renumbered->fixtures),
              (std::vector<std::string>{"501 Side 1 @1.1", "102 Fill @1.33", "502 Side 2 @1.49"}));
    const std::vector<std::size_t> one{1};
    const auto renamed = plan_patch(rig, one, {.name = "Special"});
    ASSERT_TRUE(renamed);
    EXPECT_EQ(renamed->fixtures[1].name, "Special");

    // A mode of the same type keeps the fixture; another type makes it new, in its first mode.
    const std::vector<std::size_t> back{2};
    const auto extended = plan_patch(rig, back, {.mode = "Extended"});
    ASSERT_TRUE(extended) << extended.error().message;
    EXPECT_EQ(extended->fixtures[2].mode, "Extended");
    EXPECT_EQ(extended->previous, (FixtureMapping{0, 1, 2}));
    const auto wash = plan_patch(rig, one, {.type = 1});
    ASSERT_TRUE(wash) << wash.error().message;
    EXPECT_EQ(wash->fixtures[1].type, 1u);
    EXPECT_EQ(wash->fixtures[1].mode, "RGBW");
    EXPECT_EQ(wash->previous, (FixtureMapping{0, std::nullopt, 2}));
}

TEST(RigEdit, RepatchConflictsAreRefusedWithTheirMessage) {
    Rig rig = make_rig();
    rig.fixtures.push_back(fixture(103, "Back", "Basic", 1, 49));
    const Rig before = rig;
    const std::vector<std::size_t> key{0}, both{0, 2};
    // 33 + 16: Extended's 36 slots from 1 reach into Fill's 33-48.
    EXPECT_EQ(error_of(plan_patch(rig, key, {.mode = "Extended"})),
              "fixtures 101 \"Key\" and 102 \"Fill\" overlap in universe 1 at slots 33..36");
    EXPECT_EQ(error_of(plan_patch(rig, key, {.mode = "Dim"})),
              "fixture 101 \"Key\": unknown mode \"Dim\" for type \"Spot 16 (modelled on a 16-channel spot)\" "
              "(modes: \"Basic\", \"Extended\")");
    EXPECT_EQ(error_of(plan_patch(rig, both, {.address = 20})),
              "fixtures 101 \"Key\" and 102 \"Fill\" overlap in universe 1 at slots 33..35");
    EXPECT_EQ(error_of(plan_patch(rig, key, {.address = 0})), "fixture 101 \"Key\": address 0 is outside 1..512");
    EXPECT_EQ(error_of(plan_patch(rig, key, {.universe = 64000})),
              "fixture 101 \"Key\": universe 64000 is above 63999");
    EXPECT_EQ(error_of(plan_patch(rig, key, {.number = 102})),
              "fixture 102 \"Fill\": duplicate fixture number, also used by \"Key\"");
    EXPECT_EQ(error_of(plan_patch(rig, key, {.number = 0})), "fixture 0 \"Key\": number 0 is outside 1..999999");
    EXPECT_EQ(error_of(plan_patch(rig, key, {.name = "Fill"})),
              "fixture 102 \"Fill\": duplicate name, also used by fixture 101");
    EXPECT_EQ(error_of(plan_patch(rig, key, {.name = ""})), "fixture 101 \"\": the name is empty");
    EXPECT_EQ(rig, before);
}

TEST(RigEdit, DeleteAndTheCueListFollows) {
    Rig rig = make_rig();
    rig.fixtures.push_back(fixture(103, "Back", "Basic", 1, 49));
    const std::vector<std::size_t> fill{1};
    const RigEdit edit = plan_delete(rig, fill);
    EXPECT_EQ(patch_of(edit.fixtures), (std::vector<std::string>{"101 Key @1.1", "103 Back @1.49"}));
    EXPECT_EQ(edit.previous, (FixtureMapping{0, 2}));

    CueList list;
    Cue cue;
    cue.number = CueNumber::whole(1);
    for (std::size_t f = 0; f < 3; ++f) {
        CueFixture v{f, param_bit(Param::Dimmer), {}};
        v.values.dimmer = 0.25f * float(f + 1);
        cue.fixtures.push_back(v);
    }
    list.cues.push_back(cue);
    remap_cue_fixtures(list, edit.previous);
    ASSERT_EQ(list.cues[0].fixtures.size(), 2u);
    EXPECT_EQ(list.cues[0].fixtures[0].fixture, 0u);
    EXPECT_EQ(list.cues[0].fixtures[0].values.dimmer, 0.25f);
    EXPECT_EQ(list.cues[0].fixtures[1].fixture, 1u);  // Back, 2 before
    EXPECT_EQ(list.cues[0].fixtures[1].values.dimmer, 0.75f);

    // A fixture given another type loses its cue values; added fixtures have none.
    remap_cue_fixtures(list, FixtureMapping{std::nullopt, 1, std::nullopt});
    ASSERT_EQ(list.cues[0].fixtures.size(), 1u);
    EXPECT_EQ(list.cues[0].fixtures[0].fixture, 1u);
    EXPECT_EQ(list.cues[0].fixtures[0].values.dimmer, 0.75f);
}

TEST(RigEdit, HangOnATrussAtAnEvenSpacing) {
    Rig rig = make_rig();
    rig.fixtures.push_back(fixture(103, "Back", "Basic", 1, 49));
    rig.fixtures.push_back(fixture(104, "Side", "Basic", 1, 65));
    const std::vector<std::size_t> all{3, 2, 1, 0};
    // The truss's underside from x = -3 to 3 at z = 6.4: centres at (k + 0.5) / 4 of its length,
    // each base against it, so the lens hangs half the 0.6 m body below.
    const auto hung = plan_hang(rig, all, {-3.0f, -1.5f, 6.4f}, {3.0f, -1.5f, 6.4f});
    ASSERT_TRUE(hung) << hung.error().message;
    const float lens_z = 6.4f - 0.3f;
    EXPECT_EQ(hung->fixtures[0].position, glm::vec3(-2.25f, -1.5f, lens_z));
    EXPECT_EQ(hung->fixtures[1].position, glm::vec3(-0.75f, -1.5f, lens_z));
    EXPECT_EQ(hung->fixtures[2].position, glm::vec3(0.75f, -1.5f, lens_z));
    EXPECT_EQ(hung->fixtures[3].position, glm::vec3(2.25f, -1.5f, lens_z));
    EXPECT_EQ(hung->previous, (FixtureMapping{0, 1, 2, 3}));

    // At a point: one fixture exactly there, two in a row 0.5 m apart centred on it.
    const std::vector<std::size_t> one{1}, two{0, 1};
    const auto placed = plan_place(rig, one, {1.0f, 2.0f, 6.0f}, 0.5f);
    ASSERT_TRUE(placed);
    EXPECT_EQ(placed->fixtures[1].position, glm::vec3(1.0f, 2.0f, 6.0f - 0.3f));
    const auto row = plan_place(rig, two, {1.0f, 2.0f, 6.0f}, 0.5f);
    ASSERT_TRUE(row);
    EXPECT_EQ(row->fixtures[0].position, glm::vec3(0.75f, 2.0f, 6.0f - 0.3f));
    EXPECT_EQ(row->fixtures[1].position, glm::vec3(1.25f, 2.0f, 6.0f - 0.3f));
}

// A type with its own model: the lens is where its geometry puts the head's frame at pan = tilt
// = 0 (as an MVR's matrix places the GDTF's origin, the base's mount point), and mount_point
// undoes lens_position for any mounting.
TEST(RigEdit, AModelPlacesTheLensByItsGeometry) {
    FixtureType type = make_type("Spot", {{"Basic", 16}});
    EXPECT_EQ(lens_in_base(type), glm::vec3(0.0f, 0.0f, -0.3f));  // half the 0.6 m body
    FixtureModel model;
    model.yoke_in_base = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, -0.05f));
    model.head_in_yoke = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.02f, -0.25f));
    type.model.model = std::make_shared<const FixtureModel>(model);
    EXPECT_EQ(lens_in_base(type), glm::vec3(0.0f, 0.02f, -0.3f));
    // Hung under a truss at z = 6: the lens 0.3 m below; turned 90 degrees about Z, the 0.02 m
    // towards +Y goes to -X.
    const glm::vec3 lens = lens_position(type, {0.0f, 0.0f, 90.0f}, {1.0f, 2.0f, 6.0f});
    EXPECT_NEAR(lens.x, 1.0f - 0.02f, 1e-6f);
    EXPECT_NEAR(lens.y, 2.0f, 1e-6f);
    EXPECT_NEAR(lens.z, 5.7f, 1e-6f);
    for (const glm::vec3 mounting :
         {glm::vec3(0.0f), glm::vec3(180.0f, 0.0f, 0.0f), glm::vec3(30.0f, -60.0f, 125.0f)}) {
        const glm::vec3 back = mount_point(type, mounting, lens_position(type, mounting, {1.0f, 2.0f, 6.0f}));
        EXPECT_NEAR(glm::distance(back, glm::vec3(1.0f, 2.0f, 6.0f)), 0.0f, 1e-6f);
    }
}

// euler_deg gives the angles of a rotation back, in their ranges; at Y = +-90 degrees (gimbal
// lock) the same rotation with X = 0.
TEST(RigEdit, EulerAnglesOfARotation) {
    const auto expect_same_rotation = [](const glm::vec3& angles) {
        SCOPED_TRACE(testing::Message() << angles.x << ", " << angles.y << ", " << angles.z);
        const glm::mat3 r = euler_rotation(angles);
        const glm::mat3 back = euler_rotation(euler_deg(r));
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(glm::distance(back[c], r[c]), 0.0f, 1e-5f);
    };
    EXPECT_EQ(euler_deg(glm::mat3(1.0f)), glm::vec3(0.0f));
    // The MVR's {0,-1,0}{1,0,0}{0,0,1}: local X along world -Y.
    const glm::vec3 turned = euler_deg(glm::mat3(glm::vec3(0, -1, 0), glm::vec3(1, 0, 0), glm::vec3(0, 0, 1)));
    EXPECT_NEAR(turned.x, 0.0f, 1e-5f);
    EXPECT_NEAR(turned.y, 0.0f, 1e-5f);
    EXPECT_NEAR(turned.z, -90.0f, 1e-5f);
    const glm::vec3 standing = euler_deg(euler_rotation({180.0f, 0.0f, 0.0f}));
    EXPECT_NEAR(std::abs(standing.x), 180.0f, 1e-4f);
    const glm::vec3 angles = euler_deg(euler_rotation({30.0f, -60.0f, 125.0f}));
    EXPECT_NEAR(angles.x, 30.0f, 1e-3f);
    EXPECT_NEAR(angles.y, -60.0f, 1e-3f);
    EXPECT_NEAR(angles.z, 125.0f, 1e-3f);
    const glm::vec3 locked = euler_deg(euler_rotation({40.0f, 90.0f, 10.0f}));
    EXPECT_EQ(locked.x, 0.0f);
    EXPECT_NEAR(locked.y, 90.0f, 1e-3f);
    for (const glm::vec3 a :
         {glm::vec3(40, 90, 10), glm::vec3(-70, -90, 200), glm::vec3(170, 45, -170), glm::vec3(0, 0, 180)})
        expect_same_rotation(a);
}

TEST(RigEdit, MountingPresetsAndWhereTheLensGoes) {
    EXPECT_EQ(mounting_deg(Mounting::hung), glm::vec3(0, 0, 0));
    EXPECT_EQ(mounting_deg(Mounting::standing), glm::vec3(180, 0, 0));
    EXPECT_EQ(mounting_deg(Mounting::on_its_side), glm::vec3(90, 0, 0));
    const FixtureType type = make_type("Spot", {{"Basic", 16}});
    const glm::vec3 floor{1.0f, 2.0f, 0.0f};
    // Standing: the base on the floor, the lens 0.3 m above it; on its side: the base towards
    // -Y (as the beam at pan = tilt = 0 goes to +Y), the lens 0.3 m in front of the mount point.
    const glm::vec3 standing = lens_position(type, mounting_deg(Mounting::standing), floor);
    EXPECT_NEAR(standing.x, 1.0f, 1e-6f);
    EXPECT_NEAR(standing.y, 2.0f, 1e-6f);
    EXPECT_NEAR(standing.z, 0.3f, 1e-6f);
    const glm::vec3 side = lens_position(type, mounting_deg(Mounting::on_its_side), floor);
    EXPECT_NEAR(side.x, 1.0f, 1e-6f);
    EXPECT_NEAR(side.y, 2.3f, 1e-6f);
    EXPECT_NEAR(side.z, 0.0f, 1e-6f);

    Rig rig = make_rig();
    const std::vector<std::size_t> both{0, 1};
    const auto mounted = plan_mount(rig, both, mounting_deg(Mounting::standing));
    ASSERT_TRUE(mounted);
    EXPECT_EQ(mounted->fixtures[0].mounting_deg, glm::vec3(180, 0, 0));
    EXPECT_EQ(mounted->fixtures[1].mounting_deg, glm::vec3(180, 0, 0));
    EXPECT_EQ(mounted->fixtures[0].position, rig.fixtures[0].position);  // turned about the lens
    EXPECT_EQ(error_of(plan_mount(rig, both, {800.0f, 0.0f, 0.0f})),
              "fixture 101 \"Key\": mounting [800, 0, 0] is outside -720..720 deg");
}

TEST(RigEdit, MoveByTypedValues) {
    Rig rig = make_rig();
    rig.fixtures[0].position = {0.5f, -1.5f, 6.0f};
    rig.fixtures[1].position = {1.5f, -1.5f, 6.0f};
    const std::vector<std::size_t> both{0, 1};
    const auto moved = plan_move(rig, both, {0.0f, 4.0f, -0.5f});
    ASSERT_TRUE(moved);
    EXPECT_EQ(moved->fixtures[0].position, glm::vec3(0.5f, 2.5f, 5.5f));
    EXPECT_EQ(moved->fixtures[1].position, glm::vec3(1.5f, 2.5f, 5.5f));
    EXPECT_EQ(error_of(plan_move(rig, both, {999.0f, 0.0f, 0.0f})),
              "fixture 102 \"Fill\": position [1000.5, -1.5, 6] is outside -1000..1000 m");
}

TEST(RigEdit, MatchFixturesByNumberAndType) {
    const Rig before = make_rig();
    Rig after = before;
    std::swap(after.fixtures[0], after.fixtures[1]);
    after.fixtures.push_back(fixture(103, "New", "Basic", 2, 1));
    EXPECT_EQ(match_fixtures(before, after), (FixtureMapping{1, 0, std::nullopt}));
    after.fixtures[0].number = 202;                            // renumbered: another fixture now
    after.fixtures[1] = fixture(101, "Key", "RGBW", 1, 1, 1);  // another type
    EXPECT_EQ(match_fixtures(before, after), (FixtureMapping{std::nullopt, std::nullopt, std::nullopt}));
}

}  // namespace
}  // namespace previs
