#include "previs/control/source_merge.hpp"

#include <algorithm>

namespace previs::control {

std::optional<Merged> merge_sources(std::span<const SourceFrame> frames, std::chrono::steady_clock::time_point now) {
    std::optional<Merged> merged;
    for (const SourceFrame& f : frames) {
        if (!f.live(now)) continue;
        if (!merged || f.priority > merged->priority) {
            merged = Merged{f.slots, f.priority, 1};
            continue;
        }
        if (f.priority < merged->priority) continue;
        for (std::size_t s = 0; s < f.slots.size(); ++s) merged->slots[s] = std::max(merged->slots[s], f.slots[s]);
        ++merged->contributors;
    }
    return merged;
}

}  // namespace previs::control
