// FreeSlots: where new fixtures find DMX addresses, the first free run of slots from universe 1
// on, literal places for a rig with gaps and for footprints that take turns.
#include <gtest/gtest.h>

#include <optional>
#include <utility>

#include "previs/core/free_slots.hpp"
#include "previs/core/rig_edit.hpp"
#include "rig_builders.hpp"

namespace previs {
namespace {

using test::fixture;
using test::make_type;
using Place = std::optional<std::pair<int, int>>;

// A 16-slot spot at 1.1 and 1.33 (a gap at 17..32), one at 1.481 (a gap at 49..480), and a wash
// at 2.1 of an unknown mode, which takes no slots.
Rig make_rig() {
    Rig rig;
    rig.types.push_back(make_type("Spot", {{"Basic", 16}}));
    rig.fixtures.push_back(fixture(1, "A", "Basic", 1, 1));
    rig.fixtures.push_back(fixture(2, "B", "Basic", 1, 33));
    rig.fixtures.push_back(fixture(3, "C", "Basic", 1, 481));
    rig.fixtures.push_back(fixture(4, "D", "Unknown", 2, 1));
    return rig;
}

TEST(FreeSlots, FirstGapInAUniverse) {
    const FreeSlots free(make_rig());
    EXPECT_EQ(free.first_gap(1, 16), std::optional(17));
    EXPECT_EQ(free.first_gap(1, 17), std::optional(49));
    EXPECT_EQ(free.first_gap(1, 432), std::optional(49));
    EXPECT_EQ(free.first_gap(1, 433), std::nullopt);
    EXPECT_EQ(free.first_gap(2, 512), std::optional(1));  // the unknown mode took nothing
    EXPECT_EQ(free.first_gap(7, 512), std::optional(1));
    EXPECT_EQ(free.first_gap(7, 513), std::nullopt);
}

TEST(FreeSlots, TakeTheFirstFitFromUniverseOne) {
    FreeSlots free(make_rig());
    EXPECT_EQ(free.take_first_fit(10), Place({1, 17}));   // 17..26
    EXPECT_EQ(free.take_first_fit(10), Place({1, 49}));   // 27..32 is 6 long
    EXPECT_EQ(free.take_first_fit(6), Place({1, 27}));    // the rest of the first gap
    EXPECT_EQ(free.take_first_fit(400), Place({1, 59}));  // 59..458
    EXPECT_EQ(free.take_first_fit(23), Place({2, 1}));    // 459..480 is 22 long
    EXPECT_EQ(free.take_first_fit(22), Place({1, 459}));
    EXPECT_EQ(free.take_first_fit(16), Place({1, 497}));
    EXPECT_EQ(free.take_first_fit(1), Place({2, 24}));  // universe 1 is full
    EXPECT_EQ(free.take_first_fit(512), Place({3, 1}));
    EXPECT_EQ(free.take_first_fit(489), Place({4, 1}));  // 2.25..512 is 488 long
    EXPECT_EQ(free.take_first_fit(488), Place({2, 25}));
    EXPECT_EQ(free.take_first_fit(513), std::nullopt);
}

TEST(FreeSlots, NoRoomPastTheLastUniverse) {
    Rig rig;
    rig.types.push_back(make_type("Dimmer", {{"1ch", 1}}));
    rig.fixtures.push_back(fixture(1, "A", "1ch", kMaxUniverse, 512));
    FreeSlots free(rig);
    // Every universe below kMaxUniverse, whole, then the last one's 511 slots.
    for (int u = 1; u < kMaxUniverse; ++u) ASSERT_EQ(free.take_first_fit(512), Place({u, 1}));
    EXPECT_EQ(free.take_first_fit(512), std::nullopt);
    EXPECT_EQ(free.take_first_fit(511), Place({kMaxUniverse, 1}));
    EXPECT_EQ(free.take_first_fit(1), std::nullopt);
}

}  // namespace
}  // namespace previs
