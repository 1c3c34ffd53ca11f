#include "previs/core/light_count.hpp"

#include <string>

namespace previs {

std::size_t light_count(const Rig& rig) {
    std::size_t lights = 0;
    for (const Fixture& f : rig.fixtures) lights += rig.types[f.type].cell_count();
    return lights;
}

Result<void> check_light_count(std::size_t lights) {
    if (lights <= kMaxLights) return {};
    return fail(std::to_string(lights) + " lights, more than the " + std::to_string(kMaxLights) + " a show may have");
}

}  // namespace previs
