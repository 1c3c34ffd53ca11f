#include "previs/core/network_source.hpp"

#include <cassert>

namespace previs {

void follow_network(const Rig& rig, std::span<const Universe> universes, Stage& stage) {
    assert(stage.size() == rig.fixtures.size());
    for (std::size_t i = 0; i < rig.fixtures.size(); ++i) {
        const Fixture& f = rig.fixtures[i];
        if (f.universe < 1 || static_cast<std::size_t>(f.universe) > universes.size()) continue;
        const Universe& u = universes[static_cast<std::size_t>(f.universe - 1)];
        if (u.updated == Universe{}.updated) continue;
        const FixtureType& type = rig.types[f.type];
        const DmxMode* mode = type.find_mode(f.mode);
        if (!mode || f.address < 1 || f.address - 1 + mode->footprint > kSlotsPerUniverse) continue;
        const std::span<const std::uint8_t> footprint(u.slots.data() + (f.address - 1),
                                                      static_cast<std::size_t>(mode->footprint));
        stage.set(Source::network, i, mode_params(*mode), decode(type, *mode, footprint, stage.base(i)), u.updated);
    }
}

std::vector<Universe> latest_universes(std::span<const Universe> a, std::span<const Universe> b) {
    std::vector<Universe> latest(a.size() > b.size() ? a.begin() : b.begin(), a.size() > b.size() ? a.end() : b.end());
    const std::span<const Universe> shorter = a.size() > b.size() ? b : a;
    for (std::size_t u = 0; u < shorter.size(); ++u)
        if (shorter[u].updated > latest[u].updated) latest[u] = shorter[u];
    return latest;
}

}  // namespace previs
