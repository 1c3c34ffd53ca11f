// Moving heads as the renderer sees them: a fixture's physical state at one instant (spin, shake
// and strobe evaluated on the injected clock) mapped onto the Spot that spot.hpp describes.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>

#include "previs/core/fixture_state.hpp"
#include "previs/core/fixture_type.hpp"
#include "previs/core/photometry.hpp"
#include "previs/core/rig.hpp"
#include "previs/core/spot.hpp"

namespace previs {

// A strobing shutter is open for this part of each period, from phase 0.
inline constexpr double kStrobeDuty = 0.1;
// A shaking gobo swings this far either side of its indexed rotation.
inline constexpr float kShakeAmplitudeDeg = 8.0f;

// The shutter's mean transmission over the exposure [time_s, time_s + exposure_s]: open 1,
// closed 0, strobe the exact integral of flashes of kStrobeDuty at strobe_hz divided by the
// exposure (exposure_s = 0: the value at time_s). A strobe at 0 Hz or less stays open.
float shutter_transmission(ShutterMode mode, float strobe_hz, double time_s, double exposure_s);

// Finds a gobo image (gobos/NAME.png) by name in the show's gobos.
using GoboLookup = std::function<std::optional<std::size_t>(const std::string&)>;

// The spot a fixture of `type` in `state` draws at time_s, averaged over exposure_s for the
// strobe. Its beam and field angles are the type's at the state's zoom (zoom_angles), widened by
// frost (frosted), its candela the type's flux over that profile (beam_candela). The open
// gobo slot is the image "open"; a name the lookup lacks falls back to "open", then to index 0.
// Rotations include spin and shake at time_s. A type of no luminous flux (a hazer) gives a dark
// spot (candela and intensity 0) whose body is a box.
Spot fixture_spot(const Fixture& f, const FixtureType& type, const FixtureState& state, double time_s,
                  double exposure_s, const GoboLookup& gobo_index);

// The state the mode's channel defaults decode to; zoom_deg is the type's narrowest when the
// mode has no Zoom channel, and the dimmer at full when it has no Dimmer channel of the whole
// fixture (an RGB mode of an LED PAR, a strobe's rate-only mode, a pixel bar of per-cell dimmers).
// Its numbers are the shortest decimals of the same DMX values (a 16-bit pan's centre is 0, not
// 0.004119936 degrees), so that a look saved from it reads as a designer writes one.
FixtureState home_state(const FixtureType& type, const DmxMode& mode);

}  // namespace previs
