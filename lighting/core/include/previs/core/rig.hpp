// The rig: fixtures of known types hung in the venue and patched into DMX universes.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "previs/core/fixture_state.hpp"
#include "previs/core/fixture_type.hpp"
#include "previs/core/result.hpp"

namespace previs {

struct Fixture {
    int number = 0;  // fixture number, unique in the rig
    std::string name;
    std::size_t type = 0;          // index into Rig::types
    std::string mode;              // DMX mode name of the type
    int universe = 1;              // from 1
    int address = 1;               // start address, 1..512
    glm::vec3 position{0.0f};      // the point pan and tilt turn about (taken as the lens), m
    glm::vec3 mounting_deg{0.0f};  // Euler XYZ of the base; 0 = hung

    bool operator==(const Fixture&) const = default;
};

struct Rig {
    std::vector<FixtureType> types;
    std::vector<Fixture> fixtures;

    bool operator==(const Rig&) const = default;
};

// Overlapping addresses, a footprint past slot 512, an unknown mode, a duplicate fixture number:
// the first problem found, as a message naming the fixtures (by number and name) and the slots.
Result<void> validate_patch(const Rig& rig);

}  // namespace previs
