#include "previs/core/rig_motion.hpp"

#include <cassert>

namespace previs {

RigMotion::RigMotion(const Show& show) {
    for (const FixtureState& s : show.fixture_states) current_.push_back({s.pan_deg, s.tilt_deg});
}

void RigMotion::step(const Show& show, float dt_s, bool instant) {
    assert(current_.size() == show.fixture_states.size());
    for (std::size_t i = 0; i < current_.size(); ++i) {
        const FixtureState& s = show.fixture_states[i];
        const PanTilt target{s.pan_deg, s.tilt_deg};
        current_[i] = instant ? target
                              : follow(current_[i], target, show.rig.types[show.rig.fixtures[i].type], dt_s);
    }
}

std::vector<FixtureState> RigMotion::states(const Show& show) const {
    std::vector<FixtureState> states = show.fixture_states;
    for (std::size_t i = 0; i < states.size(); ++i) {
        states[i].pan_deg = current_[i].pan_deg;
        states[i].tilt_deg = current_[i].tilt_deg;
    }
    return states;
}

}  // namespace previs
