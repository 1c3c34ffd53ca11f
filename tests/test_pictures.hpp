// What the GL tests that compare pictures with CPU computations share: images made from a
// function, a pixel as doubles, and the share of pixels that match.
#pragma once

#include <algorithm>
#include <functional>
#include <glm/glm.hpp>

#include "previs/core/image.hpp"

namespace previs::test {

// An RGB image whose texel centres take f(u, v), u and v in (0, 1), rows top to bottom.
inline Image filled(int w, int h, const std::function<glm::vec3(double, double)>& f) {
    Image img(w, h, 3);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const glm::vec3 c = f((x + 0.5) / w, (y + 0.5) / h);
            for (int k = 0; k < 3; ++k) img.at(x, y, k) = c[k];
        }
    return img;
}

inline glm::dvec3 pixel(const Image& image, int x, int y) {
    return {image.at(x, y, 0), image.at(x, y, 1), image.at(x, y, 2)};
}

struct Share {
    int considered = 0;
    int matching = 0;
    int edges = 0;  // left out as edges the pixel cannot resolve, where a test does that
    double value() const { return double(matching) / std::max(considered, 1); }
};

}  // namespace previs::test
