#include "previs/core/preset_feature.hpp"

namespace previs {

namespace {

constexpr std::array<std::string_view, kFeatureCount> kFeatureNames{"intensity", "position", "color", "beam", "focus"};

}  // namespace

std::optional<Feature> feature_of(Param p) {
    switch (p) {
        case Param::Dimmer:
        case Param::Haze1:
        case Param::Fan1: return Feature::intensity;
        case Param::Pan:
        case Param::Tilt: return Feature::position;
        case Param::Color: return Feature::color;
        case Param::Gobo1:
        case Param::Gobo1Pos:
        case Param::Gobo2:
        case Param::Gobo2Pos:
        case Param::Prism1:
        case Param::Prism1Pos:
        case Param::Iris:
        case Param::Frost1:
        case Param::Shutter1: return Feature::beam;
        case Param::Zoom:
        case Param::Focus1: return Feature::focus;
        case Param::Cells: break;
    }
    return std::nullopt;
}

ParamSet feature_params(Feature f) {
    ParamSet params;
    for (std::size_t p = 0; p < kParamCount; ++p)
        if (feature_of(Param(p)) == f) params.set(p);
    return params;
}

std::string_view feature_name(Feature f) { return kFeatureNames[std::size_t(f)]; }

std::optional<Feature> parse_feature(std::string_view name) {
    if (name == "colour") return Feature::color;
    for (const Feature f : kFeatures)
        if (feature_name(f) == name) return f;
    return std::nullopt;
}

}  // namespace previs
