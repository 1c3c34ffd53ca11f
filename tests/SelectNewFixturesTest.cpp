// The window's selection after a rig edit: newly patched fixtures become it (the designer hangs or
// sets them next) instead of joining the old selection.
#include <gtest/gtest.h>

#include "previs/core/show_session.hpp"

namespace previs {
namespace {

// Four fixtures, 0 and 1 selected; two patched after them.
TEST(SelectNewFixtures, PatchedFixturesBecomeTheSelection) {
    SessionChange change;
    change.rig = true;
    change.previous = {0, 1, 2, 3, std::nullopt, std::nullopt};
    EXPECT_EQ(select_new_fixtures({true, true, false, false}, change),
              (std::vector<bool>{false, false, false, false, true, true}));
}

// A rig edit without new fixtures (a hang, a delete) keeps the selection on the fixtures.
TEST(SelectNewFixtures, WithoutNewFixturesTheSelectionFollows) {
    SessionChange change;
    change.rig = true;
    change.previous = {0, 2, 3};  // fixture 1 deleted
    EXPECT_EQ(select_new_fixtures({true, true, false, true}, change), (std::vector<bool>{true, false, true}));
}

TEST(SelectNewFixtures, NoRigChangeOrARecovery) {
    EXPECT_EQ(select_new_fixtures({false, true}, SessionChange{}), (std::vector<bool>{false, true}));
    SessionChange recovery;
    recovery.rig = true;
    recovery.reopened = true;
    recovery.previous = {std::nullopt, std::nullopt};
    EXPECT_EQ(select_new_fixtures({true, true}, recovery), (std::vector<bool>{false, false}));
}

}  // namespace
}  // namespace previs
