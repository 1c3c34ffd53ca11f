// Where the heads are on their way: pan and tilt follow the stage state's targets no faster than
// each fixture type allows, so a cue, a network change or a click moves heads as real ones move.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "previs/core/aim.hpp"
#include "previs/core/rig.hpp"

namespace previs {

class RigMotion {
public:
    // Starts with every head already at its target.
    explicit RigMotion(std::span<const FixtureState> targets);

    // Advances by dt_s seconds towards `targets` (instantly with `instant`), one per rig fixture.
    void step(const Rig& rig, std::span<const FixtureState> targets, float dt_s, bool instant);

    // The rig changed (as Stage::remap): a surviving fixture's head stays where it is, a new one
    // (nullopt) starts at its entry of `targets`, one per new rig fixture.
    void remap(std::span<const std::optional<std::size_t>> previous, std::span<const FixtureState> targets);

    // The targets with pan and tilt where the heads are now.
    std::vector<FixtureState> states(std::span<const FixtureState> targets) const;

private:
    std::vector<PanTilt> current_;
};

}  // namespace previs
