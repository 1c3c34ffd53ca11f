// An image of noise for the tests that write images: noise compresses badly, so a PNG of it is
// about as large as its pixels (what a file-size limit or a slow disk needs to bite).
#pragma once

#include <cstdint>

#include "previs/core/image.hpp"

namespace previs::test {

inline DisplayImage noise(int width, int height) {
    DisplayImage image(width, height, 3);
    unsigned state = 12345;
    for (std::uint8_t& v : image.pixels) {
        state = state * 1103515245u + 12345u;
        v = std::uint8_t(state >> 16);
    }
    return image;
}

}  // namespace previs::test
