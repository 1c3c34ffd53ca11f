#include "bench_rig.hpp"

#include <cmath>

#include "previs/core/dmx.hpp"
#include "previs/core/units.hpp"

namespace previs::bench {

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

// One dimmer channel (and one a cell), a fixed wide range of zoom, and a gobo wheel of every
// image the show has.
FixtureType bench_type(const Show& show, float flux_lm, int cells) {
    FixtureType type;
    type.manufacturer = "previs";
    type.name = "bench";
    type.zoom_min_deg = 0.5f;
    type.zoom_max_deg = 179.0f;
    type.luminous_flux_lm = flux_lm;
    Wheel wheel{"Gobos", std::vector<WheelSlot>(show.gobos.size() + 1)};
    wheel.slots[0].name = "Open";
    for (std::size_t i = 0; i < show.gobos.size(); ++i)
        wheel.slots[i + 1].name = wheel.slots[i + 1].gobo = show.gobos[i].name;
    type.gobo_wheels.push_back(std::move(wheel));
    DmxChannel dimmer;
    dimmer.attribute = Attribute::Dimmer;
    dimmer.ranges = {DmxRange{}};
    DmxMode mode{"Dimmer", 1, {dimmer}};
    if (cells > 1) {
        constexpr float kBarLength = 1.0f;
        for (int k = 0; k < cells; ++k) {
            FixtureCell cell;
            cell.name = "Pixel " + std::to_string(k + 1);
            cell.position = {kBarLength * ((float(k) + 0.5f) / float(cells) - 0.5f), 0.0f, 0.0f};
            cell.flux_share = 1.0f / float(cells);
            type.cells.push_back(std::move(cell));
            DmxChannel own = dimmer;
            own.coarse = 1 + k;
            own.cell = k;
            mode.channels.push_back(std::move(own));
        }
        mode.footprint = 1 + cells;
    }
    type.modes.push_back(std::move(mode));
    return type;
}

}  // namespace

void generate_bench_rig(Show& show, int count, bool overlap, int cells) {
    constexpr float kHeight = 6.2f;
    const glm::vec2 stage_lo{-5.0f, -3.5f}, stage_hi{5.0f, 3.5f};
    const float area = (stage_hi.x - stage_lo.x) * (stage_hi.y - stage_lo.y);
    // Each beam lights an N-th of the stage: a disc of radius r on the floor.
    const float radius = std::sqrt(area / (kPi * float(count)));
    const glm::ivec2 g = grid(count, stage_hi.x - stage_lo.x, stage_hi.y - stage_lo.y);
    // The total light stays that of eight 40,000 cd spots: each beam's intensity at the angle
    // that lights its disc from straight above.
    const float candela = 40000.0f / float(count) * 8.0f;
    const float beam_from_above = 2.0f * std::atan(radius / kHeight);
    const float flux = candela * 2.0f * kPi * (1.0f - std::cos(0.5f * beam_from_above));

    show.rig = Rig{};
    // Clear air unless --haze asks for haze: the generated rig measures the lights, and the demo
    // show's 10 % would otherwise go with it unseen.
    show.atmosphere.haze_percent = 0.0f;
    show.rig.types.push_back(bench_type(show, flux, cells));
    const int footprint = show.rig.types[0].modes[0].footprint;
    const int per_universe = kSlotsPerUniverse / footprint;
    show.fixture_states.clear();
    show.type_refs.clear();
    for (int i = 0; i < count; ++i) {
        Fixture f;
        f.number = i + 1;
        f.name = "bench " + std::to_string(i + 1);
        f.mode = "Dimmer";
        f.universe = 1 + i / per_universe;
        f.address = 1 + (i % per_universe) * footprint;
        const glm::vec2 over = cell_centre(i, g, stage_lo - glm::vec2(0.5f), stage_hi + glm::vec2(0.5f));
        f.position = {over, kHeight};
        const glm::vec2 aim = overlap ? glm::vec2(0.0f) : cell_centre(i, g, stage_lo, stage_hi);
        const glm::vec3 d = glm::normalize(glm::vec3(aim, 0.0f) - f.position);
        FixtureState s;
        // Hung: beam = (-sin pan sin tilt, cos pan sin tilt, -cos tilt).
        s.tilt_deg = degrees(std::acos(-d.z));
        s.pan_deg = degrees(std::atan2(-d.x, d.y));
        const float throw_m = glm::length(glm::vec3(aim, 0.0f) - f.position);
        s.zoom_deg = 2.0f * degrees(std::atan(radius / throw_m));
        s.color = glm::vec3(0.6f + 0.4f * float(i % 3 == 0), 0.6f + 0.4f * float(i % 3 == 1),
                            0.6f + 0.4f * float(i % 3 == 2));
        s.dimmer = 1.0f;
        s.gobos[0].slot = 1 + i % int(show.gobos.size());
        if (cells > 1) s.cells.assign(std::size_t(cells), CellState{});
        show.rig.fixtures.push_back(f);
        show.fixture_states.push_back(s);
    }
}

}  // namespace previs::bench
