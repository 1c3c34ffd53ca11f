// Photographic exposure, as Filament defines it: the display value of one cd/m^2 for a camera
// set to EV100 (ISO 100). EV100 6 suits a stage at a few hundred lux.
#pragma once

#include <cmath>

namespace previs {

inline float exposure_from_ev100(float ev100) { return 1.0f / (1.2f * std::exp2(ev100)); }

}  // namespace previs
