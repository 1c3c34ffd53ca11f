#include "previs/core/rig_motion.hpp"

#include <cassert>

namespace previs {

RigMotion::RigMotion(std::span<const FixtureState> targets) {
    for (const FixtureState& s : targets) current_.push_back({s.pan_deg, s.tilt_deg});
}

void RigMotion::step(const Rig& rig, std::span<const FixtureState> targets, float dt_s, bool instant) {
    assert(current_.size() == targets.size() && targets.size() == rig.fixtures.size());
    for (std::size_t i = 0; i < current_.size(); ++i) {
        const PanTilt target{targets[i].pan_deg, targets[i].tilt_deg};
        current_[i] = instant ? target : follow(current_[i], target, rig.types[rig.fixtures[i].type], dt_s);
    }
}

void RigMotion::remap(std::span<const std::optional<std::size_t>> previous, std::span<const FixtureState> targets) {
    assert(previous.size() == targets.size());
    std::vector<PanTilt> moved;
    moved.reserve(targets.size());
    for (std::size_t i = 0; i < targets.size(); ++i) {
        assert(!previous[i] || *previous[i] < current_.size());
        moved.push_back(previous[i] ? current_[*previous[i]] : PanTilt{targets[i].pan_deg, targets[i].tilt_deg});
    }
    current_ = std::move(moved);
}

std::vector<FixtureState> RigMotion::states(std::span<const FixtureState> targets) const {
    assert(current_.size() == targets.size());
    std::vector<FixtureState> states(targets.begin(), targets.end());
    for (std::size_t i = 0; i < states.size(); ++i) {
        states[i].pan_deg = current_[i].pan_deg;
        states[i].tilt_deg = current_[i].tilt_deg;
    }
    return states;
}

}  // namespace previs
