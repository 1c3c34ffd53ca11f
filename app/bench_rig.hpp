// The generated rig of `previs bench --fixtures N`: N hung spots over the stage whose lit area
// stays constant as N grows (each aimed at its own point of a grid on the stage floor, beams
// narrower as N grows), or, with `overlap`, all aimed at the stage centre (the worst case).
#pragma once

#include <vector>

#include "previs/core/show.hpp"

namespace previs::app {

// Replaces the show's spots with the generated ones, using the show's gobos in turn.
void generate_bench_rig(Show& show, int count, bool overlap);

}  // namespace previs::app
