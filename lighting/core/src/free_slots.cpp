#include "previs/core/free_slots.hpp"

#include <algorithm>
#include <cassert>

#include "previs/core/rig_edit.hpp"

namespace previs {

namespace {

int longest_free_run(const std::bitset<kSlotsPerUniverse>& used) {
    int longest = 0, run = 0;
    for (std::size_t slot = 0; slot < used.size(); ++slot) {
        run = used.test(slot) ? 0 : run + 1;
        longest = std::max(longest, run);
    }
    return longest;
}

}  // namespace

FreeSlots::FreeSlots(const Rig& rig) {
    for (const Fixture& f : rig.fixtures) {
        if (f.type >= rig.types.size()) continue;
        if (const DmxMode* mode = rig.types[f.type].find_mode(f.mode)) take(f.universe, f.address, mode->footprint);
    }
}

void FreeSlots::take(int universe, int address, int footprint) {
    const int from = std::max(address, 1), to = std::min(address + footprint - 1, kSlotsPerUniverse);
    if (from > to) return;
    Universe& u = universes_[universe];
    for (int a = from; a <= to; ++a) u.used.set(std::size_t(a - 1));
    u.longest_free = longest_free_run(u.used);
}

std::optional<int> FreeSlots::first_gap(int universe, int footprint) const {
    const auto it = universes_.find(universe);
    if (it == universes_.end()) return footprint <= kSlotsPerUniverse ? std::optional(1) : std::nullopt;
    if (it->second.longest_free < footprint) return std::nullopt;
    int run = 0;
    for (int a = 1; a <= kSlotsPerUniverse; ++a) {
        run = it->second.used.test(std::size_t(a - 1)) ? 0 : run + 1;
        if (run >= footprint) return a - footprint + 1;
    }
    return std::nullopt;
}

std::optional<std::pair<int, int>> FreeSlots::take_first_fit(int footprint) {
    assert(footprint >= 1);
    int& universe = search_from_.try_emplace(footprint, 1).first->second;
    for (; universe <= kMaxUniverse; ++universe) {
        if (const auto address = first_gap(universe, footprint)) {
            take(universe, *address, footprint);
            return std::pair{universe, *address};
        }
    }
    return std::nullopt;
}

}  // namespace previs
