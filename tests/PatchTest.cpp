// validate_patch: each kind of patch error with its exact message, and valid patches passing.
#include <gtest/gtest.h>

#include "previs/core/rig.hpp"
#include "rig_builders.hpp"

namespace previs {
namespace {

using test::fixture;
using test::make_type;

// Two types: a spot with 16- and 36-slot modes, a wash with a 5-slot mode.
Rig make_rig() {
    Rig rig;
    rig.types.push_back(make_type("Spot", {{"Basic", 16}, {"Extended", 36}}));
    rig.types.push_back(make_type("Wash", {{"RGBW", 5}}));
    return rig;
}

std::string error_of(const Rig& rig) {
    const Result<void> r = validate_patch(rig);
    return r ? std::string("(valid)") : r.error().message;
}

TEST(Patch, ValidPatchPasses) {
    Rig rig = make_rig();
    EXPECT_TRUE(validate_patch(rig).has_value());  // an empty rig
    rig.fixtures.push_back(fixture(1, "Spot 1", "Basic", 1, 1));
    rig.fixtures.push_back(fixture(2, "Spot 2", "Basic", 1, 17));      // adjacent: 1..16, 17..32
    rig.fixtures.push_back(fixture(3, "Spot 3", "Extended", 1, 477));  // ends exactly at 512
    rig.fixtures.push_back(fixture(4, "Wash 1", "RGBW", 2, 1, 1));     // same slots, other universe
    rig.fixtures.push_back(fixture(10, "Wash 2", "RGBW", 1, 33, 1));
    EXPECT_EQ(error_of(rig), "(valid)");
}

TEST(Patch, DuplicateFixtureNumber) {
    Rig rig = make_rig();
    rig.fixtures.push_back(fixture(7, "Spot 1", "Basic", 1, 1));
    rig.fixtures.push_back(fixture(8, "Spot 2", "Basic", 1, 17));
    rig.fixtures.push_back(fixture(7, "Wash 1", "RGBW", 2, 1, 1));
    EXPECT_EQ(error_of(rig), "fixture 7 \"Wash 1\": duplicate fixture number, also used by \"Spot 1\"");
}

TEST(Patch, UnknownMode) {
    Rig rig = make_rig();
    rig.fixtures.push_back(fixture(1, "Spot 1", "Standard", 1, 1));
    EXPECT_EQ(error_of(rig),
              "fixture 1 \"Spot 1\": unknown mode \"Standard\" for type \"Spot\" (modes: \"Basic\", "
              "\"Extended\")");
    rig.fixtures[0].mode = "Basic";
    rig.fixtures[0].type = 1;  // a mode of another type does not count
    EXPECT_EQ(error_of(rig), "fixture 1 \"Spot 1\": unknown mode \"Basic\" for type \"Wash\" (modes: \"RGBW\")");
}

TEST(Patch, UnknownType) {
    Rig rig = make_rig();
    rig.fixtures.push_back(fixture(5, "Odd", "Basic", 1, 1, 2));
    EXPECT_EQ(error_of(rig), "fixture 5 \"Odd\": unknown type index 2 (the rig has 2 types)");
}

TEST(Patch, UniverseBelowOne) {
    Rig rig = make_rig();
    rig.fixtures.push_back(fixture(2, "Spot 2", "Basic", 0, 1));
    EXPECT_EQ(error_of(rig), "fixture 2 \"Spot 2\": universe 0 is below 1");
    rig.fixtures[0].universe = -3;
    EXPECT_EQ(error_of(rig), "fixture 2 \"Spot 2\": universe -3 is below 1");
}

TEST(Patch, AddressOutsideTheUniverse) {
    Rig rig = make_rig();
    rig.fixtures.push_back(fixture(2, "Spot 2", "Basic", 1, 0));
    EXPECT_EQ(error_of(rig), "fixture 2 \"Spot 2\": address 0 is outside 1..512");
    rig.fixtures[0].address = 513;
    EXPECT_EQ(error_of(rig), "fixture 2 \"Spot 2\": address 513 is outside 1..512");
}

TEST(Patch, FootprintPastSlot512) {
    Rig rig = make_rig();
    rig.fixtures.push_back(fixture(12, "Spot 3", "Extended", 1, 505));
    EXPECT_EQ(error_of(rig), "fixture 12 \"Spot 3\": footprint 505..540 ends past slot 512");
    rig.fixtures[0].address = 478;  // one slot over
    EXPECT_EQ(error_of(rig), "fixture 12 \"Spot 3\": footprint 478..513 ends past slot 512");
    rig.fixtures[0].address = 477;
    EXPECT_EQ(error_of(rig), "(valid)");
}

TEST(Patch, OverlapNamesTheOverlappingSlots) {
    Rig rig = make_rig();
    rig.fixtures.push_back(fixture(3, "A", "Basic", 1, 9));   // 9..24
    rig.fixtures.push_back(fixture(4, "B", "Basic", 1, 20));  // 20..35
    EXPECT_EQ(error_of(rig), "fixtures 3 \"A\" and 4 \"B\" overlap in universe 1 at slots 20..24");

    rig.fixtures[1].address = 1;  // 1..16, the other side
    EXPECT_EQ(error_of(rig), "fixtures 3 \"A\" and 4 \"B\" overlap in universe 1 at slots 9..16");

    rig.fixtures[1] = fixture(4, "B", "RGBW", 1, 12, 1);  // inside A: 12..16
    EXPECT_EQ(error_of(rig), "fixtures 3 \"A\" and 4 \"B\" overlap in universe 1 at slots 12..16");

    rig.fixtures[1] = fixture(4, "B", "RGBW", 1, 24, 1);  // a single slot
    EXPECT_EQ(error_of(rig), "fixtures 3 \"A\" and 4 \"B\" overlap in universe 1 at slots 24..24");

    rig.fixtures[1].universe = 3;
    rig.fixtures.push_back(fixture(9, "C", "Extended", 3, 1));  // overlaps B, not A
    EXPECT_EQ(error_of(rig), "fixtures 4 \"B\" and 9 \"C\" overlap in universe 3 at slots 24..28");
}

// The fixture a clash names is the earliest in the rig among those it overlaps, not the one at the
// lowest slot: 5..20 meets A (rig first, slots 17..32) and B (slots 1..16).
TEST(Patch, AnOverlapNamesTheEarliestFixtureInRigOrder) {
    Rig rig = make_rig();
    rig.fixtures.push_back(fixture(1, "A", "Basic", 1, 17));
    rig.fixtures.push_back(fixture(2, "B", "Basic", 1, 1));
    rig.fixtures.push_back(fixture(3, "C", "Basic", 1, 5));
    EXPECT_EQ(error_of(rig), "fixtures 1 \"A\" and 3 \"C\" overlap in universe 1 at slots 17..20");
    rig.fixtures[0].address = 33;  // now only B is met, reaching in from below
    EXPECT_EQ(error_of(rig), "fixtures 2 \"B\" and 3 \"C\" overlap in universe 1 at slots 5..16");
    rig.fixtures[2].address = 49;  // 49..64, after A's 33..48
    EXPECT_EQ(error_of(rig), "(valid)");
    rig.fixtures.push_back(fixture(4, "D", "RGBW", 1, 48, 1));  // A's last slot
    EXPECT_EQ(error_of(rig), "fixtures 1 \"A\" and 4 \"D\" overlap in universe 1 at slots 48..48");
}

TEST(Patch, ReportsTheFirstProblemInRigOrder) {
    Rig rig = make_rig();
    rig.fixtures.push_back(fixture(1, "A", "Basic", 1, 1));
    rig.fixtures.push_back(fixture(2, "B", "Basic", 1, 10));   // overlaps A
    rig.fixtures.push_back(fixture(2, "C", "Basic", 0, 100));  // duplicate and bad universe
    EXPECT_EQ(error_of(rig), "fixtures 1 \"A\" and 2 \"B\" overlap in universe 1 at slots 10..16");
    rig.fixtures[1].address = 17;
    EXPECT_EQ(error_of(rig), "fixture 2 \"C\": duplicate fixture number, also used by \"B\"");
    rig.fixtures[2].number = 3;
    EXPECT_EQ(error_of(rig), "fixture 3 \"C\": universe 0 is below 1");
}

}  // namespace
}  // namespace previs
