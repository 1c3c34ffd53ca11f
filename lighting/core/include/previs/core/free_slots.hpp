// The DMX slots a rig's fixtures take, universe by universe: where new fixtures find addresses
// (plan_add, and an MVR's fixtures that come without one). Finding and taking a place costs the
// same however many fixtures the rig has, so that patching n fixtures is linear in n.
#pragma once

#include <bitset>
#include <map>
#include <optional>
#include <utility>

#include "previs/core/dmx.hpp"
#include "previs/core/rig.hpp"

namespace previs {

class FreeSlots {
public:
    // Every fixture's footprint taken (a fixture of an unknown mode takes none).
    explicit FreeSlots(const Rig& rig);

    // Marks `footprint` slots from `address` taken (those outside 1..512 are ignored).
    void take(int universe, int address, int footprint);
    // The first address in `universe` from which `footprint` slots are free, if any.
    std::optional<int> first_gap(int universe, int footprint) const;
    // Takes the first `footprint` free slots in a row, from universe 1 on (the lowest universe, then
    // the lowest address), and returns where they start; nullopt if no universe up to
    // kMaxUniverse has room.
    std::optional<std::pair<int, int>> take_first_fit(int footprint);

private:
    struct Universe {
        std::bitset<kSlotsPerUniverse> used;
        int longest_free = kSlotsPerUniverse;  // the longest run of free slots
    };
    std::map<int, Universe> universes_;
    // By footprint: no universe below this one has room for it (runs only ever get shorter).
    std::map<int, int> search_from_;
};

}  // namespace previs
