// Fans and per-fixture focus points for n members, with literal values; and the ordered selection
// resolved on a rig and following rig edits.
#include <gtest/gtest.h>

#include "previs/core/selection.hpp"
#include "previs/core/spread.hpp"

namespace previs {
namespace {

void expect_values(const std::vector<float>& got, const std::vector<float>& want) {
    ASSERT_EQ(got.size(), want.size());
    for (std::size_t i = 0; i < want.size(); ++i) EXPECT_FLOAT_EQ(got[i], want[i]) << i;
}

TEST(Fan, LinearFromTheFirstToTheLast) {
    expect_values(fan_values(5, -30, 30, FanShape::linear), {-30, -15, 0, 15, 30});
    expect_values(fan_values(2, 10, 20, FanShape::linear), {10, 20});
    expect_values(fan_values(1, 10, 20, FanShape::linear), {10});
    expect_values(fan_values(0, 10, 20, FanShape::linear), {});
}

TEST(Fan, FromTheCentreOut) {
    expect_values(fan_values(5, 0, 40, FanShape::centre), {40, 20, 0, 20, 40});
    expect_values(fan_values(4, 0, 60, FanShape::centre), {60, 20, 20, 60});
}

TEST(Fan, MirroredHalves) {
    expect_values(fan_values(5, 0, 40, FanShape::mirror), {0, 20, 40, 20, 0});
    expect_values(fan_values(6, 0, 40, FanShape::mirror), {0, 20, 40, 40, 20, 0});
    expect_values(fan_values(2, 0, 40, FanShape::mirror), {0, 0});
}

TEST(FocusPoints, AlongALineBothEndsIncluded) {
    EXPECT_EQ(points_along_line(3, {-3, 0, 0}, {3, 0, 2}), (std::vector<glm::vec3>{{-3, 0, 0}, {0, 0, 1}, {3, 0, 2}}));
    EXPECT_EQ(points_along_line(1, {-3, 0, 0}, {3, 0, 2}), (std::vector<glm::vec3>{{0, 0, 1}}));
}

TEST(FocusPoints, OverAnAreaRowByRow) {
    // 5 members: 3 columns, 2 rows, each at its cell's centre.
    EXPECT_EQ(points_over_area(5, {0, 0, 0}, {6, 4, 0}),
              (std::vector<glm::vec3>{{1, 1, 0}, {3, 1, 0}, {5, 1, 0}, {1, 3, 0}, {3, 3, 0}}));
    EXPECT_EQ(points_over_area(1, {0, 0, 0}, {2, 2, 2}), (std::vector<glm::vec3>{{1, 1, 1}}));
}

Rig cells_rig() {
    Rig rig;
    FixtureType plain;
    FixtureType bar;
    bar.cells.resize(4);
    rig.types = {plain, bar};
    for (const int n : {101, 102, 103}) {
        Fixture f;
        f.number = n;
        rig.fixtures.push_back(f);
    }
    Fixture b;
    b.number = 301;
    b.type = 1;
    rig.fixtures.push_back(b);
    return rig;
}

SelectionExpr expr(bool extends, std::vector<SelectionStep> steps) { return {extends, std::move(steps)}; }

TEST(Selection, ResolvedInTheOrderGiven) {
    const Rig rig = cells_rig();
    const auto r = resolve_selection(
        rig,
        expr(false, {{false, CellRange{301, 3, 4}}, {false, FixtureRange{103, 101}}, {true, FixtureRange{102, 102}}}),
        {});
    ASSERT_TRUE(r) << r.error().message;
    EXPECT_EQ(*r, (std::vector<CellRef>{{3, 2}, {3, 3}, {2, std::nullopt}, {0, std::nullopt}}));
    // Taking out a fixture takes out its cells.
    const auto out = resolve_selection(rig, expr(true, {{true, FixtureRange{301, 301}}}), *r);
    EXPECT_EQ(*out, (std::vector<CellRef>{{2, std::nullopt}, {0, std::nullopt}}));
    EXPECT_EQ(resolve_selection(rig, expr(false, {{false, CellRange{301, 2, 5}}}), {}).error().message,
              "fixture 301 has no cell 5 (cells 1-4)");
    EXPECT_EQ(resolve_selection(rig, expr(false, {{false, FixtureRange{100, 104}}}), {}).error().message,
              "no fixtures 100, 104 in the rig");
}

TEST(Selection, GroupsComeFromWhoeverHoldsThem) {
    const Rig rig = cells_rig();
    const GroupMembers groups = [](int n) -> Result<std::vector<CellRef>> {
        if (n != 2) return fail("no group " + std::to_string(n));
        return std::vector<CellRef>{{2, std::nullopt}, {1, std::nullopt}};
    };
    EXPECT_EQ(*resolve_selection(rig, expr(false, {{false, GroupSelection{2}}, {false, FixtureRange{101, 101}}}), {},
                                 groups),
              (std::vector<CellRef>{{2, std::nullopt}, {1, std::nullopt}, {0, std::nullopt}}));
    EXPECT_EQ(resolve_selection(rig, expr(false, {{false, GroupSelection{3}}}), {}, groups).error().message,
              "no group 3");
}

TEST(Selection, FollowsTheRig) {
    const std::vector<CellRef> selection{{2, std::nullopt}, {0, 1}, {1, std::nullopt}};
    // Fixture 1 removed: 0 stays, 2 becomes 1.
    const std::vector<std::optional<std::size_t>> removed{0, 2};
    EXPECT_EQ(follow_rig(selection, removed, true), (std::vector<CellRef>{{1, std::nullopt}, {0, 1}}));
    // Two fixtures added after them: they become the selection, unless only followed.
    const std::vector<std::optional<std::size_t>> added{0, 1, 2, std::nullopt, std::nullopt};
    EXPECT_EQ(follow_rig(selection, added, true), (std::vector<CellRef>{{3, std::nullopt}, {4, std::nullopt}}));
    EXPECT_EQ(follow_rig(selection, added, false), selection);
    EXPECT_EQ(fixtures_of(selection), (std::vector<std::size_t>{2, 0, 1}));
}

}  // namespace
}  // namespace previs
