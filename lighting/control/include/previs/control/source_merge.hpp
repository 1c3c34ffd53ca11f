// Several sources of one universe merged as E1.31 says: a pure function of each source's latest
// frame and the time, so tests jump the clock instead of waiting (as olad's Universe merges its
// DmxSources).
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <optional>
#include <span>

#include "previs/core/dmx.hpp"

namespace previs::control {

// E1.31's network data loss: a source not heard from for this long is dropped from the merge.
inline constexpr std::chrono::milliseconds kSacnSourceTimeout{2500};
// Art-Net 4 drops a merge source after 10 s without ArtDmx.
inline constexpr std::chrono::seconds kArtNetSourceTimeout{10};

// One source's latest data for one universe.
struct SourceFrame {
    std::array<std::uint8_t, kSlotsPerUniverse> slots{};  // past the slots it sent: 0
    int priority = 100;                                   // 0..200 (Art-Net: 100)
    std::chrono::steady_clock::time_point received{};
    std::chrono::steady_clock::duration timeout = kSacnSourceTimeout;
    bool live(std::chrono::steady_clock::time_point now) const { return now - received < timeout; }
};

struct Merged {
    std::array<std::uint8_t, kSlotsPerUniverse> slots{};
    int priority = 0;      // the winners'
    int contributors = 0;  // live sources at that priority
};

// The sources live at `now` (heard within their timeout): the highest priority wins the whole
// universe; sources of equal priority are merged highest-takes-precedence per slot (E1.31 leaves
// the equal case to the receiver; HTP is what OLA and most receivers do, and a stable choice:
// the result does not depend on which source spoke last). nullopt: no source is live.
std::optional<Merged> merge_sources(std::span<const SourceFrame> frames, std::chrono::steady_clock::time_point now);

}  // namespace previs::control
