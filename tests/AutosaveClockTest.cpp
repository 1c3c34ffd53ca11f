// When a file's autosave is due, on a jumped clock.
#include <gtest/gtest.h>

#include "previs/core/autosave_clock.hpp"

namespace previs {
namespace {

using namespace std::chrono_literals;
const AutosaveClock::Clock::time_point t0{1000s};

TEST(AutosaveClock, NothingChangedNothingDue) {
    AutosaveClock c;
    EXPECT_FALSE(c.dirty());
    EXPECT_FALSE(c.pending());
    EXPECT_FALSE(c.due(t0 + 1h));
}

// The clock starts at the first change: later edits (typing) do not push the autosave back.
TEST(AutosaveClock, DueTheDelayAfterTheFirstChange) {
    AutosaveClock c;
    c.changed(t0);
    c.changed(t0 + 3s);
    EXPECT_TRUE(c.dirty());
    EXPECT_FALSE(c.due(t0 + 4999ms));
    EXPECT_TRUE(c.due(t0 + 5s));
    c.autosaved();
    EXPECT_TRUE(c.dirty());
    EXPECT_FALSE(c.pending());
    EXPECT_FALSE(c.due(t0 + 1h));
    // A change after the autosave starts the clock again.
    c.changed(t0 + 20s);
    EXPECT_FALSE(c.due(t0 + 24s));
    EXPECT_TRUE(c.due(t0 + 25s));
}

TEST(AutosaveClock, AnUrgentChangeIsDueAtOnce) {
    AutosaveClock c;
    c.changed(t0);
    c.changed(t0 + 1s, AutosaveClock::Urgency::now);
    EXPECT_TRUE(c.due(t0 + 1s));
    c.autosaved();
    c.changed(t0 + 2s);  // not urgent: the urgency went with the autosave
    EXPECT_FALSE(c.due(t0 + 2s));
}

TEST(AutosaveClock, AFailedAutosaveIsRetriedTheDelayLater) {
    AutosaveClock c;
    c.changed(t0, AutosaveClock::Urgency::now);
    c.autosave_failed(t0 + 1s);
    EXPECT_FALSE(c.due(t0 + 2s));
    EXPECT_TRUE(c.due(t0 + 6s));
    EXPECT_TRUE(c.pending());
}

TEST(AutosaveClock, SavingClearsEverything) {
    AutosaveClock c;
    c.changed(t0, AutosaveClock::Urgency::now);
    c.saved();
    EXPECT_FALSE(c.dirty());
    EXPECT_FALSE(c.pending());
    EXPECT_FALSE(c.due(t0 + 1h));
    c.changed(t0 + 10s);
    EXPECT_FALSE(c.due(t0 + 14s));
    EXPECT_TRUE(c.due(t0 + 15s));
}

}  // namespace
}  // namespace previs
