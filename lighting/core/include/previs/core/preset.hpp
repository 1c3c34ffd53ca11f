// Presets (palettes) as consoles pool them: per feature (preset_feature.hpp) and numbered
// ("position 3"), optionally named, each holding values per fixture and per fixture type (a type's
// value serves every fixture of the type without its own). A position preset may hold points on
// stage instead of pan and tilt, one per fixture or type or one for all, aimed at with aim_at
// whenever the preset is used, so that it stays right when a fixture is re-hung or the rig is
// opened in another venue. Cues and the programmer refer to presets (PresetRefs in CueFixture);
// resolve_presets gives them the values. Presets hold fixture indices and follow rig edits
// (remap_presets); files name fixtures by number and types by name (docs/show-format.md).
#pragma once

#include <cstddef>
#include <glm/glm.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "previs/core/cue.hpp"
#include "previs/core/fixture_state.hpp"
#include "previs/core/param.hpp"
#include "previs/core/preset_feature.hpp"
#include "previs/core/result.hpp"
#include "previs/core/rig.hpp"

namespace previs {

inline constexpr int kMaxPresetNumber = 9999;

// What a preset gives a fixture, or every fixture of a type.
struct PresetValue {
    ParamSet params{};      // some of the preset's feature's params (feature_params)
    FixtureState values{};  // their values, within the fixture's type's ranges
    // A position preset's point on stage instead of Pan and Tilt (params then empty): the fixture
    // aims its beam through it.
    std::optional<glm::vec3> point{};

    bool operator==(const PresetValue&) const = default;
};
struct FixturePresetValue {
    std::size_t fixture = 0;  // index into rig.fixtures
    PresetValue value{};
    bool operator==(const FixturePresetValue&) const = default;
};
struct TypePresetValue {
    std::size_t type = 0;  // index into rig.types
    PresetValue value{};
    bool operator==(const TypePresetValue&) const = default;
};

struct Preset {
    Feature feature = Feature::intensity;
    int number = 1;  // 1..kMaxPresetNumber, unique among the feature's presets
    std::string name{};
    std::vector<FixturePresetValue> fixtures{};  // ascending fixture, each once
    std::vector<TypePresetValue> types{};        // ascending type, each once
    // Position only: the point every fixture without a value of its own or of its type aims at.
    std::optional<glm::vec3> point{};

    bool operator==(const Preset&) const = default;
};

// "position preset 3", as messages name it.
std::string preset_text(Feature feature, int number);

// The preset of `presets` (kept in feature then number order) numbered `number` in `feature`'s
// pool, or null.
const Preset* find_preset(std::span<const Preset> presets, Feature feature, int number);

// What a preset gives one fixture: some params of its feature and their values.
struct PresetValues {
    ParamSet params{};
    FixtureState values{};
};
// What `preset` gives rig fixture `fixture`: its own value, else its type's, else the point for
// all. A point becomes the pan and tilt aim_at gives (of its solutions the one nearest
// pan = tilt = 0, so that it does not depend on where the head is); nullopt where the preset
// gives the fixture nothing or the fixture cannot reach the point.
std::optional<PresetValues> preset_values(const Preset& preset, const Rig& rig, std::size_t fixture);

// The point on stage a position preset gives rig fixture `fixture` (its own, its type's, else the
// one for all); nullopt where it gives pan and tilt values or nothing.
std::optional<glm::vec3> preset_point(const Preset& preset, const Rig& rig, std::size_t fixture);

// A preset as the rig can hold it: a number in range, fixtures and types in the rig, each once
// and in order, params of its feature only (never Cells), values within each type's ranges and
// wheels, points only in a position preset and never beside Pan or Tilt. The first problem, as
// one line naming the preset and the fixture or type ("position preset 3: fixture 101: Pan 400 is
// out of range [-270, 270]").
Result<void> check_preset(const Preset& preset, const Rig& rig);

// Edits of a show's presets (in feature then number order), each refused as one line, changing
// nothing. set puts `preset` (check_preset) in place of the one of its feature and number, or adds
// it; merge adds `preset`'s values to the one of its feature and number (a fixture's or a type's
// value replacing the one it had, its point the point for all), or adds it; delete and rename need
// the preset ("no position preset 3").
Result<void> set_preset(std::vector<Preset>& presets, const Rig& rig, Preset preset);
Result<void> merge_preset(std::vector<Preset>& presets, const Rig& rig, const Preset& preset);
Result<void> delete_preset(std::vector<Preset>& presets, Feature feature, int number);
Result<void> rename_preset(std::vector<Preset>& presets, Feature feature, int number, std::string name);

// The rig changed: previous[i] is the index rig fixture i had before (nullopt: new). Fixtures'
// values follow their fixtures; those of fixtures no longer in the rig are dropped. Whether any was.
bool remap_presets(std::vector<Preset>& presets, std::span<const std::optional<std::size_t>> previous);

// The first preset `refs` names that `presets` lacks, as (feature, number).
std::optional<std::pair<Feature, int>> missing_preset(const PresetRefs& refs, std::span<const Preset> presets);

// Each fixture's values of a feature it refers to a preset for become what the preset gives it
// now (preset_values; nothing of the feature where it gives nothing). A reference to a preset
// `presets` lacks is left as it is (missing_preset finds those first). Whether any value changed.
bool resolve_presets(CueFixture& entry, const Rig& rig, std::span<const Preset> presets);
bool resolve_presets(std::vector<CueFixture>& fixtures, const Rig& rig, std::span<const Preset> presets);
bool resolve_presets(CueList& list, const Rig& rig, std::span<const Preset> presets);

// References to preset `number` of `feature` are dropped: the values they gave stay, as values
// (a deleted preset leaves its cues looking as they did); a cue's effect around a deleted
// position preset goes round its own `around` then. Whether there were any.
bool unlink_preset(CueList& list, Feature feature, int number);

// What the programmer took from presets: per fixture, the references and the values they gave
// (`applied`, ascending fixture). Each entry of `held` (the programmer's values, as record takes
// them) gets the references whose values it still holds exactly and alone in their feature; a
// feature changed since, or with other values beside the preset's, records as values.
void carry_presets(std::vector<CueFixture>& held, std::span<const CueFixture> applied);

}  // namespace previs
