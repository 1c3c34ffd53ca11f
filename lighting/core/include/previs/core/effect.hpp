// Effects as consoles run them (grandMA3 phasers, Eos effects, QLC+ EFX): a waveform on one
// parameter, or a shape traced by pan and tilt, around what the fixtures would otherwise do, with
// the members' phases spread over their order. An effect's output at time t is a pure function of
// its definition, when it started (and stopped) and t, so a replay's frame k and `replay --at`
// agree exactly, and a still can show any phase.
//
// Semantics (effect.cpp computes exactly this)
// --------------------------------------------
// Phase. Member i of n (in `members`' order) runs at cycles c_i(t) = rate_hz * (t - start) +
//   (phase_deg - offset_i) / 360, so members further along lag behind the first. offset_i =
//   spread_deg * j / m, where j and m come from the member's place as below: spread 360 spaces m
//   slots one whole period apart in all (the last is one slot before the first comes round
//   again, so a chase runs on seamlessly from the last member to the first).
//   wings W: the members are cut into W consecutive wings of s = ceil(n / W); j = i mod s, m = s;
//     every second wing runs mirrored (j = s - 1 - j), as grandMA3's MAtricks wings.
//   blocks B: B consecutive members share a slot: j = j / B, m = ceil(m / B).
//   groups G (0 = none): every G-th member shares a slot: j = j mod G, m = min(m, G), as
//     grandMA3's MAtricks groups (Eos calls them groups too).
//   Wings are taken first, then blocks, then groups.
// Direction. forward: the phase c above; reverse: -c; bounce: forward for a period then back
//   for one (the phase runs 0..1..0 over two periods).
// Waveforms w(c) over one period (the fraction x = c - floor(c)):
//   sine sin(2 pi x); triangle 0, 1, 0, -1, 0 at the quarters, straight between;
//   square +1 for x < duty, else -1; ramp_up 2x - 1; ramp_down 1 - 2x; steps: steps[floor(x * k)] of
//   k steps (absolute values, not about the centre).
// Value of a waveform: underlying + size * w, the underlying value being what the member does
//   without the effect (its centre); steps: the step value. Clamped to the type's range (a level
//   0..1, pan/tilt/zoom the type's travel). A wheel step past the end of a type's wheel wraps round
//   its slots past the open one, so one list runs over types with different wheels; a colour step
//   on a type with a colour wheel takes the slot nearest in hue, else the mixed colour.
// Shapes (position): x, y in -1..1 of the phase angle a = 2 pi x: circle (sin a, cos a), figure8
//   (sin a, sin 2a), line (sin a, sin a). degrees: pan += size * x, tilt += height * y (clamped to
//   the travel). metres: the point around + size * x along the stage's X and height * y along its
//   Y (the floor plane, Z up), each member aimed at it (aim_at, nearest its underlying pan/tilt).
// A cell member (301.2) with Dimmer or Color moves that cell's level or colour; any other
//   parameter, or a whole-fixture member, moves the fixture.
// Fades. amount(t) = min(1, (t - start) / fade_in_s) (1 with no fade in), times, once stopped at
//   `stop`, max(0, 1 - (t - stop) / fade_out_s) (0 at once with no fade out). The output blends
//   from the underlying value to the effect's by `amount` as a cue fade does (slots snap).
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "previs/core/fixture_numbers.hpp"
#include "previs/core/fixture_state.hpp"
#include "previs/core/param.hpp"
#include "previs/core/rig.hpp"

namespace previs {
struct Preset;  // preset.hpp, which needs cue.hpp and so this
}

namespace previs {

enum class Waveform : std::uint8_t { sine, triangle, square, ramp_up, ramp_down, steps };
enum class Shape : std::uint8_t { none, circle, figure8, line };  // none: a waveform on `param`
enum class ShapeSpace : std::uint8_t { degrees, metres };
enum class Direction : std::uint8_t { forward, reverse, bounce };

std::string_view waveform_name(Waveform w);
std::optional<Waveform> parse_waveform(std::string_view name);
std::string_view shape_name(Shape s);
std::optional<Shape> parse_shape(std::string_view name);
std::string_view direction_name(Direction d);
std::optional<Direction> parse_direction(std::string_view name);

// The parameters a waveform may run on: a number (pan, tilt, zoom, the levels, a wheel's indexed
// rotation) or, with steps only, a wheel slot (Gobo1, Gobo2, Prism1) or Color (colour steps).
bool waves_param(Param p);
bool steps_param(Param p);

// The bounds of an effect's fields, the same in cue files and on the command line.
inline constexpr int kMaxEffectNumber = 9999;
inline constexpr double kMaxEffectRateHz = 100.0;
inline constexpr float kMaxEffectSize = 1000.0f;      // degrees, metres or a level, either way
inline constexpr double kMaxEffectPhaseDeg = 3600.0;  // phase and spread: ten periods either way
inline constexpr int kMaxEffectDivisions = 1000;      // blocks, groups, wings
inline constexpr std::size_t kMaxEffectSteps = 256;

struct Effect {
    int number = 1;
    std::string name;
    Shape shape = Shape::none;
    Param param = Param::Dimmer;  // with Shape::none
    Waveform waveform = Waveform::sine;
    double rate_hz = 1.0;  // periods a second (> 0)
    float size = 1.0f;     // the waveform's amplitude; a shape's pan extent (degrees) or X (metres)
    // A shape's tilt extent (degrees) or Y (metres); nullopt: `size` for circle and figure8, 0 for line.
    std::optional<float> height;
    float duty = 0.5f;               // square: the fraction of the period high, 0..1
    std::vector<float> steps;        // steps on a number or a slot
    std::vector<glm::vec3> colours;  // steps on Color, linear RGB
    ShapeSpace space = ShapeSpace::degrees;
    glm::vec3 around{0.0f};  // metres: the shape's centre on stage
    // A position preset the shape goes round: in metres the point it gives each member (its own,
    // its type's or the one for all), in degrees its pan and tilt for the member instead of the
    // underlying value. A member it gives nothing (a metres shape: no point) goes round `around`
    // or its underlying value; so does every member once the preset is gone.
    std::optional<int> around_preset;
    double phase_deg = 0.0;   // offset of the whole effect
    double spread_deg = 0.0;  // over the members' slots (see above)
    int blocks = 1;
    int groups = 0;
    int wings = 1;
    Direction direction = Direction::forward;
    double fade_in_s = 0.0;
    double fade_out_s = 0.0;
    std::vector<CellRef> members;  // in the order phases follow

    float shape_height() const { return height.value_or(shape == Shape::line ? 0.0f : size); }
    // What it writes on a fixture: Pan and Tilt for a shape, else `param`.
    ParamSet params() const;

    bool operator==(const Effect&) const = default;
};

// An effect on stage: since when, and when it was told to stop (it fades out from then).
struct RunningEffect {
    Effect effect;
    double start_s = 0.0;
    std::optional<double> stop_s;
    std::optional<std::size_t> cue;  // the cue that started it (playback); nullopt: the programmer

    bool operator==(const RunningEffect&) const = default;
};

// The phase slot offset (degrees) of member `i` of `n` under spread, blocks, groups and wings.
double member_offset_deg(const Effect& e, std::size_t i, std::size_t n);
// The waveform's value at cycles c (before size): -1..1, or a step index for steps.
float waveform_value(const Effect& e, double cycles);
// How much of the effect shows at t (fades), 0..1.
float effect_amount(const RunningEffect& r, double t);
// Whether it has ended by t (stopped and faded out): it can be dropped.
bool effect_ended(const RunningEffect& r, double t);

// How `at_phase` evaluates: nullopt runs at t; a value p (0..1 of a period) puts every effect at
// phase p since its start, its fade in complete (a still's documented moment: phase 0 is the
// moment an effect starts).
struct EffectClock {
    double t = 0.0;
    std::optional<double> at_phase;
};

// Applies `r` to `states` (one per rig fixture): every member's parameters move from what they
// are to the effect's value at the clock. `held`, when given, gets the effect's params set for each
// member it moves (playback then holds them). `presets`: the show's, for shapes around one.
void apply_effect(const Rig& rig, const RunningEffect& r, EffectClock clock, std::span<FixtureState> states,
                  std::span<ParamSet> held = {}, const std::vector<Preset>* presets = nullptr);
void apply_effects(const Rig& rig, std::span<const RunningEffect> effects, EffectClock clock,
                   std::span<FixtureState> states, std::span<ParamSet> held = {},
                   const std::vector<Preset>* presets = nullptr);

// The rig changed (previous[i]: the index fixture i had before): members follow their fixtures;
// those gone are dropped. Whether any was dropped.
bool remap_effect_members(Effect& e, std::span<const std::optional<std::size_t>> previous);

}  // namespace previs
