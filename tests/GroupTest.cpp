// Groups through the show session: stored from an ordered selection (cells too), renamed,
// reordered, deleted, each refused as one line; members follow rig edits (a fixture deleted leaves
// its groups, a renumbering keeps them) and every edit undoes.
#include <gtest/gtest.h>

#include <chrono>
#include <vector>

#include "previs/core/show_session.hpp"
#include "rig_builders.hpp"

namespace previs {
namespace {

using namespace std::chrono_literals;
using test::fixture;

const ShowSession::Time kT0 = ShowSession::Time{} + 1000s;

// 101 and 102 (one channel each), and 301, a bar of four cells (4 channels).
Show rig_with_a_bar() {
    Show show;
    show.rig.types = {test::dimmer_type(), test::make_type("Bar", {{"4ch", 4}})};
    show.rig.types[1].cells.resize(4);
    show.rig.fixtures = {fixture(101, "Dimmer 1", "1ch", 1, 1), fixture(102, "Dimmer 2", "1ch", 1, 2),
                         fixture(301, "Bar 1", "4ch", 1, 10, 1)};
    show.type_refs = {{"dimmer", "dimmer.json"}, {"bar", "bar.json"}};
    show.fixture_states.resize(3);
    return show;
}

std::vector<CellRef> members_of(const ShowSession& session, int number) {
    const Group* g = find_group(session.show().groups, number);
    return g ? g->members : std::vector<CellRef>{};
}

TEST(Group, StoredInTheSelectionsOrderWithCellsAndRepeatsDropped) {
    ShowSession session(rig_with_a_bar(), {}, {}, kT0);
    const std::vector<CellRef> selection{{1}, {2, 1}, {0}, {1}};  // 102, 301.2, 101, 102 again
    ASSERT_TRUE(session.store_group(2, selection, kT0));
    EXPECT_EQ(members_of(session, 2), (std::vector<CellRef>{{1}, {2, 1}, {0}}));
    EXPECT_TRUE(session.show_clock().dirty());
    std::vector<std::string> texts;
    for (const CellRef& m : members_of(session, 2)) texts.push_back(member_text(session.show().rig, m));
    EXPECT_EQ(texts, (std::vector<std::string>{"102", "301.2", "101"}));

    ASSERT_TRUE(session.rename_group(2, "Backs", kT0));
    ASSERT_TRUE(session.move_group_member(2, 2, 0, kT0));  // 101 first
    EXPECT_EQ(members_of(session, 2), (std::vector<CellRef>{{0}, {1}, {2, 1}}));
    EXPECT_EQ(session.show().groups[0].name, "Backs");
    // Storing again gives the group new members and keeps its name.
    const std::vector<CellRef> two{{2}};
    ASSERT_TRUE(session.store_group(2, two, kT0));
    EXPECT_EQ(session.show().groups, (std::vector<Group>{{2, "Backs", {{2}}}}));
}

TEST(Group, RefusalsAreOneLineAndChangeNothing) {
    ShowSession session(rig_with_a_bar(), {}, {}, kT0);
    const std::vector<CellRef> none;
    const std::vector<CellRef> cell_17{{2, 16}};
    EXPECT_EQ(session.store_group(1, none, kT0).error().message, "the selection is empty");
    EXPECT_EQ(session.store_group(1, cell_17, kT0).error().message, "fixture 301 has no cell 17 (cells 1-4)");
    EXPECT_EQ(session.store_group(0, std::vector<CellRef>{{0}}, kT0).error().message,
              "group 0 is out of range [1, 9999]");
    EXPECT_EQ(session.delete_group(7, kT0).error().message, "no group 7");
    EXPECT_EQ(session.rename_group(7, "x", kT0).error().message, "no group 7");
    ASSERT_TRUE(session.store_group(1, std::vector<CellRef>{{0}, {1}}, kT0));
    EXPECT_EQ(session.move_group_member(1, 0, 2, kT0).error().message, "group 1 has 2 members");
    EXPECT_EQ(session.show().groups, (std::vector<Group>{{1, "", {{0}, {1}}}}));
}

TEST(Group, MembersFollowRigEditsAndEditsUndo) {
    ShowSession session(rig_with_a_bar(), {}, {}, kT0);
    ASSERT_TRUE(session.store_group(1, std::vector<CellRef>{{2, 3}, {0}, {1}}, kT0));
    session.commit(kT0);

    // 101 deleted: it leaves the group; 102 and 301 are indices 0 and 1 now.
    const std::size_t first[] = {0};
    session.apply(plan_delete(session.show().rig, first), kT0 + 1s);
    EXPECT_EQ(members_of(session, 1), (std::vector<CellRef>{{1, 3}, {0}}));
    session.commit(kT0 + 1s);

    // A renumbering keeps the members.
    const std::size_t bar[] = {1};
    const auto renumber = plan_patch(session.show().rig, bar, {.number = 401});
    ASSERT_TRUE(renumber) << renumber.error().message;
    session.apply(*renumber, kT0 + 2s);
    EXPECT_EQ(members_of(session, 1), (std::vector<CellRef>{{1, 3}, {0}}));
    EXPECT_EQ(member_text(session.show().rig, members_of(session, 1)[0]), "401.4");
    session.commit(kT0 + 2s);

    ASSERT_TRUE(session.delete_group(1, kT0 + 3s));
    session.commit(kT0 + 3s);
    EXPECT_TRUE(session.show().groups.empty());
    session.undo(kT0 + 4s);  // the group is back
    EXPECT_EQ(members_of(session, 1), (std::vector<CellRef>{{1, 3}, {0}}));
    session.undo(kT0 + 5s);  // before the renumbering
    session.undo(kT0 + 6s);  // 101 back, in the group again
    EXPECT_EQ(members_of(session, 1), (std::vector<CellRef>{{2, 3}, {0}, {1}}));
}

}  // namespace
}  // namespace previs
