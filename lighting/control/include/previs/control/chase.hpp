// The simulated console's built-in chases: effects of the one engine (previs/core/effect.hpp) on the
// chosen fixtures, so pure functions of time from the show's looks to what they do, and the slot
// writes (through encode()) that make them do it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "previs/core/fixture_state.hpp"
#include "previs/core/param.hpp"
#include "previs/core/playback.hpp"
#include "previs/core/rig.hpp"

namespace previs::control {

enum class Chase { figure8, gobo, color, wave };
std::optional<Chase> parse_chase(std::string_view name);
std::string_view chase_name(Chase chase);

// figure8: a figure8 shape (pan and tilt a 1:2 Lissajous figure about the base look) with spread
// 360, so fixture k of n runs a k/n period behind the first. gobo: steps on Gobo1 through slots 1-8
// (a wheel of fewer wraps round within each pass), color: steps on Color through six colours, a
// step every kChaseStepS, all fixtures together. wave: a sine on the dimmer about 0.5 with spread
// 360, travelling across the fixtures.
inline constexpr double kFigure8PeriodS = 4.0;
inline constexpr float kFigure8PanDeg = 25.0f;  // amplitudes
inline constexpr float kFigure8TiltDeg = 12.0f;
inline constexpr double kChaseStepS = 0.5;
inline constexpr double kWavePeriodS = 2.0;

// What a chase gives one fixture: its base look with the chase's parameters changed, and which
// parameters those are (only those its mode drives: the effect's and what it sets underneath).
struct ChaseLook {
    FixtureState state;
    ParamSet params;
};

// The looks of `fixtures` (indices into rig.fixtures; `base` holds one look per rig fixture, the
// show's fixture_states) at `t` seconds into the chase, in the order of `fixtures`. Every chase
// opens the shutter; all but wave put the dimmer at full. The gobo chase steps wheel 1 through
// its slots after the open one; the colour chase through red, yellow, green, cyan, blue and
// magenta, as the nearest colour wheel slot where the mode has a colour wheel, else mixed.
std::vector<ChaseLook> chase_looks(Chase chase, const Rig& rig, std::span<const FixtureState> base,
                                   std::span<const std::size_t> fixtures, double t);

// A cue list played console-side (console --play): what playback of `events` on `list` gives
// `fixtures` at t on the show's look `base`, every parameter of each fixture's mode (so the whole
// look goes out, not only what the cues hold). `state` gets the playback's state at t.
std::vector<ChaseLook> playback_looks(const Rig& rig, const CueList& list, std::span<const PlaybackEvent> events,
                                      std::span<const FixtureState> base, std::span<const std::size_t> fixtures,
                                      double t, PlaybackState& state);

// Function 16 writes at most this many registers.
inline constexpr std::size_t kMaxWriteRegisters = 123;

// One write request: consecutive slots of one universe, all within one fixture's footprint.
struct FootprintWrite {
    std::size_t fixture = 0;            // index into rig.fixtures
    int universe = 1;                   // from 1
    int slot = 1;                       // the first slot written, from 1
    std::vector<std::uint16_t> values;  // 0..255 each
};

// The writes that put `looks` (one per `fixtures`, as chase_looks gives them) on the network:
// each fixture's whole footprint, its channels' defaults overwritten with every parameter of its
// mode encoded from its look, in pieces of at most `max_registers`, ordered by universe and slot.
// Nothing outside the footprints of `fixtures` is written, so other fixtures keep what they have.
std::vector<FootprintWrite> chase_writes(const Rig& rig, std::span<const std::size_t> fixtures,
                                         std::span<const ChaseLook> looks,
                                         std::size_t max_registers = kMaxWriteRegisters);

}  // namespace previs::control
