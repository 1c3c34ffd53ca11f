#include "bench_rig.hpp"

#include <cmath>

#include "previs/core/units.hpp"

namespace previs::app {

namespace {

// Column and row counts of a grid of at least `count` cells over a w x h area.
glm::ivec2 grid(int count, float w, float h) {
    const int columns = std::max(1, int(std::ceil(std::sqrt(count * w / h))));
    return {columns, (count + columns - 1) / columns};
}

glm::vec2 cell_centre(int i, glm::ivec2 g, glm::vec2 lo, glm::vec2 hi) {
    const glm::vec2 f{(float(i % g.x) + 0.5f) / float(g.x), (float(i / g.x) + 0.5f) / float(g.y)};
    return lo + f * (hi - lo);
}

}  // namespace

void generate_bench_rig(Show& show, int count, bool overlap) {
    constexpr float kHeight = 6.2f;
    const glm::vec2 stage_lo{-5.0f, -3.5f}, stage_hi{5.0f, 3.5f};
    const float area = (stage_hi.x - stage_lo.x) * (stage_hi.y - stage_lo.y);
    // Each beam lights an N-th of the stage: a disc of radius r on the floor.
    const float radius = std::sqrt(area / (kPi * float(count)));
    const glm::ivec2 g = grid(count, stage_hi.x - stage_lo.x, stage_hi.y - stage_lo.y);
    show.spots.clear();
    for (int i = 0; i < count; ++i) {
        Spot s;
        s.name = "bench " + std::to_string(i + 1);
        const glm::vec2 over = cell_centre(i, g, stage_lo - glm::vec2(0.5f), stage_hi + glm::vec2(0.5f));
        s.position = {over, kHeight};
        const glm::vec2 aim = overlap ? glm::vec2(0.0f) : cell_centre(i, g, stage_lo, stage_hi);
        const glm::vec3 d = glm::normalize(glm::vec3(aim, 0.0f) - s.position);
        // Hung: beam = (-sin pan sin tilt, cos pan sin tilt, -cos tilt).
        s.tilt_deg = degrees(std::acos(-d.z));
        s.pan_deg = degrees(std::atan2(-d.x, d.y));
        const float throw_m = glm::length(glm::vec3(aim, 0.0f) - s.position);
        s.beam_angle_deg = 2.0f * degrees(std::atan(radius / throw_m));
        s.color = glm::vec3(0.6f + 0.4f * float(i % 3 == 0), 0.6f + 0.4f * float(i % 3 == 1), 0.6f + 0.4f * float(i % 3 == 2));
        s.candela = 40000.0f / float(count) * 8.0f;
        s.gobo_index = std::size_t(i) % show.gobos.size();
        s.gobo = show.gobos[s.gobo_index].name;
        show.spots.push_back(s);
    }
}

}  // namespace previs::app
