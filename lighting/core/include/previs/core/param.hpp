// A fixture's parameters as the stage merges, records and fades them: each is one independent part
// of a FixtureState, named after the GDTF attribute that drives it (Gobo1Pos holds the indexed
// rotation and the spin; Color holds the filter colour and the colour wheel slot it came from).
// Cells holds every cell's level and colour of a multi-cell fixture at once: a source that sets
// one cell holds them all, so the merge and the fades stay per parameter.
//
// One table (kParams, in param.cpp) says all there is to know about a parameter: its name, group,
// blend, range, wheel and the FixtureState fields it owns. Copying, comparing and fading
// parameters, cue files and the wheel a channel selects all read it, so adding a parameter takes
// its enumerator here, its row there and its FixtureState fields, nothing else. (A DMX channel
// that drives it is the Attribute's business: decode and encode in dmx.cpp, mode_params.)
#pragma once

#include <array>
#include <bitset>
#include <cstddef>
#include <optional>
#include <string_view>

#include "previs/core/fixture_state.hpp"
#include "previs/core/fixture_type.hpp"

namespace previs {

enum class Param : std::uint8_t {
    Pan,
    Tilt,
    Zoom,
    Dimmer,
    Color,
    Gobo1,
    Gobo1Pos,
    Gobo2,
    Gobo2Pos,
    Prism1,
    Prism1Pos,
    Focus1,
    Iris,
    Frost1,
    Shutter1,
    Haze1,
    Fan1,
    Cells,
};
inline constexpr std::size_t kParamCount = 18;
using ParamSet = std::bitset<kParamCount>;
inline constexpr ParamSet kAllParams{(1u << kParamCount) - 1};

// Consoles time these groups separately (a cue's position, colour, beam and intensity times). A
// hazer's output and fan are levels, timed with intensity: a cue brings the haze in as it does
// the light.
enum class ParamGroup : std::uint8_t { position, color, beam, intensity };

// How a fade moves a parameter, and so which fields it has and how a cue file writes it. Numbers
// interpolate linearly; slots and the shutter's mode snap to the target as the fade starts.
enum class Blend : std::uint8_t {
    degrees,   // an angle: value
    level,     // 0..1: value
    rgb,       // a linear RGB filter, and the colour wheel slot it came from (which snaps)
    slot,      // a wheel slot, and a gobo's shake rate, which snaps with it
    rotation,  // a wheel's indexed angle (value) and spin in rpm (rate)
    shutter,   // open, closed or strobing, and the strobe's rate, which snaps with it
    cells,     // every cell's level and colour (FixtureState::cells), each interpolating
};
// Whether the parameter's numbers snap too: a rate only means something with its slot or mode.
constexpr bool snaps(Blend b) { return b == Blend::slot || b == Blend::shutter; }

// A wheel of a fixture type that a parameter selects a slot of or turns.
enum class TypeWheel : std::uint8_t { none, color, gobo1, gobo2, prism };
// Null for none and where the type lacks the wheel.
const Wheel* type_wheel(const FixtureType& type, TypeWheel w);

// A FixtureState field that a parameter owns: a member, or a member of one of its gobo wheels'
// states. Empty where the parameter owns none of that kind. Member pointers rather than accessor
// functions: playback copies and compares params of every fixture, and an offset costs nothing.
template <typename T>
class Field {
public:
    constexpr Field() = default;
    constexpr Field(T FixtureState::*member) : member_(member) {}
    // gobos[wheel].*member
    constexpr Field(std::size_t wheel, T GoboState::*member) : gobo_member_(member), wheel_(wheel) {}

    T& operator()(FixtureState& s) const { return member_ ? s.*member_ : s.gobos[wheel_].*gobo_member_; }
    const T& operator()(const FixtureState& s) const { return member_ ? s.*member_ : s.gobos[wheel_].*gobo_member_; }
    constexpr explicit operator bool() const { return member_ || gobo_member_; }

private:
    T FixtureState::*member_ = nullptr;
    T GoboState::*gobo_member_ = nullptr;
    std::size_t wheel_ = 0;
};

struct ParamTraits {
    std::string_view name;  // the GDTF attribute's name; cue files key values by it
    ParamGroup group = ParamGroup::beam;
    Blend blend = Blend::level;
    // The values a degrees or level parameter takes on a type (its travel, or 0..1); null for the
    // others, whose cue file shapes bound their parts.
    glm::vec2 (*range)(const FixtureType&) = nullptr;
    TypeWheel wheel = TypeWheel::none;  // the wheel it selects a slot of or turns
    // The channel that drives it (Color's mixing channels drive it too): its wheel is the one a
    // channel of this attribute selects or turns.
    Attribute attribute = Attribute::Dimmer;
    bool hazer_only = false;  // only a hazer (a type with a haze output) has it
    // Its fields in FixtureState, in the order copy and compare visit them. (The initializers
    // keep GCC from warning of the fields a row leaves out.)
    Field<float> value{};  // the number: an angle, a level, a wheel's indexed rotation
    Field<float> rate{};   // with it: a spin in rpm, a shake or a strobe in Hz
    Field<int> slot{};
    Field<glm::vec3> rgb{};
    Field<ShutterMode> mode{};
    Field<std::vector<CellState>> cells{};
};

// The table, in the enum's order (param.cpp).
extern const std::array<ParamTraits, kParamCount> kParams;
inline const ParamTraits& param_traits(Param p) { return kParams[static_cast<std::size_t>(p)]; }
inline std::string_view param_name(Param p) { return param_traits(p).name; }
inline ParamGroup param_group(Param p) { return param_traits(p).group; }
std::optional<Param> parse_param(std::string_view name);
inline ParamSet param_bit(Param p) { return ParamSet{1ull << static_cast<unsigned>(p)}; }

// Copies one parameter's fields from `from` into `to`.
void copy_param(Param p, const FixtureState& from, FixtureState& to);
// Whether `a` and `b` agree on the parameter's fields.
bool same_param(Param p, const FixtureState& a, const FixtureState& b);
// Moves `out`'s fields of the parameter `progress` (0..1) of the way to `to`'s, as its blend says.
void blend_param(Param p, const FixtureState& to, float progress, FixtureState& out);

// The wheel that a channel of attribute `a` selects a slot of (Color1, Gobo1, Gobo2, Prism1);
// null for the other attributes and where the type lacks the wheel.
const Wheel* selected_wheel(const FixtureType& type, Attribute a);
// The wheel that a channel of attribute `a` selects a slot of or turns (Gobo1PosRotate turns the
// first gobo wheel); none for the other attributes.
TypeWheel attribute_wheel(Attribute a);

// The parameters a DMX mode drives: those decode() writes from its channels. A gobo wheel channel
// with a spin range drives the wheel's rotation too; any colour channel drives Color.
ParamSet mode_params(const DmxMode& mode);

}  // namespace previs
