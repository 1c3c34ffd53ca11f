// Axis-aligned bounds of the venue: near and far planes of every camera derive from them.
#pragma once

#include <glm/glm.hpp>
#include <limits>

namespace previs {

struct Aabb {
    glm::vec3 min{std::numeric_limits<float>::max()};
    glm::vec3 max{std::numeric_limits<float>::lowest()};

    bool empty() const { return min.x > max.x; }
    void extend(const glm::vec3& p) {
        min = glm::min(min, p);
        max = glm::max(max, p);
    }
    void extend(const Aabb& b) {
        if (!b.empty()) {
            extend(b.min);
            extend(b.max);
        }
    }
    glm::vec3 center() const { return 0.5f * (min + max); }
};

}  // namespace previs
