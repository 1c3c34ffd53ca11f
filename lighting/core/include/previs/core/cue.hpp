// Cues as theatre consoles keep them: numbered (1, 1.5, 2), timed (fade, delay, per group, an
// optional follow), each storing values per fixture and parameter in physical units. A list
// tracks (a cue stores changes; values carry forward until changed) or is cue-only.
#pragma once

#include <array>
#include <compare>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "previs/core/effect.hpp"
#include "previs/core/fixture_state.hpp"
#include "previs/core/param.hpp"
#include "previs/core/preset_feature.hpp"

namespace previs {

// A decimal cue number, kept in thousandths so that order and equality are exact.
struct CueNumber {
    int thousandths = 0;

    // "1", "1.5", "12.125", "0.5"; nullopt for anything else (a sign, more than three decimals, an
    // exponent, spaces, a number too large for thousandths in an int).
    static std::optional<CueNumber> parse(std::string_view text);
    static CueNumber whole(int n) { return {n * 1000}; }
    std::string text() const;  // "1", "1.5", "12.125"
    auto operator<=>(const CueNumber&) const = default;
};

// The longest time a cue gives (a fade, a delay, a follow, an effect's fade): a day.
inline constexpr double kMaxCueSeconds = 86400.0;

struct Timing {
    double fade_s = 0.0;
    double delay_s = 0.0;
    double end_s() const { return delay_s + fade_s; }

    bool operator==(const Timing&) const = default;
};

// What a cue records of one fixture.
struct CueFixture {
    std::size_t fixture = 0;  // index into rig.fixtures
    ParamSet params;          // the parameters it records
    FixtureState values;      // their values (the others are unused)
    // The features whose values come from presets: `params` holds of such a feature exactly what
    // the preset gives the fixture (resolve_presets, preset.hpp), and a preset's edit changes them.
    PresetRefs presets{};

    bool operator==(const CueFixture&) const = default;
};

struct Cue {
    CueNumber number;
    std::string label;
    Timing timing{3.0, 0.0};
    std::optional<double> follow_s;                     // GO on to the next cue by itself this long after this cue's GO
    std::array<std::optional<Timing>, 4> group_timing;  // by ParamGroup; unset: `timing`
    std::vector<CueFixture> fixtures;                   // ascending fixture index, at most one entry each
    // Effects the cue starts (each number once) and the numbers it stops; which run at a cue is
    // cue_effects'. Empty in files written before effects.
    std::vector<Effect> effects;
    std::vector<int> stop_effects;

    Timing timing_of(ParamGroup group) const { return group_timing[static_cast<std::size_t>(group)].value_or(timing); }
    // The longest delay + fade of its groups: when every fade of the cue is complete.
    double duration_s() const;

    bool operator==(const Cue&) const = default;
};

enum class CueMode { tracking, cue_only };

struct CueList {
    CueMode mode = CueMode::tracking;
    // A fixture that is dark in a cue and lit in the next takes the next cue's position, colour
    // and beam while dark, once its intensity fade is complete.
    bool move_in_black = false;
    double back_fade_s = 1.0;  // BACK fades to the previous cue in this time
    std::vector<Cue> cues;     // ascending numbers

    std::optional<std::size_t> find(CueNumber number) const;

    bool operator==(const CueList&) const = default;
};

// The full look a cue asks for: per fixture, the parameters playback holds there and their values
// (tracking: everything recorded in this cue or earlier ones, the latest value winning; cue-only:
// this cue's own values). `base` (the show's look) fills what no cue recorded.
struct Look {
    std::vector<ParamSet> params;      // per rig fixture
    std::vector<FixtureState> values;  // per rig fixture
    // Per rig fixture: the params held from the next cue by move-in-black (a subset of `params`).
    // Playback times them after the cue's intensity fade, so the head moves only once it is dark.
    std::vector<ParamSet> moved_in_black;
};
Look cue_look(const CueList& list, std::size_t cue, std::span<const FixtureState> base);
// The looks of several cues (one per entry of `cues`, in that order), in one pass over the list:
// tracking makes each look depend on every cue before it.
std::vector<Look> cue_looks(const CueList& list, std::span<const std::size_t> cues, std::span<const FixtureState> base);

// One fixture's part of a look.
struct FixtureLook {
    ParamSet params;
    FixtureState values;
    ParamSet moved_in_black;
};
// Fixture `fixture`'s part of the looks of `cues` (ascending, no repeats), one entry of `out` per
// cue, `base` being that fixture's base state. Playback evaluates a fixture at a time this way
// every frame, without building whole looks.
void fixture_looks(const CueList& list, std::span<const std::size_t> cues, std::size_t fixture,
                   const FixtureState& base, std::span<FixtureLook> out);

// The effects running at cue `cue` (cue index, index into its effects), by ascending number:
// tracking, for each number the latest cue up to `cue` that starts or stops it, if it starts it;
// cue-only, the cue's own effects.
struct CueEffectRef {
    std::size_t cue = 0;
    std::size_t effect = 0;
    bool operator==(const CueEffectRef&) const = default;
};
std::vector<CueEffectRef> cue_effects(const CueList& list, std::size_t cue);

}  // namespace previs
