// A light focused by hand: a PAR or a fixed profile turns in its yoke, but no channel of its DMX
// mode drives pan or tilt, so where it points is the show's look (the show file's "look", the
// Patch tab's focus fields), within the type's travel, and DMX never moves it.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "previs/core/result.hpp"
#include "previs/core/show.hpp"

namespace previs {

// Whether a fixture of `type` in `mode` is focused by hand: its yoke has a pan or tilt travel
// that no channel of the mode drives.
bool focused_by_hand(const FixtureType& type, const DmxMode& mode);

// A focus to give: pan, tilt or both, degrees; unset: as it is.
struct ManualFocus {
    std::optional<float> pan_deg{};
    std::optional<float> tilt_deg{};
};

// The show's looks with each selected fixture (indices into show.rig.fixtures) focused to `focus`.
// Refused, changing nothing, with a line naming the fixture and the value, where a selected
// fixture is not focused by hand (a moving head's channels point it) or the value is out of its
// type's travel: "focus tilt: -150 is out of fixture 111 "FOH 1"'s travel [-135, 135]".
Result<std::vector<FixtureState>> plan_focus(const Show& show, std::span<const std::size_t> selection,
                                             const ManualFocus& focus);

}  // namespace previs
