#include "previs/core/fixture_type.hpp"

#include <array>
#include <cstddef>
#include <utility>
#include <vector>

#include "previs/core/text.hpp"

namespace previs {

namespace {

// In the enum's order: attribute_name indexes it, parse_attribute searches it.
constexpr std::array<std::pair<Attribute, std::string_view>, 25> kAttributeNames{{
    {Attribute::Pan, "Pan"},
    {Attribute::Tilt, "Tilt"},
    {Attribute::Dimmer, "Dimmer"},
    {Attribute::Zoom, "Zoom"},
    {Attribute::Focus1, "Focus1"},
    {Attribute::Iris, "Iris"},
    {Attribute::Frost1, "Frost1"},
    {Attribute::Prism1, "Prism1"},
    {Attribute::Prism1PosRotate, "Prism1PosRotate"},
    {Attribute::Gobo1, "Gobo1"},
    {Attribute::Gobo1PosRotate, "Gobo1PosRotate"},
    {Attribute::Gobo2, "Gobo2"},
    {Attribute::Gobo2PosRotate, "Gobo2PosRotate"},
    {Attribute::Color1, "Color1"},
    {Attribute::ColorAdd_R, "ColorAdd_R"},
    {Attribute::ColorAdd_G, "ColorAdd_G"},
    {Attribute::ColorAdd_B, "ColorAdd_B"},
    {Attribute::ColorAdd_W, "ColorAdd_W"},
    {Attribute::ColorSub_C, "ColorSub_C"},
    {Attribute::ColorSub_M, "ColorSub_M"},
    {Attribute::ColorSub_Y, "ColorSub_Y"},
    {Attribute::CTO, "CTO"},
    {Attribute::Shutter1, "Shutter1"},
    {Attribute::Haze1, "Haze1"},
    {Attribute::Fan1, "Fan1"},
}};

constexpr bool table_in_enum_order() {
    for (std::size_t i = 0; i < kAttributeNames.size(); ++i)
        if (static_cast<std::size_t>(kAttributeNames[i].first) != i) return false;
    return true;
}
static_assert(table_in_enum_order());
static_assert(static_cast<std::size_t>(Attribute::Fan1) + 1 == kAttributeNames.size(),
              "a new Attribute needs its GDTF name here");

}  // namespace

std::string_view attribute_name(Attribute a) { return kAttributeNames[static_cast<std::size_t>(a)].second; }

std::optional<Attribute> parse_attribute(std::string_view name) {
    for (const auto& [attribute, spelled] : kAttributeNames)
        if (spelled == name) return attribute;
    return std::nullopt;
}

bool cell_attribute(Attribute a) {
    switch (a) {
        case Attribute::Dimmer:
        case Attribute::ColorAdd_R:
        case Attribute::ColorAdd_G:
        case Attribute::ColorAdd_B:
        case Attribute::ColorAdd_W:
        case Attribute::ColorSub_C:
        case Attribute::ColorSub_M:
        case Attribute::ColorSub_Y:
        case Attribute::CTO: return true;
        default: return false;
    }
}

const DmxMode* FixtureType::find_mode(std::string_view mode_name) const {
    for (const DmxMode& m : modes)
        if (m.name == mode_name) return &m;
    return nullptr;
}

Result<void> check_names(const FixtureType& type) {
    std::vector<std::pair<const char*, std::string_view>> names{{"manufacturer", type.manufacturer},
                                                                {"type name", type.name}};
    for (const DmxMode& m : type.modes) names.emplace_back("mode name", m.name);
    std::vector<const Wheel*> wheels;
    if (type.color_wheel) wheels.push_back(&*type.color_wheel);
    for (const Wheel& w : type.gobo_wheels) wheels.push_back(&w);
    if (type.prism_wheel) wheels.push_back(&*type.prism_wheel);
    for (const Wheel* w : wheels) {
        names.emplace_back("wheel name", w->name);
        for (const WheelSlot& slot : w->slots) {
            names.emplace_back("wheel slot name", slot.name);
            names.emplace_back("gobo name", slot.gobo);
        }
    }
    for (const auto& [what, name] : names)
        if (auto checked = check_name(what, name); !checked) return checked;
    return {};
}

}  // namespace previs
