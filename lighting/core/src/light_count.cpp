#include "previs/core/light_count.hpp"

#include <string>

namespace previs {

std::size_t light_count(const Rig& rig) { return rig.fixtures.size(); }

Result<void> check_light_count(std::size_t lights) {
    if (lights <= kMaxLights) return {};
    return fail(std::to_string(lights) + " lights, more than the " + std::to_string(kMaxLights) + " a show may have");
}

}  // namespace previs
