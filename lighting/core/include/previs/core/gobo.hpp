// A gobo image with the name wheel slots give it (WheelSlot::gobo), loaded once and shared by the
// spots that use it.
#pragma once

#include <string>

#include "previs/core/image.hpp"

namespace previs {

struct Gobo {
    std::string name;
    Image image;  // linear RGB transmission, 0 = opaque

    bool operator==(const Gobo&) const = default;
};

}  // namespace previs
