#include "previs/core/rig.hpp"

#include <algorithm>
#include <iterator>
#include <map>
#include <optional>
#include <unordered_map>
#include <utility>

#include "previs/core/dmx.hpp"
#include "previs/core/text.hpp"

namespace previs {

namespace {

std::string label(const Fixture& f) { return std::to_string(f.number) + " " + in_quotes(f.name); }
std::string slots(int from, int to) { return std::to_string(from) + ".." + std::to_string(to); }

std::string mode_list(const FixtureType& type) {
    std::string list;
    for (const DmxMode& m : type.modes) list += (list.empty() ? "" : ", ") + in_quotes(m.name);
    return list.empty() ? "none" : list;
}

}  // namespace

// Checked fixture by fixture in rig order, each against itself and then against the fixtures
// before it, so that the first problem reported is the earliest one in the rig. The fixtures before
// the one checked neither share a number nor overlap (else the check would have stopped there), so
// a map of numbers and one of the footprints taken, each held once, find the earliest one it
// clashes with: the check is O(n log n) in the rig's fixtures, not O(n^2).
Result<void> validate_patch(const Rig& rig) {
    std::unordered_map<int, std::size_t> by_number;    // number -> the fixture that has it
    std::map<std::pair<int, int>, std::size_t> taken;  // (universe, first slot) -> fixture, footprint > 0
    std::vector<int> footprints(rig.fixtures.size(), 0);
    for (std::size_t i = 0; i < rig.fixtures.size(); ++i) {
        const Fixture& f = rig.fixtures[i];
        const std::string me = "fixture " + label(f) + ": ";
        if (const auto [first, added] = by_number.try_emplace(f.number, i); !added)
            return fail(me + "duplicate fixture number, also used by " + in_quotes(rig.fixtures[first->second].name));
        if (f.type >= rig.types.size())
            return fail(me + "unknown type index " + std::to_string(f.type) + " (the rig has " +
                        std::to_string(rig.types.size()) + " types)");
        const FixtureType& type = rig.types[f.type];
        const DmxMode* mode = type.find_mode(f.mode);
        if (!mode)
            return fail(me + "unknown mode " + in_quotes(f.mode) + " for type " + in_quotes(type.name) +
                        " (modes: " + mode_list(type) + ")");
        if (f.universe < 1) return fail(me + "universe " + std::to_string(f.universe) + " is below 1");
        if (f.address < 1 || f.address > kSlotsPerUniverse)
            return fail(me + "address " + std::to_string(f.address) + " is outside " + slots(1, kSlotsPerUniverse));
        const int last = f.address + mode->footprint - 1;
        if (last > kSlotsPerUniverse)
            return fail(me + "footprint " + slots(f.address, last) + " ends past slot " +
                        std::to_string(kSlotsPerUniverse));
        footprints[i] = mode->footprint;
        if (footprints[i] <= 0) continue;
        // The footprints taken meet f's from the one before its first slot (the only earlier one
        // that can reach into it) up to the last that starts within it; the earliest in the rig is named.
        auto it = taken.lower_bound({f.universe, f.address});
        if (it != taken.begin()) {
            const auto before = std::prev(it);
            if (before->first.first == f.universe && before->first.second + footprints[before->second] - 1 >= f.address)
                it = before;
        }
        std::optional<std::size_t> clash;
        for (; it != taken.end() && it->first.first == f.universe && it->first.second <= last; ++it)
            clash = std::min(clash.value_or(i), it->second);
        if (clash) {
            const Fixture& g = rig.fixtures[*clash];
            const int from = std::max(f.address, g.address);
            const int to = std::min(last, g.address + footprints[*clash] - 1);
            return fail("fixtures " + label(g) + " and " + label(f) + " overlap in universe " +
                        std::to_string(f.universe) + " at slots " + slots(from, to));
        }
        taken.emplace(std::pair{f.universe, f.address}, i);
    }
    return {};
}

}  // namespace previs
