// Where the heads are on their way: pan and tilt follow the stage state's targets no faster than
// each fixture type allows, so a cue, a network change or a click moves heads as real ones move.
#pragma once

#include <vector>

#include "previs/core/aim.hpp"
#include "previs/core/show.hpp"

namespace previs {

class RigMotion {
public:
    // Starts with every head already at its target.
    explicit RigMotion(const Show& show);

    // Advances by dt_s seconds towards show.fixture_states (instantly with `instant`).
    void step(const Show& show, float dt_s, bool instant);

    // The show's states with pan and tilt where the heads are now.
    std::vector<FixtureState> states(const Show& show) const;

private:
    std::vector<PanTilt> current_;
};

}  // namespace previs
