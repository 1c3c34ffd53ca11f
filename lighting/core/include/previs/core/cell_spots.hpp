// A multi-cell fixture's lights (FixtureType::cells): the fixture's spot, as fixture_spot makes
// it, copied once a cell, each moved to its cell's place and turned to its direction.
#pragma once

#include <vector>

#include "previs/core/fixture_state.hpp"
#include "previs/core/fixture_type.hpp"
#include "previs/core/rig.hpp"
#include "previs/core/spot.hpp"

namespace previs {

// Appends the spots of fixture `f` of `type` in `state` to `out`, one a cell in the type's order
// (FixtureType::cell_count): `whole`, the fixture's spot from fixture_spot, for a type without
// cells; else one a cell, at the cell's place in the head's frame (the head as pan and tilt turn
// it), its beam along the cell's -Z (Spot::beam_turn), its candela the cell's share of the
// fixture's, its intensity and colour the fixture's times the cell's own (state.cells, where the
// mode sets them). The first cell's spot carries the fixture's body; the others have none, so a
// bar is one body with many beams.
void append_cell_spots(const Spot& whole, const Fixture& f, const FixtureType& type, const FixtureState& state,
                       std::vector<Spot>& out);

}  // namespace previs
