// The lines `previs bench --window` prints per phase, in exactly the issue's form.
#include <gtest/gtest.h>

#include "previs/bench/window_phases.hpp"

namespace previs::bench {
namespace {

TEST(WindowPhases, OneLineInTheIssuesForm) {
    WindowPhase orbit{.name = "orbit", .sent = 14, .seen = 14};
    for (int i = 1; i <= 20; ++i) {
        orbit.frame_ms.push_back(30.0 + i);  // 31..50
        orbit.scales.push_back(i <= 10 ? 0.42 : 0.5);
    }
    // Median: the 11th of 20 (index 9.5 rounds to 10); p95: index 18.05 -> 18, the 19th.
    EXPECT_EQ(phase_line(orbit), "orbit: median 41.0 ms, p95 49.0 ms, scale 0.50, lost 0");
}

TEST(WindowPhases, EventsNotSeenAreLost) {
    const WindowPhase typing{.name = "typing", .frame_ms = {16.24}, .scales = {1.0}, .sent = 30, .seen = 28};
    EXPECT_EQ(phase_line(typing), "typing: median 16.2 ms, p95 16.2 ms, scale 1.00, lost 2");
    EXPECT_EQ(phase_line(WindowPhase{.name = "idle", .sent = 3}), "idle: no frames, lost 3");
}

TEST(WindowPhases, TheDetailCountsTheSlowFramesAndThoseAtFullResolution) {
    const WindowPhase orbit{.name = "orbit",
                            .frame_ms = {40.0, 61.5, 60.0, 612.3, 70.0},
                            .scales = {0.2, 0.2, 0.2, 1.0, 0.3}};
    EXPECT_EQ(phase_detail(orbit, 60.0),
              "orbit: 5 frames, 3 over 60 ms (1 of them at full resolution), slowest 612.3 ms");
}

}  // namespace
}  // namespace previs::bench
