// A fixture's parameters as the stage merges, records and fades them: each is one independent part
// of a FixtureState, named after the GDTF attribute that drives it (Gobo1Pos holds the indexed
// rotation and the spin; Color holds the filter colour and the colour wheel slot it came from).
#pragma once

#include <bitset>
#include <cstddef>
#include <optional>
#include <string_view>

#include "previs/core/fixture_state.hpp"
#include "previs/core/fixture_type.hpp"

namespace previs {

enum class Param : std::uint8_t {
    Pan, Tilt, Zoom, Dimmer, Color,
    Gobo1, Gobo1Pos, Gobo2, Gobo2Pos, Prism1, Prism1Pos,
    Focus1, Iris, Frost1, Shutter1,
    Haze1, Fan1,
};
inline constexpr std::size_t kParamCount = 17;
using ParamSet = std::bitset<kParamCount>;
inline constexpr ParamSet kAllParams{(1u << kParamCount) - 1};

// Consoles time these groups separately (a cue's position, colour, beam and intensity times). A
// hazer's output and fan are levels, timed with intensity: a cue brings the haze in as it does
// the light.
enum class ParamGroup : std::uint8_t { position, color, beam, intensity };

std::string_view param_name(Param p);
std::optional<Param> parse_param(std::string_view name);
ParamGroup param_group(Param p);
inline ParamSet param_bit(Param p) { return ParamSet{1ull << static_cast<unsigned>(p)}; }

// Copies one parameter's fields from `from` into `to`.
void copy_param(Param p, const FixtureState& from, FixtureState& to);
// Whether `a` and `b` agree on the parameter's fields.
bool same_param(Param p, const FixtureState& a, const FixtureState& b);

// The parameters a DMX mode drives: those decode() writes from its channels. A gobo wheel channel
// with a spin range drives the wheel's rotation too; any colour channel drives Color.
ParamSet mode_params(const DmxMode& mode);

}  // namespace previs
