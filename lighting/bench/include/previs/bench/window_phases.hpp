// What `previs bench --window` reports of each phase of its scripted minute (orbit, fade, typing,
// idle): the frames' median and p95 time, the view's median render scale, and the input events
// sent to the window that it did not see (which must be none).
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "previs/bench/percentile.hpp"

namespace previs::bench {

struct WindowPhase {
    std::string name{};
    std::vector<double> frame_ms{};  // every frame of the phase
    std::vector<double> scales{};    // the view's render scale at each frame
    std::uint64_t sent = 0;          // key, button and wheel events the driver sent
    std::uint64_t seen = 0;          // those the window handed to ImGui during the phase
};

// "orbit: median 41.2 ms, p95 55.0 ms, scale 0.42, lost 0"; without frames "orbit: no frames, lost 3".
inline std::string phase_line(const WindowPhase& phase) {
    const unsigned long long lost = phase.sent > phase.seen ? phase.sent - phase.seen : 0;
    char line[160];
    if (phase.frame_ms.empty() || phase.scales.empty()) {
        std::snprintf(line, sizeof line, "%s: no frames, lost %llu", phase.name.c_str(), lost);
        return line;
    }
    std::vector<double> ms = phase.frame_ms, scales = phase.scales;
    std::sort(ms.begin(), ms.end());
    std::sort(scales.begin(), scales.end());
    std::snprintf(line, sizeof line, "%s: median %.1f ms, p95 %.1f ms, scale %.2f, lost %llu", phase.name.c_str(),
                  percentile(ms, 0.5), percentile(ms, 0.95), percentile(scales, 0.5), lost);
    return line;
}

// What the p95 is made of: "orbit: 265 frames, 12 over 60 ms (3 of them at full resolution),
// slowest 612.3 ms". A full-resolution frame among moving ones is a pause the scale settled in.
inline std::string phase_detail(const WindowPhase& phase, double over_ms) {
    std::size_t over = 0, full = 0;
    double slowest = 0.0;
    for (std::size_t i = 0; i < phase.frame_ms.size(); ++i) {
        slowest = std::max(slowest, phase.frame_ms[i]);
        if (phase.frame_ms[i] <= over_ms) continue;
        ++over;
        if (i < phase.scales.size() && phase.scales[i] >= 1.0) ++full;
    }
    char line[160];
    std::snprintf(line, sizeof line,
                  "%s: %zu frames, %zu over %.0f ms (%zu of them at full resolution), slowest %.1f ms",
                  phase.name.c_str(), phase.frame_ms.size(), over, over_ms, full, slowest);
    return line;
}

}  // namespace previs::bench
