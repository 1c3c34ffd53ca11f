#include "previs/core/cell_spots.hpp"

#include <algorithm>
#include <string>

#include "previs/core/projector.hpp"

namespace previs {

void append_cell_spots(const Spot& whole, const Fixture& f, const FixtureType& type, const FixtureState& state,
                       std::vector<Spot>& out) {
    if (type.cells.empty()) {
        out.push_back(whole);
        return;
    }
    // The frame the cells' places are given in: the model's head where the type has a model (as
    // fixture_spot places its lens), else the simple head, whose lens is at the fixture's position.
    const glm::mat4 head = type.model
                               ? model_pose(*type.model, f.position, f.mounting_deg, whole.pan_deg, whole.tilt_deg).head
                               : head_transform(f.position, f.mounting_deg, whole.pan_deg, whole.tilt_deg);
    for (std::size_t k = 0; k < type.cells.size(); ++k) {
        const FixtureCell& cell = type.cells[k];
        const CellState own = k < state.cells.size() ? state.cells[k] : CellState{};
        Spot s = whole;
        s.name = whole.name + "." + std::to_string(k + 1);
        s.position = glm::vec3(head * glm::vec4(cell.position, 1.0f));
        s.beam_turn = cell.orientation;
        s.candela = whole.candela * std::clamp(cell.flux_share, 0.0f, 1.0f);
        s.intensity = whole.intensity * std::clamp(own.dimmer, 0.0f, 1.0f);
        s.color = whole.color * glm::clamp(own.color, glm::vec3(0.0f), glm::vec3(1.0f));
        if (k > 0) {
            s.body_size = glm::vec3(0.0f);
            s.model = {};
            s.body_is_box = false;
        }
        out.push_back(std::move(s));
    }
}

}  // namespace previs
