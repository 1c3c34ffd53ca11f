// A picture in memory: linear floating-point samples, rows top to bottom, channels interleaved.
// Gobo images, rendered frames and test references all use it.
#pragma once

#include <cassert>
#include <cstddef>
#include <vector>

namespace previs {

struct Image {
    int width = 0;
    int height = 0;
    int channels = 0;
    std::vector<float> pixels;

    Image() = default;
    Image(int w, int h, int c)
        : width(w), height(h), channels(c), pixels(std::size_t(w) * h * c, 0.0f) {}

    float& at(int x, int y, int c) {
        assert(x >= 0 && x < width && y >= 0 && y < height && c >= 0 && c < channels);
        return pixels[(std::size_t(y) * width + x) * channels + c];
    }
    float at(int x, int y, int c) const {
        assert(x >= 0 && x < width && y >= 0 && y < height && c >= 0 && c < channels);
        return pixels[(std::size_t(y) * width + x) * channels + c];
    }
    float aspect() const { return height > 0 ? float(width) / float(height) : 1.0f; }
};

// `image` stretched over width x height pixels, each the mean of the area of the image it covers
// (a box filter: exact for whole-number ratios either way, no aliasing when shrinking). The same
// size gives a copy. Precondition: both sizes at least 1 x 1.
Image resample(const Image& image, int width, int height);

}  // namespace previs
