#include "previs/core/rig.hpp"

#include <algorithm>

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
// before it, so that the first problem reported is the earliest one in the rig.
Result<void> validate_patch(const Rig& rig) {
    std::vector<int> footprints(rig.fixtures.size(), 0);
    for (std::size_t i = 0; i < rig.fixtures.size(); ++i) {
        const Fixture& f = rig.fixtures[i];
        const std::string me = "fixture " + label(f) + ": ";
        for (std::size_t j = 0; j < i; ++j)
            if (rig.fixtures[j].number == f.number)
                return fail(me + "duplicate fixture number, also used by " + in_quotes(rig.fixtures[j].name));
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
        for (std::size_t j = 0; j < i; ++j) {
            const Fixture& g = rig.fixtures[j];
            if (g.universe != f.universe || footprints[j] <= 0 || footprints[i] <= 0) continue;
            const int from = std::max(f.address, g.address);
            const int to = std::min(last, g.address + footprints[j] - 1);
            if (from <= to)
                return fail("fixtures " + label(g) + " and " + label(f) + " overlap in universe " +
                            std::to_string(f.universe) + " at slots " + slots(from, to));
        }
    }
    return {};
}

}  // namespace previs
