#include "previs/core/spread.hpp"

#include <cmath>

namespace previs {

std::vector<float> fan_values(std::size_t count, float from, float to, FanShape shape) {
    std::vector<float> out(count, from);
    if (count < 2) return out;
    const float last = float(count - 1);
    for (std::size_t i = 0; i < count; ++i) {
        float share = 0.0f;  // of the way from `from` to `to`
        switch (shape) {
            case FanShape::linear: share = float(i) / last; break;
            case FanShape::centre: share = std::abs(float(i) - 0.5f * last) / (0.5f * last); break;
            case FanShape::mirror: {
                // The member's place in its half, counted from the selection's end it is nearer.
                const std::size_t from_end = std::min(i, count - 1 - i);
                const float half_last = float((count - 1) / 2);
                share = half_last > 0.0f ? float(from_end) / half_last : 0.0f;  // two: both are ends
                break;
            }
        }
        out[i] = from + (to - from) * share;
    }
    return out;
}

std::vector<glm::vec3> points_along_line(std::size_t count, const glm::vec3& a, const glm::vec3& b) {
    std::vector<glm::vec3> out;
    for (std::size_t i = 0; i < count; ++i)
        out.push_back(count == 1 ? 0.5f * (a + b) : a + (b - a) * (float(i) / float(count - 1)));
    return out;
}

std::vector<glm::vec3> points_over_area(std::size_t count, const glm::vec3& a, const glm::vec3& b) {
    std::vector<glm::vec3> out;
    if (count == 0) return out;
    const std::size_t columns = std::size_t(std::ceil(std::sqrt(double(count))));
    const std::size_t rows = (count + columns - 1) / columns;
    for (std::size_t i = 0; i < count; ++i) {
        const float u = (float(i % columns) + 0.5f) / float(columns);
        const float v = (float(i / columns) + 0.5f) / float(rows);
        out.push_back({a.x + (b.x - a.x) * u, a.y + (b.y - a.y) * v, a.z + (b.z - a.z) * v});
    }
    return out;
}

}  // namespace previs
