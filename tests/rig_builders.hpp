// Fixture types and fixtures built in code for the patch and rig-edit tests: a type is a name and
// its modes' footprints, a fixture its number, name, mode and address.
#pragma once

#include <initializer_list>
#include <string>
#include <utility>

#include "previs/core/rig.hpp"

namespace previs::test {

inline FixtureType make_type(std::string name, std::initializer_list<std::pair<const char*, int>> modes) {
    FixtureType t;
    t.name = std::move(name);
    for (const auto& [mode, footprint] : modes) {
        DmxMode m;
        m.name = mode;
        m.footprint = footprint;
        t.modes.push_back(m);
    }
    return t;
}

// A one-channel dimmer (mode "1ch", linear), the smallest type a universe can drive.
inline FixtureType dimmer_type() {
    FixtureType t;
    DmxMode mode;
    mode.name = "1ch";
    mode.footprint = 1;
    DmxChannel dimmer;
    dimmer.attribute = Attribute::Dimmer;
    dimmer.ranges = {{0, 255, RangeKind::linear, 0, 1, 0}};
    mode.channels = {dimmer};
    t.modes.push_back(mode);
    t.dimmer_curve = DimmerCurve::linear;
    return t;
}

inline Fixture fixture(int number, std::string name, std::string mode, int universe, int address,
                       std::size_t type = 0) {
    Fixture f;
    f.number = number;
    f.name = std::move(name);
    f.type = type;
    f.mode = std::move(mode);
    f.universe = universe;
    f.address = address;
    return f;
}

}  // namespace previs::test
