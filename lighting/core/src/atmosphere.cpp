#include "previs/core/atmosphere.hpp"

#include <algorithm>
#include <cassert>

#include "previs/core/show.hpp"

namespace previs {

float hazer_haze_percent(const FixtureType& type, const FixtureState& state) {
    const float output = std::clamp(state.haze_output, 0.0f, 1.0f);
    const float fan = std::clamp(state.fan, 0.0f, 1.0f);
    return type.haze_percent * output * (kStillAirHazeShare + (1.0f - kStillAirHazeShare) * fan);
}

Atmosphere frame_atmosphere(const Show& show, std::span<const FixtureState> states) {
    assert(states.size() == show.rig.fixtures.size());
    Atmosphere air = show.atmosphere;
    for (std::size_t i = 0; i < show.rig.fixtures.size() && i < states.size(); ++i) {
        const FixtureType& type = show.rig.types[show.rig.fixtures[i].type];
        if (type.haze_percent > 0.0f) air.haze_percent += hazer_haze_percent(type, states[i]);
    }
    air.haze_percent = std::min(air.haze_percent, kMaxHazePercent);
    return air;
}

Atmosphere drawn_atmosphere(const Atmosphere& frame, std::optional<float> haze_percent) {
    Atmosphere air = frame;
    if (haze_percent) air.haze_percent = *haze_percent;
    return air;
}

Aabb air_bounds(const Aabb& venue, std::span<const Spot> spots) {
    Aabb box = venue;
    const float floor = venue.empty() ? 0.0f : std::min(venue.min.z, 0.0f);
    for (const Spot& s : spots) {
        if (!(s.intensity * s.candela > 0.0f)) continue;
        box.extend(s.position);
        box.extend(glm::vec3(s.position.x, s.position.y, floor));
    }
    return box;
}

}  // namespace previs
