// When a file's autosave is due, on a jumped clock.
#include <gtest/gtest.h>

#include "previs/core/unsaved_changes.hpp"

namespace previs {
namespace {

using namespace std::chrono_literals;
const UnsavedChanges::Clock::time_point t0{1000s};

TEST(UnsavedChanges, NothingChangedNothingDue) {
    UnsavedChanges c(5s);
    EXPECT_FALSE(c.dirty());
    EXPECT_FALSE(c.unprotected());
    EXPECT_FALSE(c.autosave_due(t0 + 1h));
}

// The clock starts at the first change: later edits (typing) do not push the autosave back.
TEST(UnsavedChanges, DueTheDelayAfterTheFirstChange) {
    UnsavedChanges c(5s);
    c.mark_changed(t0);
    c.mark_changed(t0 + 3s);
    EXPECT_TRUE(c.dirty());
    EXPECT_FALSE(c.autosave_due(t0 + 4999ms));
    EXPECT_TRUE(c.autosave_due(t0 + 5s));
    c.autosaved();
    EXPECT_TRUE(c.dirty());
    EXPECT_FALSE(c.unprotected());
    EXPECT_FALSE(c.autosave_due(t0 + 1h));
    // A change after the autosave starts the clock again.
    c.mark_changed(t0 + 20s);
    EXPECT_FALSE(c.autosave_due(t0 + 24s));
    EXPECT_TRUE(c.autosave_due(t0 + 25s));
}

TEST(UnsavedChanges, AnUrgentChangeIsDueAtOnce) {
    UnsavedChanges c(5s);
    c.mark_changed(t0);
    c.mark_changed(t0 + 1s, true);
    EXPECT_TRUE(c.autosave_due(t0 + 1s));
    c.autosaved();
    c.mark_changed(t0 + 2s);  // not urgent: the urgency went with the autosave
    EXPECT_FALSE(c.autosave_due(t0 + 2s));
}

TEST(UnsavedChanges, AFailedAutosaveIsRetriedTheDelayLater) {
    UnsavedChanges c(5s);
    c.mark_changed(t0, true);
    c.autosave_failed(t0 + 1s);
    EXPECT_FALSE(c.autosave_due(t0 + 2s));
    EXPECT_TRUE(c.autosave_due(t0 + 6s));
    EXPECT_TRUE(c.unprotected());
}

TEST(UnsavedChanges, SavingClearsEverything) {
    UnsavedChanges c(5s);
    c.mark_changed(t0, true);
    c.saved();
    EXPECT_FALSE(c.dirty());
    EXPECT_FALSE(c.unprotected());
    EXPECT_FALSE(c.autosave_due(t0 + 1h));
    c.mark_changed(t0 + 10s);
    EXPECT_FALSE(c.autosave_due(t0 + 14s));
    EXPECT_TRUE(c.autosave_due(t0 + 15s));
}

}  // namespace
}  // namespace previs
