// A texture's mip chain as GL sizes it, built on the CPU from the image itself: each level half
// the one above on each side (at least 1), box-filtered from it (core resample). The renderer's gobo
// array and the UI's thumbnails upload their levels so (glGenerateTextureMipmap's blits are compiled
// anew in every process by llvmpipe, about 75 ms).
#pragma once

#include <algorithm>
#include <cmath>

#include "previs/core/image.hpp"

namespace previs {

// The levels of a full chain for a base level of width x height: down to 1 x 1.
inline int mip_levels(int width, int height) {
    return 1 + int(std::floor(std::log2(float(std::max({width, height, 1})))));
}

// The level below `level`.
inline Image next_mip_level(const Image& level) {
    return resample(level, std::max(level.width / 2, 1), std::max(level.height / 2, 1));
}

}  // namespace previs
