#include "previs/core/image.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <vector>

namespace previs {

namespace {

struct Tap {
    int source;
    float weight;
};

// Per output pixel of an axis `to` long, the input pixels of an axis `from` long it covers and
// their shares of it. Computed in double: 20000 pixels into 1024 must still sum to 1.
std::vector<std::vector<Tap>> box_taps(int from, int to) {
    std::vector<std::vector<Tap>> taps(static_cast<std::size_t>(to));
    const double scale = double(from) / double(to);
    for (int d = 0; d < to; ++d) {
        const double lo = d * scale, hi = (d + 1) * scale;
        for (int s = int(std::floor(lo)); s < std::min(from, int(std::ceil(hi))); ++s) {
            const double overlap = std::min(hi, double(s + 1)) - std::max(lo, double(s));
            if (overlap > 0.0) taps[std::size_t(d)].push_back({s, float(overlap / scale)});
        }
    }
    return taps;
}

}  // namespace

Image resample(const Image& image, int width, int height) {
    assert(image.width >= 1 && image.height >= 1 && width >= 1 && height >= 1);
    if (width == image.width && height == image.height) return image;
    const int channels = image.channels;
    // Separable: rows first, then columns.
    const auto columns = box_taps(image.width, width), rows = box_taps(image.height, height);
    Image wide(width, image.height, channels);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < width; ++x)
            for (const Tap& t : columns[std::size_t(x)])
                for (int c = 0; c < channels; ++c) wide.at(x, y, c) += t.weight * image.at(t.source, y, c);
    Image out(width, height, channels);
    for (int y = 0; y < height; ++y)
        for (const Tap& t : rows[std::size_t(y)])
            for (int x = 0; x < width; ++x)
                for (int c = 0; c < channels; ++c) out.at(x, y, c) += t.weight * wide.at(x, t.source, c);
    return out;
}

std::uint8_t srgb_byte(float linear) {
    const float c = std::clamp(linear, 0.0f, 1.0f);
    const float s = c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
    return std::uint8_t(std::lround(s * 255.0f));
}

}  // namespace previs
