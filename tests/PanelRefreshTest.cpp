// The window's panels while only their live figures change: painted at most once an interval
// while the views are drawn every frame, at once when the views are still or after input, and
// no change lost. The clock is jumped, never waited on.
#include <gtest/gtest.h>

#include "previs/core/panel_refresh.hpp"

namespace previs {
namespace {

using namespace std::chrono_literals;
using Time = PanelRefresh::Time;

const Time t0 = Time{} + 100s;

TEST(PanelRefresh, AChangeWithTheViewsStillIsPaintedAtOnce) {
    PanelRefresh refresh;
    EXPECT_TRUE(refresh.paint(t0, true, false, std::nullopt));
    EXPECT_TRUE(refresh.paint(t0 + 10ms, true, false, std::nullopt));
    EXPECT_FALSE(refresh.paint(t0 + 20ms, false, false, std::nullopt));  // nothing changed
    EXPECT_FALSE(refresh.stale());
}

TEST(PanelRefresh, WhileTheViewsMoveChangesArePaintedOnceAnInterval) {
    PanelRefresh refresh;
    EXPECT_TRUE(refresh.paint(t0, true, true, std::nullopt));  // the first painting
    EXPECT_FALSE(refresh.paint(t0 + 40ms, true, true, std::nullopt));
    EXPECT_TRUE(refresh.stale());
    EXPECT_FALSE(refresh.paint(t0 + 99ms, false, true, std::nullopt));  // kept, not lost
    EXPECT_TRUE(refresh.paint(t0 + 100ms, false, true, std::nullopt));
    EXPECT_FALSE(refresh.stale());
    EXPECT_FALSE(refresh.paint(t0 + 150ms, true, true, std::nullopt));
    EXPECT_TRUE(refresh.paint(t0 + 160ms, false, false, std::nullopt));  // the views stopped: now
}

TEST(PanelRefresh, InputIsPaintedInItsFrame) {
    PanelRefresh refresh;
    EXPECT_TRUE(refresh.paint(t0, true, true, std::nullopt));
    EXPECT_TRUE(refresh.paint(t0 + 20ms, true, true, t0 + 20ms));
    EXPECT_TRUE(refresh.paint(t0 + 40ms, true, true, t0 + 20ms));    // still within after_input
    EXPECT_TRUE(refresh.paint(t0 + 400ms, true, true, t0 + 20ms));   // an interval since the last
    EXPECT_FALSE(refresh.paint(t0 + 420ms, true, true, t0 + 20ms));  // 0.4 s after the input
    EXPECT_TRUE(refresh.stale());
}

TEST(PanelRefresh, APaintingTheWindowNeededCountsAsOne) {
    PanelRefresh refresh;
    EXPECT_FALSE(refresh.paint(t0, false, true, std::nullopt));  // nothing to paint yet
    EXPECT_TRUE(refresh.paint(t0, true, true, std::nullopt));
    EXPECT_FALSE(refresh.paint(t0 + 50ms, true, true, std::nullopt));
    refresh.painted(t0 + 60ms);
    EXPECT_FALSE(refresh.stale());
    EXPECT_FALSE(refresh.paint(t0 + 120ms, true, true, std::nullopt));  // 60 ms after that one
    EXPECT_TRUE(refresh.paint(t0 + 160ms, false, true, std::nullopt));
}

TEST(PanelRefresh, TheIntervalIsASetting) {
    PanelRefresh refresh({.interval = 250ms, .after_input = 0ms});
    EXPECT_TRUE(refresh.paint(t0, true, true, std::nullopt));
    EXPECT_FALSE(refresh.paint(t0 + 200ms, true, true, t0 + 200ms));  // input counts for 0 s
    EXPECT_TRUE(refresh.paint(t0 + 250ms, false, true, std::nullopt));
}

}  // namespace
}  // namespace previs
