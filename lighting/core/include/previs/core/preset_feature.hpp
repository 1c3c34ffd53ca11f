// The features presets (palettes) are kept by, as consoles pool them: intensity, position, colour,
// beam and focus, each a fixed set of parameters (GDTF's feature groups: Dimmer, Position, Color,
// Beam with Gobo folded in as Eos's beam palettes hold gobos, Focus), and a fixture's references
// to presets, per feature, as a cue or the programmer keeps them.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

#include "previs/core/param.hpp"

namespace previs {

enum class Feature : std::uint8_t { intensity, position, color, beam, focus };
inline constexpr std::size_t kFeatureCount = 5;
inline constexpr std::array<Feature, kFeatureCount> kFeatures{Feature::intensity, Feature::position, Feature::color,
                                                              Feature::beam, Feature::focus};

// intensity: Dimmer, Haze1, Fan1 (a hazer's levels, timed with intensity); position: Pan, Tilt;
// color: Color; beam: Gobo1, Gobo1Pos, Gobo2, Gobo2Pos, Prism1, Prism1Pos, Iris, Frost1, Shutter1;
// focus: Zoom, Focus1. Cells belong to no feature: presets do not hold a fixture's cells.
ParamSet feature_params(Feature f);
// The feature a parameter belongs to; nullopt for Cells.
std::optional<Feature> feature_of(Param p);
// "intensity", "position", "color", "beam", "focus": how files and messages name it.
std::string_view feature_name(Feature f);
// A feature's name as feature_name gives it, or "colour".
std::optional<Feature> parse_feature(std::string_view name);

// Per feature, the preset number a fixture's values of that feature come from (none: its own
// values). Where a number is set, the fixture's values of the feature are exactly what the preset
// gives it (resolve_presets, preset.hpp): a feature comes wholly from a preset or from values.
struct PresetRefs {
    std::array<std::optional<int>, kFeatureCount> number{};

    std::optional<int>& operator[](Feature f) { return number[std::size_t(f)]; }
    const std::optional<int>& operator[](Feature f) const { return number[std::size_t(f)]; }
    bool any() const {
        for (const auto& n : number)
            if (n) return true;
        return false;
    }
    bool operator==(const PresetRefs&) const = default;
};

}  // namespace previs
