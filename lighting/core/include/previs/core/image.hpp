// A picture in memory: linear floating-point samples, rows top to bottom, channels interleaved.
// Gobo images, rendered frames and test references all use it.
#pragma once

#include <cassert>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace previs {

struct Image {
    int width = 0;
    int height = 0;
    int channels = 0;
    std::vector<float> pixels;

    Image() = default;
    Image(int w, int h, int c) : width(w), height(h), channels(c), pixels(std::size_t(w) * h * c, 0.0f) {}

    float& at(int x, int y, int c) {
        assert(x >= 0 && x < width && y >= 0 && y < height && c >= 0 && c < channels);
        return pixels[(std::size_t(y) * width + x) * channels + c];
    }
    float at(int x, int y, int c) const {
        assert(x >= 0 && x < width && y >= 0 && y < height && c >= 0 && c < channels);
        return pixels[(std::size_t(y) * width + x) * channels + c];
    }
    float aspect() const { return height > 0 ? float(width) / float(height) : 1.0f; }

    bool operator==(const Image&) const = default;
};

// A picture as 8-bit display values (tone-mapped, sRGB-encoded), rows top to bottom, channels
// interleaved: what a display target reads back and a PNG or JPEG stores, with no float pass
// between them (a 1920x1080 frame's conversions cost more than its encoding).
struct DisplayImage {
    int width = 0;
    int height = 0;
    int channels = 0;
    std::vector<std::uint8_t> pixels;

    DisplayImage() = default;
    DisplayImage(int w, int h, int c) : width(w), height(h), channels(c), pixels(std::size_t(w) * h * c, 0) {}

    std::uint8_t at(int x, int y, int c) const {
        assert(x >= 0 && x < width && y >= 0 && y < height && c >= 0 && c < channels);
        return pixels[(std::size_t(y) * width + x) * channels + c];
    }
};

// The display values as floats in [0, 1] (v / 255, exact), for code that works on Image.
inline Image to_image(const DisplayImage& display) {
    Image image(display.width, display.height, display.channels);
    for (std::size_t i = 0; i < display.pixels.size(); ++i) image.pixels[i] = float(display.pixels[i]) / 255.0f;
    return image;
}

// `image` stretched over width x height pixels, each the mean of the area of the image it covers
// (a box filter: exact for whole-number ratios either way, no aliasing when shrinking). The same
// size gives a copy. Precondition: both sizes at least 1 x 1.
Image resample(const Image& image, int width, int height);

// A linear value sRGB-encoded (IEC 61966-2-1) as a display byte, clamped to [0, 1] first: for
// pictures a UI or a file shows without conversion.
std::uint8_t srgb_byte(float linear);

}  // namespace previs
