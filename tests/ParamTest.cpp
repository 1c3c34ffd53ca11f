// The parameter table (param.hpp): names that parse back, copy_param and same_param covering
// exactly each parameter's fields, and the wheel a channel's attribute selects or turns.
#include <gtest/gtest.h>

#include <functional>
#include <set>
#include <string>
#include <vector>

#include "previs/core/param.hpp"

namespace previs {
namespace {

std::vector<Param> all_params() {
    std::vector<Param> out;
    for (std::size_t i = 0; i < kParamCount; ++i) out.push_back(static_cast<Param>(i));
    return out;
}

TEST(ParamTable, NamesAreTheGdtfAttributesInEnumOrderAndParseBack) {
    const std::vector<std::string> expected{"Pan",      "Tilt",   "Zoom",     "Dimmer", "Color",     "Gobo1",
                                            "Gobo1Pos", "Gobo2",  "Gobo2Pos", "Prism1", "Prism1Pos", "Focus1",
                                            "Iris",     "Frost1", "Shutter1", "Haze1",  "Fan1",      "Cells"};
    ASSERT_EQ(expected.size(), kParamCount);
    std::set<std::string> seen;
    for (const Param p : all_params()) {
        const std::string name(param_name(p));
        EXPECT_EQ(name, expected[static_cast<std::size_t>(p)]);
        EXPECT_TRUE(seen.insert(name).second) << name << " twice";
        EXPECT_EQ(parse_param(name), p) << name;
    }
    EXPECT_EQ(parse_param("Gobo1PosRotate"), std::nullopt);
    EXPECT_EQ(parse_param("pan"), std::nullopt);
    EXPECT_EQ(parse_param(""), std::nullopt);
}

TEST(ParamTable, Groups) {
    EXPECT_EQ(param_group(Param::Pan), ParamGroup::position);
    EXPECT_EQ(param_group(Param::Tilt), ParamGroup::position);
    EXPECT_EQ(param_group(Param::Color), ParamGroup::color);
    for (const Param p : {Param::Dimmer, Param::Shutter1, Param::Haze1, Param::Fan1, Param::Cells})
        EXPECT_EQ(param_group(p), ParamGroup::intensity) << param_name(p);
    for (const Param p : {Param::Zoom, Param::Gobo1, Param::Gobo1Pos, Param::Gobo2, Param::Gobo2Pos, Param::Prism1,
                          Param::Prism1Pos, Param::Focus1, Param::Iris, Param::Frost1})
        EXPECT_EQ(param_group(p), ParamGroup::beam) << param_name(p);
}

// Each FixtureState field changed on its own, with the parameter that owns it. Every field of
// FixtureState appears once.
struct FieldChange {
    Param owner;
    const char* field;
    std::function<void(FixtureState&)> change;
};

const std::vector<FieldChange>& field_changes() {
    static const std::vector<FieldChange> changes{
        {Param::Pan, "pan_deg", [](FixtureState& s) { s.pan_deg = 30.0f; }},
        {Param::Tilt, "tilt_deg", [](FixtureState& s) { s.tilt_deg = -40.0f; }},
        {Param::Zoom, "zoom_deg", [](FixtureState& s) { s.zoom_deg = 12.0f; }},
        {Param::Dimmer, "dimmer", [](FixtureState& s) { s.dimmer = 0.5f; }},
        {Param::Color, "color", [](FixtureState& s) { s.color = glm::vec3(1.0f, 0.0f, 0.0f); }},
        {Param::Color, "color_slot", [](FixtureState& s) { s.color_slot = 2; }},
        {Param::Gobo1, "gobos[0].slot", [](FixtureState& s) { s.gobos[0].slot = 3; }},
        {Param::Gobo1, "gobos[0].shake_hz", [](FixtureState& s) { s.gobos[0].shake_hz = 2.0f; }},
        {Param::Gobo1Pos, "gobos[0].rotation_deg", [](FixtureState& s) { s.gobos[0].rotation_deg = 45.0f; }},
        {Param::Gobo1Pos, "gobos[0].spin_rpm", [](FixtureState& s) { s.gobos[0].spin_rpm = 10.0f; }},
        {Param::Gobo2, "gobos[1].slot", [](FixtureState& s) { s.gobos[1].slot = 1; }},
        {Param::Gobo2, "gobos[1].shake_hz", [](FixtureState& s) { s.gobos[1].shake_hz = 3.0f; }},
        {Param::Gobo2Pos, "gobos[1].rotation_deg", [](FixtureState& s) { s.gobos[1].rotation_deg = -90.0f; }},
        {Param::Gobo2Pos, "gobos[1].spin_rpm", [](FixtureState& s) { s.gobos[1].spin_rpm = -5.0f; }},
        {Param::Prism1, "prism_slot", [](FixtureState& s) { s.prism_slot = 1; }},
        {Param::Prism1Pos, "prism_rotation_deg", [](FixtureState& s) { s.prism_rotation_deg = 60.0f; }},
        {Param::Prism1Pos, "prism_spin_rpm", [](FixtureState& s) { s.prism_spin_rpm = 20.0f; }},
        {Param::Focus1, "focus", [](FixtureState& s) { s.focus = 0.2f; }},
        {Param::Iris, "iris", [](FixtureState& s) { s.iris = 0.3f; }},
        {Param::Frost1, "frost", [](FixtureState& s) { s.frost = 0.4f; }},
        {Param::Shutter1, "shutter", [](FixtureState& s) { s.shutter = ShutterMode::closed; }},
        {Param::Shutter1, "strobe_hz", [](FixtureState& s) { s.strobe_hz = 8.0f; }},
        {Param::Haze1, "haze_output", [](FixtureState& s) { s.haze_output = 0.6f; }},
        {Param::Fan1, "fan", [](FixtureState& s) { s.fan = 0.7f; }},
        {Param::Cells, "cells",
         [](FixtureState& s) {
             s.cells = {CellState{0.5f, glm::vec3(1, 0, 0)}};
         }},
    };
    return changes;
}

TEST(ParamTable, EveryFieldIsOwnedByOneParamAndEveryParamOwnsSome) {
    // All the changes together leave no field at its default: the list misses none.
    FixtureState all;
    for (const FieldChange& c : field_changes()) c.change(all);
    FixtureState copied;
    for (const Param p : all_params()) copy_param(p, all, copied);
    EXPECT_EQ(copied, all) << "a FixtureState field no parameter owns";

    for (const Param p : all_params()) {
        bool owns = false;
        for (const FieldChange& c : field_changes()) owns = owns || c.owner == p;
        EXPECT_TRUE(owns) << param_name(p);
    }
}

TEST(ParamTable, CopyAndSameCoverExactlyTheOwnersFields) {
    const FixtureState a;
    for (const FieldChange& c : field_changes()) {
        FixtureState b = a;
        c.change(b);
        ASSERT_NE(a, b) << c.field;
        for (const Param p : all_params()) {
            const bool owner = p == c.owner;
            EXPECT_EQ(same_param(p, a, b), !owner) << param_name(p) << " and " << c.field;
            FixtureState to = a;
            copy_param(p, b, to);
            // The owner copies the change; any other parameter leaves `to` as it was.
            EXPECT_EQ(to, owner ? b : a) << param_name(p) << " and " << c.field;
            EXPECT_TRUE(same_param(p, b, to)) << param_name(p) << " and " << c.field;
        }
    }
}

Wheel wheel(std::string name) {
    Wheel w;
    w.name = std::move(name);
    w.slots.resize(2);
    return w;
}

FixtureType type_with_every_wheel() {
    FixtureType t;
    t.color_wheel = wheel("Colours");
    t.gobo_wheels = {wheel("Gobos 1"), wheel("Gobos 2")};
    t.prism_wheel = wheel("Prisms");
    return t;
}

const Wheel* selected(const FixtureType& type, std::string_view attribute) {
    const std::optional<Attribute> a = parse_attribute(attribute);
    EXPECT_TRUE(a) << attribute;
    return a ? selected_wheel(type, *a) : nullptr;
}

TEST(ParamTable, TheWheelAnAttributeSelects) {
    const FixtureType type = type_with_every_wheel();
    EXPECT_EQ(selected(type, "Color1"), &*type.color_wheel);
    EXPECT_EQ(selected(type, "Gobo1"), &type.gobo_wheels[0]);
    EXPECT_EQ(selected(type, "Gobo2"), &type.gobo_wheels[1]);
    EXPECT_EQ(selected(type, "Prism1"), &*type.prism_wheel);
    // Rotating a wheel or mixing colour selects no slot.
    for (const char* a : {"Gobo1PosRotate", "Gobo2PosRotate", "Prism1PosRotate", "ColorAdd_R", "ColorSub_C", "CTO",
                          "Pan", "Dimmer", "Shutter1", "Haze1"})
        EXPECT_EQ(selected(type, a), nullptr) << a;

    // A type without the wheel: none selected.
    FixtureType one_gobo;
    one_gobo.gobo_wheels = {wheel("Gobos 1")};
    EXPECT_EQ(selected(one_gobo, "Gobo1"), &one_gobo.gobo_wheels[0]);
    for (const char* a : {"Gobo2", "Color1", "Prism1"}) EXPECT_EQ(selected(one_gobo, a), nullptr) << a;
}

TEST(ParamTable, TheWheelAnAttributeSelectsOrTurns) {
    const auto wheel_of = [](std::string_view name) { return attribute_wheel(*parse_attribute(name)); };
    EXPECT_EQ(wheel_of("Color1"), TypeWheel::color);
    EXPECT_EQ(wheel_of("Gobo1"), TypeWheel::gobo1);
    EXPECT_EQ(wheel_of("Gobo1PosRotate"), TypeWheel::gobo1);
    EXPECT_EQ(wheel_of("Gobo2"), TypeWheel::gobo2);
    EXPECT_EQ(wheel_of("Gobo2PosRotate"), TypeWheel::gobo2);
    EXPECT_EQ(wheel_of("Prism1"), TypeWheel::prism);
    EXPECT_EQ(wheel_of("Prism1PosRotate"), TypeWheel::prism);
    for (const char* a : {"ColorAdd_R", "ColorSub_Y", "CTO", "Pan", "Zoom", "Shutter1", "Fan1"})
        EXPECT_EQ(wheel_of(a), TypeWheel::none) << a;

    const FixtureType type = type_with_every_wheel();
    EXPECT_EQ(type_wheel(type, TypeWheel::gobo2), &type.gobo_wheels[1]);
    EXPECT_EQ(type_wheel(type, TypeWheel::none), nullptr);
    EXPECT_EQ(type_wheel(FixtureType{}, TypeWheel::prism), nullptr);
}

TEST(ParamTable, RangesOfNumbers) {
    FixtureType type;
    type.pan_range_deg = 540.0f;
    type.tilt_range_deg = 270.0f;
    type.zoom_min_deg = 8.0f;
    type.zoom_max_deg = 36.0f;
    EXPECT_EQ(param_traits(Param::Pan).range(type), glm::vec2(-270.0f, 270.0f));
    EXPECT_EQ(param_traits(Param::Tilt).range(type), glm::vec2(-135.0f, 135.0f));
    EXPECT_EQ(param_traits(Param::Zoom).range(type), glm::vec2(8.0f, 36.0f));
    for (const Param p : {Param::Dimmer, Param::Focus1, Param::Iris, Param::Frost1, Param::Haze1, Param::Fan1})
        EXPECT_EQ(param_traits(p).range(type), glm::vec2(0.0f, 1.0f)) << param_name(p);
    for (const Param p : {Param::Color, Param::Gobo1, Param::Gobo1Pos, Param::Shutter1})
        EXPECT_FALSE(param_traits(p).range) << param_name(p);
}

}  // namespace
}  // namespace previs
