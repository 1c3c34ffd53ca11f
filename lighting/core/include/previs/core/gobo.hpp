// A gobo image with the name wheel slots give it (WheelSlot::gobo), loaded once and shared by the
// spots that use it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "previs/core/image.hpp"

namespace previs {

struct Gobo {
    std::string name;
    Image image;  // linear RGB transmission, 0 = opaque

    bool operator==(const Gobo&) const = default;
};

// Gobo images shared and immutable, so that copies of what holds them (a rig in the undo history)
// copy no pixels; equal when the images are.
struct SharedGobos {
    std::shared_ptr<const std::vector<Gobo>> images;

    std::size_t size() const { return images ? images->size() : 0; }
    const Gobo* find(const std::string& name) const {
        if (images)
            for (const Gobo& g : *images)
                if (g.name == name) return &g;
        return nullptr;
    }
    bool operator==(const SharedGobos& o) const {
        return size() == o.size() && (size() == 0 || images == o.images || *images == *o.images);
    }
};

}  // namespace previs
