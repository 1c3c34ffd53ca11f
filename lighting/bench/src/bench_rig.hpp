// The generated rig of `previs bench --fixtures N`: N hung fixtures over the stage whose lit area
// stays constant as N grows (each aimed at its own point of a grid on the stage floor, beams
// narrower as N grows), or, with `overlap`, all aimed at the stage centre (the worst case).
#pragma once

#include <vector>

#include "previs/core/show.hpp"

namespace previs::bench {

// Replaces the show's rig with the generated one: N fixtures of one generated type whose gobo
// wheel holds every image of show.gobos, each fixture showing the next, at full, patched one
// DMX slot each from universe 1 address 1. With `cells` > 1 the type is a pixel bar of that many
// cells along 1 m (a master dimmer and one dimmer a cell, patched back to back): each fixture's
// light split evenly among its cells, so that N x C lights draw the light of N. The show's air
// becomes clear (haze 0 %).
void generate_bench_rig(Show& show, int count, bool overlap, int cells = 1);

}  // namespace previs::bench
