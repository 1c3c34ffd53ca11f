// previs::io: fixture type files. The built-in profiles load with the figures their files state,
// and every expected failure comes back as its exact one-line message. Needs no GL; test files
// go to a fresh temp folder.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "previs/core/dmx.hpp"
#include "previs/core/fixture_spot.hpp"
#include "previs/core/param.hpp"
#include "previs/io/fixture_type_file.hpp"

#include "test_files.hpp"

namespace fs = std::filesystem;
using namespace previs;

namespace {

const fs::path source_dir = PREVIS_SOURCE_DIR;
const fs::path profile_dir = source_dir / "lighting/profiles";
const fs::path gobo_dir = source_dir / "gobos";

FixtureType load_builtin(const std::string& name) {
    auto type = io::load_fixture_type(profile_dir / name, gobo_dir);
    if (!type) {
        ADD_FAILURE() << type.error().message;
        return {};
    }
    return *type;
}

const DmxMode& mode_of(const FixtureType& type, const std::string& name) {
    static const DmxMode none;
    const DmxMode* mode = type.find_mode(name);
    if (!mode) ADD_FAILURE() << type.name << " has no mode " << name;
    return mode ? *mode : none;
}

// The mode's channel of `a`; a failure (and an empty channel) where it has none.
const DmxChannel& channel_of(const DmxMode& mode, Attribute a) {
    static const DmxChannel none;
    auto it =
        std::find_if(mode.channels.begin(), mode.channels.end(), [&](const DmxChannel& c) { return c.attribute == a; });
    if (it == mode.channels.end()) {
        ADD_FAILURE() << mode.name << " has no " << attribute_name(a) << " channel";
        return none;
    }
    return *it;
}

bool has_channel(const DmxMode& mode, Attribute a) {
    return std::any_of(mode.channels.begin(), mode.channels.end(),
                       [&](const DmxChannel& c) { return c.attribute == a; });
}

int count_kind(const DmxChannel& c, RangeKind kind) {
    return int(std::count_if(c.ranges.begin(), c.ranges.end(), [&](const DmxRange& r) { return r.kind == kind; }));
}

void expect_range(const DmxRange& r, std::uint32_t dmx_from, std::uint32_t dmx_to, RangeKind kind, float from, float to,
                  int slot = 0) {
    EXPECT_EQ(r.dmx_from, dmx_from);
    EXPECT_EQ(r.dmx_to, dmx_to);
    EXPECT_EQ(r.kind, kind);
    EXPECT_FLOAT_EQ(r.from, from);
    EXPECT_FLOAT_EQ(r.to, to);
    EXPECT_EQ(r.slot, slot);
}

// Ranges sorted, not overlapping, inside the channel's resolution: what decode() relies on.
void expect_well_formed(const DmxMode& mode) {
    for (const DmxChannel& c : mode.channels) {
        ASSERT_FALSE(c.ranges.empty()) << mode.name << " " << attribute_name(c.attribute);
        for (std::size_t i = 0; i < c.ranges.size(); ++i) {
            EXPECT_LE(c.ranges[i].dmx_from, c.ranges[i].dmx_to);
            EXPECT_LE(c.ranges[i].dmx_to, c.max_value());
            if (i > 0) {
                EXPECT_GT(c.ranges[i].dmx_from, c.ranges[i - 1].dmx_to);
            }
        }
        EXPECT_LE(c.default_value, c.max_value());
        EXPECT_LT(c.coarse, mode.footprint);
        if (c.fine) {
            EXPECT_LT(*c.fine, mode.footprint);
        }
    }
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Where the built-in types are

TEST(BuiltinProfileDir, IsTheSourceTreesUnlessPrevisDataDirIsSet) {
    const char* saved = std::getenv("PREVIS_DATA_DIR");
    const std::optional<std::string> previous = saved ? std::optional<std::string>(saved) : std::nullopt;

    ::unsetenv("PREVIS_DATA_DIR");
    EXPECT_EQ(io::builtin_profile_dir(), source_dir / "lighting" / "profiles");
    ::setenv("PREVIS_DATA_DIR", "/opt/previs", 1);
    EXPECT_EQ(io::builtin_profile_dir(), fs::path("/opt/previs/lighting/profiles"));

    if (previous) ::setenv("PREVIS_DATA_DIR", previous->c_str(), 1);
    else ::unsetenv("PREVIS_DATA_DIR");
}

TEST(BuiltinProfiles, EveryFileLoadsWithWellFormedModes) {
    int count = 0;
    for (const auto& entry : fs::directory_iterator(profile_dir)) {
        if (entry.path().extension() != ".json") continue;
        ++count;
        auto type = io::load_fixture_type(entry.path(), gobo_dir);
        ASSERT_TRUE(type) << type.error().message;
        EXPECT_EQ(type->manufacturer, "previs") << entry.path();
        EXPECT_NE(type->name.find("(modelled on "), std::string::npos) << type->name;
        ASSERT_FALSE(type->modes.empty());
        for (const DmxMode& mode : type->modes) expect_well_formed(mode);
    }
    EXPECT_GE(count, 8);
}

// ---------------------------------------------------------------------------------------------
// The built-in types, with the figures their files state

TEST(BuiltinProfiles, Profile1200) {
    const FixtureType t = load_builtin("profile_1200.json");
    EXPECT_EQ(t.name, "Profile 1200 (modelled on a Robe BMFL Spot class profile)");
    EXPECT_FLOAT_EQ(t.pan_range_deg, 540.0f);
    EXPECT_FLOAT_EQ(t.tilt_range_deg, 270.0f);
    EXPECT_FLOAT_EQ(t.zoom_min_deg, 5.5f);
    EXPECT_FLOAT_EQ(t.zoom_max_deg, 55.0f);
    EXPECT_FLOAT_EQ(t.pan_speed_deg_s, 180.0f);
    EXPECT_FLOAT_EQ(t.tilt_speed_deg_s, 135.0f);
    EXPECT_FLOAT_EQ(t.luminous_flux_lm, 30000.0f);
    EXPECT_EQ(t.body_size, glm::vec3(0.45f, 0.32f, 0.75f));
    EXPECT_TRUE(t.cmy);
    EXPECT_FALSE(t.rgb);
    EXPECT_FLOAT_EQ(t.cto_kelvin_min, 3200.0f);
    EXPECT_EQ(t.dimmer_curve, DimmerCurve::square);

    ASSERT_TRUE(t.color_wheel);
    ASSERT_EQ(t.color_wheel->slots.size(), 8u);  // open + 7
    EXPECT_EQ(t.color_wheel->slots[0].name, "Open");
    EXPECT_EQ(t.color_wheel->slots[0].color, glm::vec3(1.0f));
    EXPECT_EQ(t.color_wheel->slots[1].name, "Deep Red");
    EXPECT_EQ(t.color_wheel->slots[1].color, glm::vec3(0.8f, 0.02f, 0.01f));

    ASSERT_EQ(t.gobo_wheels.size(), 2u);
    EXPECT_EQ(t.gobo_wheels[0].name, "Rotating gobos");
    ASSERT_EQ(t.gobo_wheels[0].slots.size(), 8u);  // open + 7
    EXPECT_EQ(t.gobo_wheels[0].slots[0].gobo, "");
    EXPECT_EQ(t.gobo_wheels[0].slots[1].gobo, "star");
    EXPECT_EQ(t.gobo_wheels[0].slots[7].gobo, "letter_f");
    EXPECT_EQ(t.gobo_wheels[1].name, "Static gobos");
    ASSERT_EQ(t.gobo_wheels[1].slots.size(), 9u);  // open + 8
    EXPECT_EQ(t.gobo_wheels[1].slots[5].gobo, "color");

    ASSERT_TRUE(t.prism_wheel);
    ASSERT_EQ(t.prism_wheel->slots.size(), 3u);
    EXPECT_EQ(t.prism_wheel->slots[0].facets, 0);
    EXPECT_EQ(t.prism_wheel->slots[1].facets, 3);
    EXPECT_FALSE(t.prism_wheel->slots[1].linear_prism);
    EXPECT_EQ(t.prism_wheel->slots[2].facets, 4);
    EXPECT_TRUE(t.prism_wheel->slots[2].linear_prism);

    ASSERT_EQ(t.modes.size(), 2u);
    const DmxMode& ext = mode_of(t, "Extended");
    EXPECT_EQ(ext.footprint, 32);
    EXPECT_EQ(ext.channels.size(), 18u);  // 32 slots: 18 channels, 6 of them 16-bit, 8 unmodelled

    const DmxChannel& pan = channel_of(ext, Attribute::Pan);
    EXPECT_EQ(pan.coarse, 0);
    EXPECT_EQ(pan.fine, std::optional<int>(1));
    EXPECT_EQ(pan.max_value(), 65535u);
    EXPECT_EQ(pan.default_value, 32768u);
    ASSERT_EQ(pan.ranges.size(), 1u);
    expect_range(pan.ranges[0], 0, 65535, RangeKind::linear, -270.0f, 270.0f);

    const DmxChannel& tilt = channel_of(ext, Attribute::Tilt);
    EXPECT_EQ(tilt.coarse, 2);
    EXPECT_EQ(tilt.fine, std::optional<int>(3));
    ASSERT_EQ(tilt.ranges.size(), 1u);
    expect_range(tilt.ranges[0], 0, 65535, RangeKind::linear, -135.0f, 135.0f);

    const DmxChannel& zoom = channel_of(ext, Attribute::Zoom);
    EXPECT_EQ(zoom.coarse, 22);
    EXPECT_EQ(zoom.fine, std::optional<int>(23));
    ASSERT_EQ(zoom.ranges.size(), 1u);
    expect_range(zoom.ranges[0], 0, 65535, RangeKind::linear, 5.5f, 55.0f);

    const DmxChannel& dimmer = channel_of(ext, Attribute::Dimmer);
    EXPECT_EQ(dimmer.coarse, 29);
    EXPECT_EQ(dimmer.fine, std::optional<int>(30));
    expect_range(dimmer.ranges.at(0), 0, 65535, RangeKind::linear, 0.0f, 1.0f);

    const DmxChannel& cyan = channel_of(ext, Attribute::ColorSub_C);
    EXPECT_EQ(cyan.coarse, 7);
    EXPECT_FALSE(cyan.fine);
    expect_range(cyan.ranges.at(0), 0, 255, RangeKind::linear, 0.0f, 1.0f);

    // The rotating wheel: index and spin on its 16-bit rotate channel, in 16-bit values.
    const DmxChannel& rotate = channel_of(ext, Attribute::Gobo1PosRotate);
    EXPECT_EQ(rotate.coarse, 13);
    EXPECT_EQ(rotate.fine, std::optional<int>(14));
    ASSERT_EQ(rotate.ranges.size(), 4u);
    expect_range(rotate.ranges[0], 0, 32767, RangeKind::linear, 0.0f, 360.0f);
    expect_range(rotate.ranges[1], 32768, 48639, RangeKind::spin, 150.0f, 0.5f);
    expect_range(rotate.ranges[2], 48640, 49663, RangeKind::spin, 0.0f, 0.0f);
    expect_range(rotate.ranges[3], 49664, 65535, RangeKind::spin, -0.5f, -150.0f);

    const DmxChannel& gobo1 = channel_of(ext, Attribute::Gobo1);
    EXPECT_EQ(count_kind(gobo1, RangeKind::slot), 8);
    EXPECT_EQ(count_kind(gobo1, RangeKind::shake), 7);
    expect_range(gobo1.ranges[1], 8, 15, RangeKind::slot, 0.0f, 1.0f, 1);

    // The static wheel shakes each of its 8 gobos.
    const DmxChannel& gobo2 = channel_of(ext, Attribute::Gobo2);
    EXPECT_EQ(gobo2.coarse, 15);
    EXPECT_EQ(count_kind(gobo2, RangeKind::slot), 9);
    EXPECT_EQ(count_kind(gobo2, RangeKind::shake), 8);
    expect_range(gobo2.ranges[9], 72, 79, RangeKind::shake, 1.0f, 8.0f, 1);

    const DmxChannel& prism = channel_of(ext, Attribute::Prism1);
    ASSERT_EQ(prism.ranges.size(), 3u);
    expect_range(prism.ranges[2], 138, 255, RangeKind::slot, 0.0f, 1.0f, 2);

    const DmxChannel& iris = channel_of(ext, Attribute::Iris);
    ASSERT_EQ(iris.ranges.size(), 1u);
    expect_range(iris.ranges[0], 0, 191, RangeKind::linear, 1.0f, 0.08f);

    const DmxChannel& shutter = channel_of(ext, Attribute::Shutter1);
    EXPECT_EQ(shutter.coarse, 28);
    EXPECT_EQ(shutter.default_value, 32u);
    ASSERT_EQ(shutter.ranges.size(), 8u);
    EXPECT_EQ(count_kind(shutter, RangeKind::strobe), 3);
    expect_range(shutter.ranges[0], 0, 31, RangeKind::closed, 0.0f, 1.0f);
    expect_range(shutter.ranges[2], 64, 95, RangeKind::strobe, 1.0f, 20.0f);

    EXPECT_TRUE(has_channel(ext, Attribute::Focus1));
    EXPECT_TRUE(has_channel(ext, Attribute::Frost1));
    EXPECT_TRUE(has_channel(ext, Attribute::CTO));
    EXPECT_TRUE(has_channel(ext, Attribute::Prism1PosRotate));

    const DmxMode& basic = mode_of(t, "Basic");
    EXPECT_EQ(basic.footprint, 18);
    EXPECT_EQ(basic.channels.size(), 18u);
    for (const DmxChannel& c : basic.channels) {
        EXPECT_FALSE(c.fine) << attribute_name(c.attribute);
        EXPECT_EQ(c.coarse, int(&c - basic.channels.data()));  // sorted, one a slot
    }
    const DmxChannel& basic_pan = channel_of(basic, Attribute::Pan);
    EXPECT_EQ(basic_pan.default_value, 128u);
    expect_range(basic_pan.ranges.at(0), 0, 255, RangeKind::linear, -270.0f, 270.0f);
    const DmxChannel& basic_rotate = channel_of(basic, Attribute::Gobo1PosRotate);
    ASSERT_EQ(basic_rotate.ranges.size(), 4u);
    expect_range(basic_rotate.ranges[1], 128, 189, RangeKind::spin, 150.0f, 0.5f);
}

TEST(BuiltinProfiles, Beam190) {
    const FixtureType t = load_builtin("beam_190.json");
    EXPECT_EQ(t.name, "Beam 190 (modelled on a Clay Paky Sharpy class beam)");
    EXPECT_FLOAT_EQ(t.zoom_min_deg, 3.8f);  // fixed beam
    EXPECT_FLOAT_EQ(t.zoom_max_deg, 3.8f);
    EXPECT_FLOAT_EQ(t.pan_range_deg, 540.0f);
    EXPECT_FLOAT_EQ(t.tilt_range_deg, 250.0f);
    EXPECT_FLOAT_EQ(t.luminous_flux_lm, 7950.0f);
    EXPECT_FALSE(t.cmy);
    ASSERT_TRUE(t.color_wheel);
    EXPECT_EQ(t.color_wheel->slots.size(), 15u);  // open + 14
    ASSERT_EQ(t.gobo_wheels.size(), 1u);
    EXPECT_EQ(t.gobo_wheels[0].slots.size(), 9u);  // open + 8
    ASSERT_TRUE(t.prism_wheel);
    ASSERT_EQ(t.prism_wheel->slots.size(), 2u);
    EXPECT_EQ(t.prism_wheel->slots[1].facets, 8);
    EXPECT_FALSE(t.prism_wheel->slots[1].linear_prism);

    ASSERT_EQ(t.modes.size(), 1u);
    const DmxMode& m = mode_of(t, "Standard");
    EXPECT_EQ(m.footprint, 14);
    EXPECT_EQ(m.channels.size(), 10u);
    EXPECT_FALSE(has_channel(m, Attribute::Zoom));

    // Both coarse channels first, then both fine ones.
    const DmxChannel& pan = channel_of(m, Attribute::Pan);
    EXPECT_EQ(pan.coarse, 0);
    EXPECT_EQ(pan.fine, std::optional<int>(2));
    const DmxChannel& tilt = channel_of(m, Attribute::Tilt);
    EXPECT_EQ(tilt.coarse, 1);
    EXPECT_EQ(tilt.fine, std::optional<int>(3));
    expect_range(tilt.ranges.at(0), 0, 65535, RangeKind::linear, -125.0f, 125.0f);

    const DmxChannel& gobo = channel_of(m, Attribute::Gobo1);
    EXPECT_EQ(gobo.coarse, 5);
    EXPECT_EQ(count_kind(gobo, RangeKind::shake), 8);
    expect_range(gobo.ranges[16], 128, 135, RangeKind::shake, 0.4f, 10.0f, 8);

    const DmxChannel& color = channel_of(m, Attribute::Color1);
    EXPECT_EQ(count_kind(color, RangeKind::slot), 16);
    expect_range(color.ranges[14], 112, 119, RangeKind::slot, 0.0f, 1.0f, 14);

    const DmxChannel& rotate = channel_of(m, Attribute::Prism1PosRotate);
    expect_range(rotate.ranges.at(0), 0, 127, RangeKind::linear, 0.0f, 540.0f);

    const DmxChannel& shutter = channel_of(m, Attribute::Shutter1);
    EXPECT_EQ(shutter.default_value, 104u);
    ASSERT_EQ(shutter.ranges.size(), 3u);
    expect_range(shutter.ranges[1], 4, 103, RangeKind::strobe, 1.0f, 12.0f);
}

TEST(BuiltinProfiles, Spot60) {
    const FixtureType t = load_builtin("spot_60.json");
    EXPECT_EQ(t.name, "Spot 60 (modelled on a 60 W LED DJ spot, Chauvet DJ Intimidator class)");
    EXPECT_FLOAT_EQ(t.zoom_min_deg, 16.0f);
    EXPECT_FLOAT_EQ(t.zoom_max_deg, 16.0f);
    EXPECT_EQ(t.dimmer_curve, DimmerCurve::linear);
    EXPECT_FALSE(t.prism_wheel);
    ASSERT_TRUE(t.color_wheel);
    EXPECT_EQ(t.color_wheel->slots.size(), 9u);
    ASSERT_EQ(t.gobo_wheels.size(), 1u);
    EXPECT_EQ(t.gobo_wheels[0].slots.size(), 9u);

    ASSERT_EQ(t.modes.size(), 1u);
    const DmxMode& m = mode_of(t, "8-channel");
    EXPECT_EQ(m.footprint, 8);
    ASSERT_EQ(m.channels.size(), 6u);
    for (const DmxChannel& c : m.channels) EXPECT_FALSE(c.fine) << attribute_name(c.attribute);

    const DmxChannel& pan = channel_of(m, Attribute::Pan);
    EXPECT_EQ(pan.coarse, 0);
    EXPECT_EQ(pan.max_value(), 255u);
    expect_range(pan.ranges.at(0), 0, 255, RangeKind::linear, -270.0f, 270.0f);
    EXPECT_EQ(channel_of(m, Attribute::Color1).coarse, 3);
    EXPECT_EQ(channel_of(m, Attribute::Gobo1).coarse, 4);
    EXPECT_EQ(channel_of(m, Attribute::Dimmer).coarse, 5);
    const DmxChannel& shutter = channel_of(m, Attribute::Shutter1);
    EXPECT_EQ(shutter.coarse, 6);
    EXPECT_EQ(shutter.default_value, 255u);
    expect_range(shutter.ranges.at(2), 250, 255, RangeKind::open, 0.0f, 1.0f);
}

// The lights besides moving heads: no pan or tilt channel (pan and tilt are the yoke's focus, set
// in a look, within the yoke's travel).
void expect_fixed_yoke(const FixtureType& t) {
    EXPECT_FLOAT_EQ(t.pan_range_deg, 360.0f);
    EXPECT_FLOAT_EQ(t.tilt_range_deg, 270.0f);
    for (const DmxMode& m : t.modes) {
        EXPECT_FALSE(has_channel(m, Attribute::Pan)) << t.name << " / " << m.name;
        EXPECT_FALSE(has_channel(m, Attribute::Tilt)) << t.name << " / " << m.name;
        EXPECT_FALSE(has_channel(m, Attribute::Zoom)) << t.name << " / " << m.name;
    }
}

TEST(BuiltinProfiles, FixedProfile) {
    const FixtureType t = load_builtin("fixed_profile.json");
    EXPECT_EQ(t.name, "Fixed Profile 750 (modelled on a 750 W zoom ellipsoidal, ETC Source Four Zoom class)");
    expect_fixed_yoke(t);
    EXPECT_FLOAT_EQ(t.zoom_min_deg, 14.0f);  // a manual zoom: the look sets it
    EXPECT_FLOAT_EQ(t.zoom_max_deg, 35.0f);
    EXPECT_FLOAT_EQ(t.luminous_flux_lm, 6000.0f);
    // Fields of 18 and 44 deg at the zoom's ends; 6,000 lm give 125,276 cd at 14 deg and
    // 20,413 cd at 35 (photometry.hpp).
    EXPECT_NEAR(t.field_to_beam_narrow, 18.0f / 14.0f, 1e-6f);
    EXPECT_NEAR(t.field_to_beam_wide, 44.0f / 35.0f, 1e-6f);
    EXPECT_NEAR(beam_candela(t.luminous_flux_lm, zoom_angles(t, 14.0f)), 125276.0f, 10.0f);
    EXPECT_NEAR(beam_candela(t.luminous_flux_lm, zoom_angles(t, 35.0f)), 20413.1f, 2.0f);
    EXPECT_EQ(t.dimmer_curve, DimmerCurve::square);
    EXPECT_FALSE(t.color_wheel);
    EXPECT_FALSE(t.prism_wheel);
    // The gobo holder takes any of previs's stock gobos.
    ASSERT_EQ(t.gobo_wheels.size(), 1u);
    EXPECT_EQ(t.gobo_wheels[0].name, "Gobo holder");
    std::vector<std::string> gobos;
    for (const WheelSlot& s : t.gobo_wheels[0].slots) gobos.push_back(s.gobo);
    EXPECT_EQ(gobos, (std::vector<std::string>{"", "star", "dots", "breakup", "window", "lines", "arrow", "letter_f",
                                               "color"}));

    ASSERT_EQ(t.modes.size(), 2u);
    const DmxMode& dimmer = mode_of(t, "Dimmer");
    EXPECT_EQ(dimmer.footprint, 1);
    ASSERT_EQ(dimmer.channels.size(), 1u);
    expect_range(channel_of(dimmer, Attribute::Dimmer).ranges.at(0), 0, 255, RangeKind::linear, 0, 1);
    const DmxMode& fine = mode_of(t, "Dimmer 16-bit");
    EXPECT_EQ(fine.footprint, 2);
    EXPECT_EQ(channel_of(fine, Attribute::Dimmer).fine, std::optional<int>(1));
    // At home the lamp is out; a look's iris and gobo are the rest of its state.
    EXPECT_EQ(home_state(t, dimmer).dimmer, 0.0f);
    EXPECT_FLOAT_EQ(home_state(t, dimmer).zoom_deg, 14.0f);
}

TEST(BuiltinProfiles, Par) {
    const FixtureType t = load_builtin("par.json");
    EXPECT_EQ(t.name, "PAR 64 (modelled on a 1,000 W PAR64 can with a medium flood lamp)");
    expect_fixed_yoke(t);
    EXPECT_FLOAT_EQ(t.zoom_min_deg, 20.0f);  // a fixed beam
    EXPECT_FLOAT_EQ(t.zoom_max_deg, 20.0f);
    EXPECT_FLOAT_EQ(t.luminous_flux_lm, 12000.0f);
    EXPECT_FLOAT_EQ(zoom_angles(t, 20.0f).field_deg, 32.0f);  // a soft profile
    EXPECT_NEAR(beam_candela(t.luminous_flux_lm, zoom_angles(t, 20.0f)), 104224.0f, 10.0f);
    EXPECT_TRUE(t.gobo_wheels.empty());
    EXPECT_FALSE(t.color_wheel);
    ASSERT_EQ(t.modes.size(), 1u);
    const DmxMode& m = mode_of(t, "Dimmer");
    EXPECT_EQ(m.footprint, 1);
    EXPECT_EQ(channel_of(m, Attribute::Dimmer).coarse, 0);
    EXPECT_FLOAT_EQ(home_state(t, m).zoom_deg, 20.0f);
}

TEST(BuiltinProfiles, LedPar) {
    const FixtureType t = load_builtin("led_par.json");
    EXPECT_EQ(t.name, "LED PAR RGBW (modelled on a 7 x 10 W RGBW LED PAR)");
    expect_fixed_yoke(t);
    EXPECT_FLOAT_EQ(t.zoom_min_deg, 25.0f);
    EXPECT_FLOAT_EQ(t.zoom_max_deg, 25.0f);
    EXPECT_FLOAT_EQ(t.luminous_flux_lm, 1800.0f);
    EXPECT_FLOAT_EQ(zoom_angles(t, 25.0f).field_deg, 50.0f);  // a wash's, near-Gaussian
    EXPECT_NEAR(beam_candela(t.luminous_flux_lm, zoom_angles(t, 25.0f)), 7751.13f, 1.0f);
    EXPECT_TRUE(t.rgb);
    EXPECT_EQ(t.dimmer_curve, DimmerCurve::linear);
    ASSERT_EQ(t.modes.size(), 2u);

    // 4-channel: the emitters are the level, so at home it is at full and dark.
    const DmxMode& four = mode_of(t, "4-channel");
    EXPECT_EQ(four.footprint, 4);
    EXPECT_FALSE(has_channel(four, Attribute::Dimmer));
    EXPECT_EQ(channel_of(four, Attribute::ColorAdd_W).coarse, 3);
    const FixtureState home = home_state(t, four);
    EXPECT_EQ(home.dimmer, 1.0f);
    EXPECT_EQ(home.color, glm::vec3(0.0f));
    const std::uint8_t amber[] = {255, 100, 0, 0};
    const FixtureState lit = decode(t, four, amber);
    EXPECT_NEAR(lit.color.y, 100.0f / 255.0f, 1e-6f);

    const DmxMode& eight = mode_of(t, "8-channel");
    EXPECT_EQ(eight.footprint, 8);
    EXPECT_EQ(channel_of(eight, Attribute::Dimmer).coarse, 0);
    EXPECT_EQ(channel_of(eight, Attribute::ColorAdd_W).coarse, 4);
    const DmxChannel& shutter = channel_of(eight, Attribute::Shutter1);
    EXPECT_EQ(shutter.coarse, 5);
    ASSERT_EQ(shutter.ranges.size(), 2u);
    expect_range(shutter.ranges[0], 0, 10, RangeKind::open, 0, 1);
    expect_range(shutter.ranges[1], 11, 255, RangeKind::strobe, 1, 20);
    EXPECT_EQ(home_state(t, eight).dimmer, 0.0f);
    EXPECT_EQ(home_state(t, eight).shutter, ShutterMode::open);
}

TEST(BuiltinProfiles, Strobe) {
    const FixtureType t = load_builtin("strobe.json");
    EXPECT_EQ(t.name, "Strobe 3000 (modelled on a 3,000 W xenon strobe, Martin Atomic 3000 class)");
    expect_fixed_yoke(t);
    EXPECT_FLOAT_EQ(t.zoom_min_deg, 90.0f);
    EXPECT_FLOAT_EQ(t.zoom_max_deg, 90.0f);
    EXPECT_FLOAT_EQ(t.luminous_flux_lm, 60000.0f);
    EXPECT_FLOAT_EQ(zoom_angles(t, 90.0f).field_deg, 140.0f);
    EXPECT_NEAR(beam_candela(t.luminous_flux_lm, zoom_angles(t, 90.0f)), 28826.3f, 3.0f);
    ASSERT_EQ(t.modes.size(), 2u);
    const DmxMode& four = mode_of(t, "4-channel");
    EXPECT_EQ(four.footprint, 4);
    EXPECT_EQ(channel_of(four, Attribute::Dimmer).coarse, 0);
    const DmxChannel& rate = channel_of(four, Attribute::Shutter1);
    EXPECT_EQ(rate.coarse, 2);
    ASSERT_EQ(rate.ranges.size(), 2u);
    expect_range(rate.ranges[0], 0, 5, RangeKind::closed, 0, 1);
    expect_range(rate.ranges[1], 6, 255, RangeKind::strobe, 1, 25);
    // At home no flash: the rate channel at 0 holds the shutter closed.
    EXPECT_EQ(home_state(t, four).shutter, ShutterMode::closed);
    // 1-channel: the rate alone, at full intensity.
    const DmxMode& one = mode_of(t, "1-channel");
    EXPECT_EQ(one.footprint, 1);
    EXPECT_EQ(home_state(t, one).dimmer, 1.0f);
    EXPECT_EQ(home_state(t, one).shutter, ShutterMode::closed);
    const std::uint8_t fastest[] = {255};
    const FixtureState flashing = decode(t, one, fastest);
    EXPECT_EQ(flashing.shutter, ShutterMode::strobe);
    EXPECT_FLOAT_EQ(flashing.strobe_hz, 25.0f);
}

// The hazer throws no light and neither pans nor tilts: a dark spot, its body a box. Its output and
// fan are on DMX as the JEM Compact Hazer Pro's chart has them: idle below 20, 5 % at 20 to 100 %
// at 210 and above.
TEST(BuiltinProfiles, Hazer) {
    const FixtureType t = load_builtin("hazer.json");
    EXPECT_EQ(t.name, "Hazer (modelled on a compact water-based DMX hazer, Martin JEM Compact Hazer Pro class)");
    EXPECT_EQ(t.luminous_flux_lm, 0.0f);
    EXPECT_EQ(t.haze_percent, 40.0f);
    EXPECT_EQ(t.pan_range_deg, 0.0f);
    EXPECT_EQ(t.tilt_range_deg, 0.0f);
    EXPECT_EQ(t.body_size, glm::vec3(0.5f, 0.3f, 0.3f));
    EXPECT_TRUE(t.gobo_wheels.empty());
    EXPECT_FALSE(t.color_wheel);
    EXPECT_FALSE(t.prism_wheel);
    ASSERT_EQ(t.modes.size(), 1u);
    const DmxMode& m = mode_of(t, "3-channel");
    EXPECT_EQ(m.footprint, 3);
    ASSERT_EQ(m.channels.size(), 2u);  // the special functions are unmodelled
    const DmxChannel& haze = channel_of(m, Attribute::Haze1);
    EXPECT_EQ(haze.coarse, 0);
    ASSERT_EQ(haze.ranges.size(), 3u);
    expect_range(haze.ranges[0], 0, 19, RangeKind::linear, 0, 0);
    expect_range(haze.ranges[1], 20, 210, RangeKind::linear, 0.05f, 1);
    expect_range(haze.ranges[2], 211, 255, RangeKind::linear, 1, 1);
    EXPECT_EQ(channel_of(m, Attribute::Fan1).coarse, 1);
    EXPECT_EQ(channel_of(m, Attribute::Fan1).ranges, haze.ranges);
    EXPECT_EQ(mode_params(m), param_bit(Param::Haze1) | param_bit(Param::Fan1));

    // At home it is off; no zoom, dimmer or pan and tilt channel changes anything.
    const FixtureState home = home_state(t, m);
    EXPECT_EQ(home.haze_output, 0.0f);
    EXPECT_EQ(home.fan, 0.0f);
    EXPECT_EQ(home.zoom_deg, 90.0f);
    EXPECT_EQ(home.pan_deg, 0.0f);
    EXPECT_EQ(home.tilt_deg, 0.0f);
    const std::uint8_t idle[] = {19, 0, 255};
    EXPECT_EQ(decode(t, m, idle).haze_output, 0.0f);
    const std::uint8_t running[] = {130, 115, 0};
    EXPECT_FLOAT_EQ(decode(t, m, running).haze_output, 0.6f);
    EXPECT_FLOAT_EQ(decode(t, m, running).fan, 0.525f);
    const std::uint8_t full[] = {255, 210, 0};
    EXPECT_EQ(decode(t, m, full).haze_output, 1.0f);
    EXPECT_EQ(decode(t, m, full).fan, 1.0f);

    // A dark spot whatever its state, drawn as a box.
    FixtureState on = decode(t, m, full);
    on.dimmer = 1.0f;
    const Spot spot = fixture_spot(Fixture{301, "Hazer", 0, "3-channel", 2, 301, {}, {}}, t, on, 0.0, 1.0 / 30.0,
                                   [](const std::string&) { return std::optional<std::size_t>(0); });
    EXPECT_EQ(spot.candela, 0.0f);
    EXPECT_EQ(spot.intensity, 0.0f);
    EXPECT_TRUE(spot.body_is_box);
    EXPECT_EQ(spot.body_size, t.body_size);
}

// ---------------------------------------------------------------------------------------------
// The built-in types' modes encode what decode() gives back (previs::core's encode and decode)

namespace {

bool can(const DmxMode& mode, Attribute a, RangeKind kind) {
    if (!has_channel(mode, a)) return false;
    const DmxChannel& c = channel_of(mode, a);
    return std::any_of(c.ranges.begin(), c.ranges.end(), [&](const DmxRange& r) { return r.kind == kind; });
}

// Half the physical step of the channel's coarsest range: how far a value may land from where it
// was asked for, rounded to the nearest DMX value. 0 where the mode lacks the attribute.
float half_step(const DmxMode& mode, Attribute a) {
    float step = 0.0f;
    for (const DmxChannel& c : mode.channels)
        if (c.attribute == a)
            for (const DmxRange& r : c.ranges)
                if (r.dmx_to > r.dmx_from)
                    step = std::max(step, std::abs(r.to - r.from) / float(r.dmx_to - r.dmx_from));
    return step / 2.0f + 1e-4f;
}

// Encodes every parameter the mode drives into zeroed slots and decodes them again.
void expect_round_trip(const FixtureType& type, const DmxMode& mode, const FixtureState& s, const std::string& what) {
    std::vector<std::uint8_t> slots(static_cast<std::size_t>(mode.footprint), 0);
    encode(type, mode, s, mode_params(mode), slots);
    const FixtureState d = decode(type, mode, slots);
    const std::string label = type.name + " / " + mode.name + " / " + what;
    using enum Attribute;
    EXPECT_NEAR(d.pan_deg, s.pan_deg, half_step(mode, Pan)) << label;
    EXPECT_NEAR(d.tilt_deg, s.tilt_deg, half_step(mode, Tilt)) << label;
    EXPECT_NEAR(d.zoom_deg, s.zoom_deg, half_step(mode, Zoom)) << label;
    EXPECT_NEAR(d.dimmer, s.dimmer, 4.0f * half_step(mode, Dimmer)) << label;  // the curve's slope is up to 2
    EXPECT_EQ(d.color_slot, s.color_slot) << label;
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(d.color[i], s.color[i], 1.0f / 255.0f) << label << " colour " << i;
    for (std::size_t w = 0; w < 2; ++w) {
        const Attribute wheel = w == 0 ? Gobo1 : Gobo2, rotate = w == 0 ? Gobo1PosRotate : Gobo2PosRotate;
        const float tolerance = std::max(half_step(mode, wheel), half_step(mode, rotate));
        EXPECT_EQ(d.gobos[w].slot, s.gobos[w].slot) << label << " gobo wheel " << w;
        EXPECT_NEAR(d.gobos[w].rotation_deg, s.gobos[w].rotation_deg, tolerance) << label << " gobo wheel " << w;
        EXPECT_NEAR(d.gobos[w].spin_rpm, s.gobos[w].spin_rpm, tolerance) << label << " gobo wheel " << w;
        EXPECT_NEAR(d.gobos[w].shake_hz, s.gobos[w].shake_hz, tolerance) << label << " gobo wheel " << w;
    }
    EXPECT_EQ(d.prism_slot, s.prism_slot) << label;
    EXPECT_NEAR(d.prism_rotation_deg, s.prism_rotation_deg, half_step(mode, Prism1PosRotate)) << label;
    EXPECT_NEAR(d.prism_spin_rpm, s.prism_spin_rpm, half_step(mode, Prism1PosRotate)) << label;
    EXPECT_NEAR(d.focus, s.focus, half_step(mode, Focus1)) << label;
    EXPECT_NEAR(d.iris, s.iris, half_step(mode, Iris)) << label;
    EXPECT_NEAR(d.frost, s.frost, half_step(mode, Frost1)) << label;
    EXPECT_EQ(d.shutter, s.shutter) << label;
    EXPECT_NEAR(d.strobe_hz, s.strobe_hz, half_step(mode, Shutter1)) << label;
    EXPECT_NEAR(d.haze_output, s.haze_output, half_step(mode, Haze1)) << label;
    EXPECT_NEAR(d.fan, s.fan, half_step(mode, Fan1)) << label;
}

// Three states of what the mode can show: a look with indexed wheels, one with effects (strobe,
// shake, spins), and the ends of pan and tilt with the shutter closed.
std::vector<std::pair<std::string, FixtureState>> states_for(const FixtureType& type, const DmxMode& mode) {
    using enum Attribute;
    // What decode() leaves of an attribute the mode lacks: FixtureState's default.
    const bool dims = has_channel(mode, Dimmer);
    FixtureState look;
    if (has_channel(mode, Pan)) look.pan_deg = 30.5f;
    if (has_channel(mode, Tilt)) look.tilt_deg = -40.25f;
    if (dims) look.dimmer = 0.25f;
    if (has_channel(mode, Shutter1) && !can(mode, Shutter1, RangeKind::open)) look.shutter = ShutterMode::closed;
    if (has_channel(mode, Zoom)) look.zoom_deg = (type.zoom_min_deg + type.zoom_max_deg) / 2.0f;
    if (has_channel(mode, Focus1)) look.focus = 0.3f;
    if (has_channel(mode, Iris)) look.iris = 0.6f;
    if (has_channel(mode, Frost1)) look.frost = 0.4f;
    if (has_channel(mode, Color1)) {
        look.color_slot = 2;
        look.color = type.color_wheel->slots[2].color;
    }
    if (has_channel(mode, ColorSub_C)) look.color *= glm::vec3(0.8f, 0.5f, 1.0f);
    if (has_channel(mode, ColorAdd_R)) look.color = {0.9f, 0.5f, 0.3f};  // white and two primaries
    if (has_channel(mode, Gobo1)) look.gobos[0].slot = 3;
    if (has_channel(mode, Gobo1PosRotate)) look.gobos[0].rotation_deg = 45.0f;
    if (has_channel(mode, Gobo2)) look.gobos[1].slot = 1;
    if (has_channel(mode, Prism1)) look.prism_slot = 1;
    if (has_channel(mode, Prism1PosRotate)) look.prism_rotation_deg = 90.0f;
    if (has_channel(mode, Haze1)) look.haze_output = 0.6f;
    if (has_channel(mode, Fan1)) look.fan = 0.5f;

    FixtureState effects;
    if (dims) effects.dimmer = 1.0f;
    if (can(mode, Shutter1, RangeKind::strobe)) {
        effects.shutter = ShutterMode::strobe;
        effects.strobe_hz = 5.0f;
    }
    if (can(mode, Gobo1, RangeKind::shake)) effects.gobos[0] = {2, 0.0f, 0.0f, 2.0f};
    if (can(mode, Gobo1PosRotate, RangeKind::spin)) effects.gobos[0].spin_rpm = 20.0f;
    if (can(mode, Gobo2, RangeKind::spin)) effects.gobos[1].spin_rpm = 30.0f;  // the wheel spins: no slot
    if (has_channel(mode, Prism1)) effects.prism_slot = 1;
    if (can(mode, Prism1PosRotate, RangeKind::spin)) effects.prism_spin_rpm = -10.0f;
    if (has_channel(mode, Haze1)) effects.haze_output = 1.0f;
    if (has_channel(mode, Fan1)) effects.fan = 1.0f;

    FixtureState ends;
    if (has_channel(mode, Pan)) ends.pan_deg = -type.pan_range_deg / 2.0f;
    if (has_channel(mode, Tilt)) ends.tilt_deg = type.tilt_range_deg / 2.0f;
    if (can(mode, Shutter1, RangeKind::closed)) ends.shutter = ShutterMode::closed;
    if (has_channel(mode, ColorAdd_R)) ends.color = glm::vec3(0.0f);
    if (has_channel(mode, Color1)) {
        ends.color_slot = int(type.color_wheel->slots.size()) - 1;
        ends.color = type.color_wheel->slots.back().color;
    }
    if (has_channel(mode, Gobo1) && !can(mode, Gobo1PosRotate, RangeKind::spin) && can(mode, Gobo1, RangeKind::spin))
        ends.gobos[0].spin_rpm = 25.0f;  // carried by the wheel
    else if (has_channel(mode, Gobo1)) ends.gobos[0].slot = int(type.gobo_wheels[0].slots.size()) - 1;
    return {{"look", look}, {"effects", effects}, {"ends", ends}};
}

}  // namespace

TEST(BuiltinProfiles, EveryModeDecodesWhatItEncodes) {
    int modes = 0;
    for (const char* file : {"profile_1200.json", "beam_190.json", "spot_60.json", "fixed_profile.json", "par.json",
                             "led_par.json", "strobe.json", "hazer.json"}) {
        const FixtureType type = load_builtin(file);
        for (const DmxMode& mode : type.modes) {
            ++modes;
            for (const auto& [what, state] : states_for(type, mode)) expect_round_trip(type, mode, state, what);
        }
    }
    EXPECT_EQ(modes, 12);
}

TEST(BuiltinProfiles, EncodedBytes) {
    FixtureState s;
    s.pan_deg = 0.0f;
    s.dimmer = 0.25f;
    s.gobos[0].slot = 3;

    const FixtureType beam = load_builtin("beam_190.json");  // pan coarse on slot 1, fine on slot 3
    std::vector<std::uint8_t> slots(14, 0);
    encode(beam, mode_of(beam, "Standard"), s, param_bit(Param::Pan), slots);
    EXPECT_EQ(slots, (std::vector<std::uint8_t>{0x80, 0, 0x00, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}));

    const FixtureType profile = load_builtin("profile_1200.json");  // 16-bit dimmer, square curve
    slots.assign(32, 0);
    encode(profile, mode_of(profile, "Extended"), s, param_bit(Param::Dimmer), slots);
    EXPECT_EQ(slots[29], 0x80);  // sqrt(0.25) = 0.5 of 0..65535: 32767.5 -> 32768
    EXPECT_EQ(slots[30], 0x00);

    const FixtureType spot = load_builtin("spot_60.json");  // 8-bit, linear curve
    slots.assign(8, 0);
    encode(spot, mode_of(spot, "8-channel"), s, kAllParams, slots);
    EXPECT_EQ(slots, (std::vector<std::uint8_t>{0x80, 0x80, 0, 0, 24, 64, 255, 0}));
}

// ---------------------------------------------------------------------------------------------
// Small files: what the reader accepts and every message it gives

namespace {

// A small valid type: 16-bit pan, a one-gobo wheel, a shutter. Each test changes one thing.
const std::string base = R"({
  "manufacturer": "Test",
  "name": "Tiny",
  "physical": {"pan_range": 540, "tilt_range": 270, "zoom": [10, 30]},
  "color": {"wheel": {"name": "Colours", "slots": [{"name": "Red", "color": [1, 0, 0]}]}},
  "gobo_wheels": [{"name": "Gobos", "slots": [{"name": "Star", "gobo": "star"}]}],
  "modes": [{"name": "Std", "channels": [
    {"slot": 1, "attribute": "Pan", "default": 32768},
    {"slot": 2, "attribute": "Pan", "fine": true},
    {"slot": 3, "attribute": "Gobo1", "ranges": [
      {"dmx": [0, 127], "kind": "slot", "slot": 0},
      {"dmx": [128, 255], "kind": "slot", "slot": 1}]},
    {"slot": 4, "attribute": "Shutter1", "ranges": [
      {"dmx": [0, 31], "kind": "closed"},
      {"dmx": [32, 63], "kind": "open"},
      {"dmx": [64, 255], "kind": "strobe", "physical": [1, 20]}]}
  ]}]
})";

// `text` with its one occurrence of `from` replaced by `to`.
std::string with(std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    if (at == std::string::npos) {
        ADD_FAILURE() << "not in the file: " << from;
        return text;
    }
    if (text.find(from, at + 1) != std::string::npos) ADD_FAILURE() << "ambiguous: " << from;
    return text.replace(at, from.size(), to);
}

class FixtureTypeFile : public ::testing::Test {
protected:
    void SetUp() override {
        static std::atomic<int> counter{0};
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::temp_directory_path() / ("previs-fixture-type-" + std::to_string(::getpid()) + "-" + info->name() +
                                            "-" + std::to_string(counter++));
        fs::remove_all(dir_);
        ASSERT_TRUE(fs::create_directories(dir_));
    }
    void TearDown() override {
        std::error_code ignored;
        fs::remove_all(dir_, ignored);
    }

    fs::path write(const std::string& text) {
        const fs::path file = dir_ / "type.json";
        std::ofstream out(file, std::ios::binary);
        out << text;
        EXPECT_TRUE(out.good()) << file;
        return file;
    }

    FixtureType load(const std::string& text) {
        auto type = io::load_fixture_type(write(text), gobo_dir);
        if (!type) {
            ADD_FAILURE() << type.error().message;
            return {};
        }
        return *type;
    }

    // The message of a file expected to fail.
    std::string error_of(const std::string& text) {
        auto type = io::load_fixture_type(write(text), gobo_dir);
        if (type) {
            ADD_FAILURE() << "loaded, expected an error:\n" << text;
            return {};
        }
        return type.error().message;
    }

    // "FILE: " + rest, as every message starts.
    std::string at(const std::string& rest) const { return (dir_ / "type.json").string() + ": " + rest; }

    const fs::path& dir() const { return dir_; }

private:
    fs::path dir_;
};

}  // namespace

TEST_F(FixtureTypeFile, BaseLoads) {
    const FixtureType t = load(base);
    EXPECT_EQ(t.manufacturer, "Test");
    EXPECT_EQ(t.name, "Tiny");
    ASSERT_EQ(t.modes.size(), 1u);
    const DmxMode& m = t.modes[0];
    EXPECT_EQ(m.name, "Std");
    EXPECT_EQ(m.footprint, 4);
    ASSERT_EQ(m.channels.size(), 3u);
    EXPECT_EQ(m.channels[0].attribute, Attribute::Pan);
    EXPECT_EQ(m.channels[0].coarse, 0);
    EXPECT_EQ(m.channels[0].fine, std::optional<int>(1));
    EXPECT_EQ(m.channels[1].attribute, Attribute::Gobo1);
    EXPECT_EQ(m.channels[1].coarse, 2);
    EXPECT_FALSE(m.channels[1].fine);
    EXPECT_EQ(m.channels[2].coarse, 3);
    ASSERT_EQ(t.gobo_wheels.size(), 1u);
    ASSERT_EQ(t.gobo_wheels[0].slots.size(), 2u);
    EXPECT_EQ(t.gobo_wheels[0].slots[1].gobo, "star");
    // Model defaults where the file says nothing.
    EXPECT_FLOAT_EQ(t.pan_speed_deg_s, FixtureType{}.pan_speed_deg_s);
    EXPECT_FLOAT_EQ(t.field_to_beam_narrow, kDefaultFieldToBeam);
    EXPECT_EQ(t.dimmer_curve, DimmerCurve::square);
    EXPECT_FALSE(t.prism_wheel);
}

// The example in docs/fixture-type-format.md is a file that loads.
TEST_F(FixtureTypeFile, TheFormatDocumentsExampleLoads) {
    std::ifstream in(source_dir / "docs/fixture-type-format.md", std::ios::binary);
    const std::string doc{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    const auto begin = doc.find("```json\n");
    ASSERT_NE(begin, std::string::npos);
    const auto end = doc.find("```", begin + 8);
    ASSERT_NE(end, std::string::npos);
    const FixtureType t = load(doc.substr(begin + 8, end - begin - 8));
    ASSERT_EQ(t.modes.size(), 1u);
    EXPECT_EQ(t.modes[0].footprint, 13);
    EXPECT_EQ(t.modes[0].channels.size(), 9u);
    expect_range(channel_of(t.modes[0], Attribute::Zoom).ranges.at(0), 0, 255, RangeKind::linear, 12, 30);
}

TEST_F(FixtureTypeFile, DefaultRangesFollowTheAttribute) {
    const FixtureType t = load(with(base, R"({"slot": 4, "attribute": "Shutter1", "ranges": [
      {"dmx": [0, 31], "kind": "closed"},
      {"dmx": [32, 63], "kind": "open"},
      {"dmx": [64, 255], "kind": "strobe", "physical": [1, 20]}]})",
                                    R"({"slot": 4, "attribute": "Tilt"},
    {"slot": 5, "attribute": "Zoom"}, {"slot": 6, "attribute": "Iris"},
    {"slot": 7, "attribute": "Gobo1PosRotate"}, {"slot": 8, "attribute": "Zoom", "fine": true})"));
    ASSERT_EQ(t.modes.size(), 1u);
    const DmxMode& m = t.modes[0];
    EXPECT_EQ(m.footprint, 8);
    expect_range(channel_of(m, Attribute::Tilt).ranges.at(0), 0, 255, RangeKind::linear, -135, 135);
    expect_range(channel_of(m, Attribute::Zoom).ranges.at(0), 0, 65535, RangeKind::linear, 10, 30);
    expect_range(channel_of(m, Attribute::Iris).ranges.at(0), 0, 255, RangeKind::linear, 0, 1);
    expect_range(channel_of(m, Attribute::Gobo1PosRotate).ranges.at(0), 0, 255, RangeKind::linear, 0, 360);
}

TEST_F(FixtureTypeFile, RangesAreSortedAndMayLeaveGaps) {
    const FixtureType t = load(with(base, R"({"dmx": [0, 31], "kind": "closed"},
      {"dmx": [32, 63], "kind": "open"},)",
                                    R"({"dmx": [40, 63], "kind": "open"},
      {"dmx": [0, 31], "kind": "closed"},)"));
    const DmxChannel& shutter = channel_of(t.modes.at(0), Attribute::Shutter1);
    ASSERT_EQ(shutter.ranges.size(), 3u);
    expect_range(shutter.ranges[0], 0, 31, RangeKind::closed, 0, 1);
    expect_range(shutter.ranges[1], 40, 63, RangeKind::open, 0, 1);
    expect_range(shutter.ranges[2], 64, 255, RangeKind::strobe, 1, 20);
}

TEST_F(FixtureTypeFile, AnUnmodelledSlotCountsInTheFootprint) {
    const FixtureType t = load(with(base, R"({"dmx": [64, 255], "kind": "strobe", "physical": [1, 20]}]})",
                                    R"({"dmx": [64, 255], "kind": "strobe", "physical": [1, 20]}]},
    {"slot": 5, "unmodelled": "Control"})"));
    EXPECT_EQ(t.modes.at(0).footprint, 5);
    EXPECT_EQ(t.modes.at(0).channels.size(), 3u);
}

TEST_F(FixtureTypeFile, SixteenBitRangesUseTheFullResolution) {
    const FixtureType t = load(with(base, R"({"slot": 1, "attribute": "Pan", "default": 32768})",
                                    R"({"slot": 1, "attribute": "Pan", "ranges": [
      {"dmx": [0, 65535], "kind": "linear", "physical": [-180, 180]}]})"));
    expect_range(channel_of(t.modes.at(0), Attribute::Pan).ranges.at(0), 0, 65535, RangeKind::linear, -180, 180);
}

// --- Each validation error, with its exact message ---

TEST_F(FixtureTypeFile, UnknownAttribute) {
    EXPECT_EQ(error_of(with(base, R"("attribute": "Gobo1")", R"("attribute": "Gobo3")")),
              at("modes[0].channels[2].attribute: unknown attribute \"Gobo3\" (Pan, Tilt, Dimmer, "
                 "Zoom, Focus1, Iris, Frost1, Prism1, Prism1PosRotate, Gobo1, Gobo1PosRotate, Gobo2, "
                 "Gobo2PosRotate, Color1, ColorAdd_R, ColorAdd_G, ColorAdd_B, ColorAdd_W, ColorSub_C, "
                 "ColorSub_M, ColorSub_Y, CTO, Shutter1, Haze1, Fan1)"));
}

TEST_F(FixtureTypeFile, OverlappingRangesNameBoth) {
    EXPECT_EQ(error_of(with(base, "[128, 255]", "[100, 255]")),
              at("modes[0].channels[2].ranges[1].dmx: [100, 255] overlaps ranges[0] [0, 127]"));
    EXPECT_EQ(error_of(with(base, "[64, 255]", "[31, 255]")),
              at("modes[0].channels[3].ranges[2].dmx: [31, 255] overlaps ranges[0] [0, 31]"));
}

TEST_F(FixtureTypeFile, RangeOutsideTheChannelsResolution) {
    EXPECT_EQ(error_of(with(base, "[64, 255]", "[64, 256]")),
              at("modes[0].channels[3].ranges[2].dmx: [64, 256] is outside the channel's 8-bit "
                 "range 0..255"));
    EXPECT_EQ(error_of(with(base, R"({"slot": 1, "attribute": "Pan", "default": 32768})",
                            R"({"slot": 1, "attribute": "Pan", "ranges": [
      {"dmx": [0, 65536], "kind": "linear"}]})")),
              at("modes[0].channels[0].ranges[0].dmx: [0, 65536] is outside the channel's 16-bit "
                 "range 0..65535"));
    EXPECT_EQ(error_of(with(base, "[0, 31]", "[-1, 31]")),
              at("modes[0].channels[3].ranges[0].dmx: [-1, 31] is outside the channel's 8-bit "
                 "range 0..255"));
    // Without its fine entry, pan is 8-bit and its 16-bit default no longer fits.
    EXPECT_EQ(error_of(with(base, R"({"slot": 2, "attribute": "Pan", "fine": true})",
                            R"({"slot": 2, "unmodelled": "Speed"})")),
              at("modes[0].channels[0].default: 32768 is out of range [0, 255]"));
}

TEST_F(FixtureTypeFile, BadDmxPairs) {
    EXPECT_EQ(error_of(with(base, "[32, 63]", "[63, 32]")),
              at("modes[0].channels[3].ranges[1].dmx: [63, 32] runs backwards (from is above to)"));
    EXPECT_EQ(error_of(with(base, "[32, 63]", "[32.5, 63]")),
              at("modes[0].channels[3].ranges[1].dmx: expected [from, to] in whole DMX values, "
                 "got [32.5,63]"));
}

TEST_F(FixtureTypeFile, FineEntryWithoutCoarse) {
    EXPECT_EQ(error_of(with(base, R"({"slot": 1, "attribute": "Pan", "default": 32768})",
                            R"({"slot": 1, "attribute": "Tilt"})")),
              at("modes[0].channels[1]: fine Pan entry on slot 2 has no coarse Pan entry in this mode"));
}

TEST_F(FixtureTypeFile, FineEntryTakesNoRanges) {
    EXPECT_EQ(error_of(with(base, R"({"slot": 2, "attribute": "Pan", "fine": true})",
                            R"({"slot": 2, "attribute": "Pan", "fine": true, "default": 0})")),
              at("modes[0].channels[1].default: field \"default\" does not apply to a fine entry "
                 "(the coarse Pan entry holds the channel's default and ranges)"));
}

TEST_F(FixtureTypeFile, TwoEntriesOnTheSameSlot) {
    EXPECT_EQ(error_of(with(base, R"({"slot": 4, "attribute": "Shutter1")", R"({"slot": 3, "attribute": "Shutter1")")),
              at("modes[0].channels[3].slot: slot 3 is already used by channels[2] (Gobo1)"));
    EXPECT_EQ(error_of(with(base, R"({"slot": 2, "attribute": "Pan", "fine": true})",
                            R"({"slot": 1, "attribute": "Pan", "fine": true})")),
              at("modes[0].channels[1].slot: slot 1 is already used by channels[0] (Pan)"));
}

TEST_F(FixtureTypeFile, AnAttributeTwiceInAMode) {
    EXPECT_EQ(error_of(with(base, R"("attribute": "Shutter1")", R"("attribute": "Gobo1")")),
              at("modes[0].channels[3].attribute: Gobo1 is already on slot 3 (channels[2])"));
}

TEST_F(FixtureTypeFile, SlotPastTheWheel) {
    EXPECT_EQ(error_of(with(base, R"("kind": "slot", "slot": 1})", R"("kind": "slot", "slot": 2})")),
              at("modes[0].channels[2].ranges[1].slot: slot 2 is past the last slot of "
                 "gobo_wheels[0] \"Gobos\" (0..1)"));
}

TEST_F(FixtureTypeFile, ChannelWithoutItsWheel) {
    EXPECT_EQ(error_of(with(base, R"("attribute": "Gobo1")", R"("attribute": "Gobo2")")),
              at("modes[0].channels[2].attribute: a Gobo2 channel needs gobo_wheels[1], which this "
                 "type lacks"));
    EXPECT_EQ(error_of(with(base, R"("attribute": "Shutter1")", R"("attribute": "ColorSub_C")")),
              at("modes[0].channels[3].attribute: a ColorSub_C channel needs CMY mixing "
                 "(\"color\": {\"cmy\": true})"));
}

// A hazer's channels need its haze figure: without it they would drive nothing.
TEST_F(FixtureTypeFile, HazerChannelsNeedTheHazeFigure) {
    EXPECT_EQ(error_of(with(base, R"("attribute": "Shutter1", "ranges": [
      {"dmx": [0, 31], "kind": "closed"},
      {"dmx": [32, 63], "kind": "open"},
      {"dmx": [64, 255], "kind": "strobe", "physical": [1, 20]}])",
                            R"("attribute": "Haze1")")),
              at("modes[0].channels[3].attribute: a Haze1 channel needs a hazer's haze (\"physical\": {\"haze\": "
                 "percent})"));
    const std::string hazer = with(base, R"("zoom": [10, 30])", R"("zoom": [10, 30], "luminous_flux": 0, "haze": 25)");
    const FixtureType t = load(with(hazer, R"("attribute": "Shutter1", "ranges": [
      {"dmx": [0, 31], "kind": "closed"},
      {"dmx": [32, 63], "kind": "open"},
      {"dmx": [64, 255], "kind": "strobe", "physical": [1, 20]}])",
                                    R"("attribute": "Fan1")"));
    EXPECT_EQ(t.haze_percent, 25.0f);
    EXPECT_EQ(t.luminous_flux_lm, 0.0f);
    // Without ranges, 0..1 over the channel.
    expect_range(channel_of(t.modes.at(0), Attribute::Fan1).ranges.at(0), 0, 255, RangeKind::linear, 0, 1);
    EXPECT_EQ(load(base).haze_percent, 0.0f) << "a light's default";
}

// The field angles at the zoom's ends, kept as ratios to the beam angle; the older
// edge_softness maps onto one (field = beam / (1 - edge / 2)), the default 0.15.
TEST_F(FixtureTypeFile, FieldAnglesOrTheirLegacyEdgeSoftness) {
    const auto with_physical = [&](const std::string& fields) {
        return with(base, R"("zoom": [10, 30])", R"("zoom": [10, 30], )" + fields);
    };
    const FixtureType field = load(with_physical(R"("field": [15, 36])"));
    EXPECT_FLOAT_EQ(field.field_to_beam_narrow, 1.5f);
    EXPECT_FLOAT_EQ(field.field_to_beam_wide, 1.2f);
    const FixtureType soft = load(with_physical(R"("edge_softness": 0.6)"));
    EXPECT_FLOAT_EQ(soft.field_to_beam_narrow, 1.0f / 0.7f);
    EXPECT_FLOAT_EQ(soft.field_to_beam_wide, 1.0f / 0.7f);
    EXPECT_FLOAT_EQ(load(with_physical(R"("edge_softness": 1)")).field_to_beam_wide, 2.0f);
    EXPECT_FLOAT_EQ(load(base).field_to_beam_narrow, 1.0f / 0.925f);

    EXPECT_EQ(error_of(with_physical(R"("field": [15, 36], "edge_softness": 0.6)")),
              at("physical.edge_softness: give \"field\" or the older \"edge_softness\", not both"));
    EXPECT_EQ(error_of(with_physical(R"("field": [10, 36])")),
              at("physical.field: expected field angles 1.05 to 3 times the zoom's beam angles [10, 30], got [10, "
                 "36]"));
    EXPECT_EQ(error_of(with_physical(R"("field": [15, 95])")),
              at("physical.field: expected field angles 1.05 to 3 times the zoom's beam angles [10, 30], got [15, "
                 "95]"));
    EXPECT_EQ(error_of(with_physical(R"("field": [15])")), at("physical.field: expected [x, y], got [15]"));
    EXPECT_EQ(error_of(with_physical(R"("edge_softness": 1.5)")),
              at("physical.edge_softness: 1.5 is out of range [0, 1]"));
    EXPECT_EQ(error_of(with_physical(R"("edge_softness": -0.1)")),
              at("physical.edge_softness: -0.1 is out of range [0, 1]"));
    EXPECT_EQ(error_of(with_physical(R"("edge_softness": "soft")")),
              at("physical.edge_softness: expected a number, got \"soft\""));
}

// A type's own gobo: a path relative to the type file, named by its file so that two types'
// images of one name never meet.
TEST_F(FixtureTypeFile, GoboImageBesideTheTypeFile) {
    fs::create_directories(dir() / "my gobos");
    fs::copy_file(gobo_dir / "star.png", dir() / "my gobos" / "moon.png");
    const FixtureType t = load(with(base, R"("gobo": "star")", R"("gobo": "my gobos/moon.png")"));
    ASSERT_EQ(t.gobo_wheels.at(0).slots.size(), 2u);
    EXPECT_EQ(t.gobo_wheels[0].slots[1].gobo, (dir() / "my gobos/moon.png").string());
    EXPECT_EQ(t.gobo_wheels[0].slots[1].name, "Star");
    EXPECT_EQ(error_of(with(base, R"("gobo": "star")", R"("gobo": "my gobos/none.png")")),
              at("gobo_wheels[0].slots[0].gobo: unknown gobo \"my gobos/none.png\" (no file " +
                 (dir() / "my gobos/none.png").string() + ")"));
    // A bare name is always a built-in image, never one beside the file.
    fs::copy_file(gobo_dir / "star.png", dir() / "moon.png");
    EXPECT_EQ(error_of(with(base, R"("gobo": "star")", R"("gobo": "moon")")),
              at("gobo_wheels[0].slots[0].gobo: unknown gobo \"moon\" (no file " + (gobo_dir / "moon.png").string() +
                 ")"));
}

TEST_F(FixtureTypeFile, GoboImageMissing) {
    EXPECT_EQ(error_of(with(base, R"("gobo": "star")", R"("gobo": "stars")")),
              at("gobo_wheels[0].slots[0].gobo: unknown gobo \"stars\" (no file " + (gobo_dir / "stars.png").string() +
                 ")"));
}

TEST_F(FixtureTypeFile, UnknownRangeKind) {
    EXPECT_EQ(error_of(with(base, R"("kind": "closed")", R"("kind": "shut")")),
              at("modes[0].channels[3].ranges[0].kind: unknown range kind \"shut\" (linear, slot, "
                 "spin, shake, open, closed or strobe)"));
}

TEST_F(FixtureTypeFile, RangeKindForAnotherAttribute) {
    EXPECT_EQ(error_of(with(base, R"("kind": "closed")", R"("kind": "linear")")),
              at("modes[0].channels[3].ranges[0].kind: kind \"linear\" does not apply to a "
                 "Shutter1 channel (open, closed or strobe)"));
    EXPECT_EQ(error_of(with(base, R"({"dmx": [0, 31], "kind": "closed"})",
                            R"({"dmx": [0, 31], "kind": "closed", "physical": [0, 1]})")),
              at("modes[0].channels[3].ranges[0].physical: field \"physical\" does not apply to a "
                 "closed range"));
}

TEST_F(FixtureTypeFile, UnknownFields) {
    EXPECT_EQ(error_of(with(base, R"("name": "Tiny",)", R"("name": "Tiny", "modle": "X",)")),
              at("unknown field \"modle\""));
    EXPECT_EQ(error_of(with(base, R"("pan_range")", R"("pan_rnage")")), at("physical: unknown field \"pan_rnage\""));
    EXPECT_EQ(error_of(with(base, R"("physical": [1, 20]})", R"("physical": [1, 20], "hz": 3})")),
              at("modes[0].channels[3].ranges[2]: unknown field \"hz\""));
    EXPECT_EQ(error_of(with(base, R"({"name": "Star", "gobo": "star"})",
                            R"({"name": "Star", "gobo": "star", "color": [1, 1, 1]})")),
              at("gobo_wheels[0].slots[0]: unknown field \"color\""));
}

TEST_F(FixtureTypeFile, MissingRequiredFields) {
    EXPECT_EQ(error_of(with(base, R"("manufacturer": "Test",)", "")), at("missing field \"manufacturer\""));
    EXPECT_EQ(error_of(with(base, R"({"slot": 4, "attribute": "Shutter1", )", R"({"slot": 4, )")),
              at("modes[0].channels[3]: missing field \"attribute\""));
    EXPECT_EQ(error_of(with(base, R"({"slot": 2, "attribute")", R"({"attribute")")),
              at("modes[0].channels[1]: missing field \"slot\""));
    EXPECT_EQ(error_of(with(base, R"(, "kind": "closed")", "")),
              at("modes[0].channels[3].ranges[0]: missing field \"kind\""));
    EXPECT_EQ(error_of(with(base, R"("dmx": [32, 63], )", "")),
              at("modes[0].channels[3].ranges[1]: missing field \"dmx\""));
    EXPECT_EQ(error_of(with(base, R"(, "physical": [1, 20])", "")),
              at("modes[0].channels[3].ranges[2]: missing field \"physical\""));
    EXPECT_EQ(error_of(with(base, R"("kind": "slot", "slot": 0)", R"("kind": "slot")")),
              at("modes[0].channels[2].ranges[0]: missing field \"slot\""));
    EXPECT_EQ(error_of(with(base, R"({"name": "Star", "gobo": "star"})", R"({"name": "Star"})")),
              at("gobo_wheels[0].slots[0]: missing field \"gobo\""));
    // A wheel channel has no default meaning: its ranges say which DMX values pick which slot.
    EXPECT_EQ(error_of(with(base, R"({"slot": 3, "attribute": "Gobo1", "ranges": [
      {"dmx": [0, 127], "kind": "slot", "slot": 0},
      {"dmx": [128, 255], "kind": "slot", "slot": 1}]})",
                            R"({"slot": 3, "attribute": "Gobo1"})")),
              at("modes[0].channels[2]: a Gobo1 channel needs \"ranges\" (which DMX values do what)"));
}

TEST_F(FixtureTypeFile, SlotsAreNumberedFromOne) {
    EXPECT_EQ(error_of(with(base, R"({"slot": 1, "attribute": "Pan")", R"({"slot": 0, "attribute": "Pan")")),
              at("modes[0].channels[0].slot: 0 is out of range [1, 512]"));
    EXPECT_EQ(error_of(
                  with(base, R"({"slot": 4, "attribute": "Shutter1")", R"({"slot": 513, "attribute": "Shutter1")")),
              at("modes[0].channels[3].slot: 513 is out of range [1, 512]"));
    // The footprint is the highest slot, and every slot below it is listed.
    EXPECT_EQ(error_of(with(base, R"({"slot": 4, "attribute": "Shutter1")", R"({"slot": 6, "attribute": "Shutter1")")),
              at("modes[0].channels: slot 4 has no entry (every slot up to the footprint 6 needs "
                 "one; \"unmodelled\" marks one previs ignores)"));
}

TEST_F(FixtureTypeFile, OtherBadValues) {
    EXPECT_EQ(error_of(with(base, R"("zoom": [10, 30])", R"("zoom": [30, 10])")),
              at("physical.zoom: expected [min, max] beam angles with 0 < min <= max < 180, got "
                 "[30, 10]"));
    EXPECT_EQ(error_of(with(base, R"("color": [1, 0, 0])", R"("color": [1.5, 0, 0])")),
              at("color.wheel.slots[0].color: [1.5,0,0] has a component outside [0, 1]"));
    EXPECT_EQ(error_of(with(base, R"("name": "Tiny",)", R"("name": "Tiny", "dimmer_curve": "log",)")),
              at("dimmer_curve: unknown dimmer curve \"log\" (linear, square or s_curve)"));
    EXPECT_EQ(error_of(with(base, R"("fine": true)", R"("fine": 1)")),
              at("modes[0].channels[1].fine: expected true or false, got 1"));
    EXPECT_EQ(error_of(with(base, R"("name": "Tiny",)",
                            R"("name": "Tiny", "prism_wheel": {"slots": [{"name": "P", "facets": 1}]},)")),
              at("prism_wheel.slots[0].facets: 1 is out of range [2, 64]"));
    EXPECT_EQ(error_of(with(base, R"({"name": "Std", "channels": [)",
                            R"({"name": "Std", "channels": [{"slot": 1, "attribute": "Dimmer"}]},
    {"name": "Std", "channels": [)")),
              at("modes[1].name: duplicate mode name \"Std\""));
    EXPECT_EQ(error_of(with(base, R"("physical": [1, 20]})", R"("physical": [-1, 20]})")),
              at("modes[0].channels[3].ranges[2].physical: [-1,20] has a component outside [0, 100]"));
}

TEST_F(FixtureTypeFile, MalformedJsonNamesLineAndColumn) {
    const std::string message = error_of(with(base, R"("name": "Tiny",)", R"("name": "Tiny",,)"));
    EXPECT_EQ(message.rfind(at("").substr(0, at("").size() - 2) + ":3:", 0), 0u) << message;
    EXPECT_NE(message.find("malformed JSON"), std::string::npos) << message;
}

// ---------------------------------------------------------------------------------------------
// Hardening: every number within its documented range, and files that are not type files.

TEST_F(FixtureTypeFile, NumbersOutsideTheirRanges) {
    struct Bad {
        std::string from, to, expected;
    };
    const std::vector<Bad> table = {
        // 1e308 is finite as a double, infinite as the float the type holds.
        {R"("pan_range": 540)", R"("pan_range": 1e308)", "physical.pan_range: 1e+308 is out of range [0, 720]"},
        {R"("zoom": [10, 30])", R"("zoom": [1e308, 30])",
         "physical.zoom: [1e+308,30] has a component outside (0, 180)"},
        {R"("zoom": [10, 30])", R"("zoom": [10, 30], "pan_speed": 1e308)",
         "physical.pan_speed: 1e+308 is out of range (0, 10000)"},
        {R"("zoom": [10, 30])", R"("zoom": [10, 30], "luminous_flux": -1)",
         "physical.luminous_flux: -1 is out of range [0, 1e+07]"},
        {R"("zoom": [10, 30])", R"("zoom": [10, 30], "haze": -5)", "physical.haze: -5 is out of range [0, 100]"},
        {R"("zoom": [10, 30])", R"("zoom": [10, 30], "haze": 100.5)", "physical.haze: 100.5 is out of range [0, 100]"},
        {R"("zoom": [10, 30])", R"("zoom": [10, 30], "edge_softness": 1e308)",
         "physical.edge_softness: 1e+308 is out of range [0, 1]"},
        {R"("zoom": [10, 30])", R"("zoom": [10, 30], "body": [0, 0.3, 0.5])",
         "physical.body: [0,0.3,0.5] has a component outside (0, 10]"},
        {R"("zoom": [10, 30])", R"("zoom": [10, 30], "body": [0.4, 0.3, 1e308])",
         "physical.body: [0.4,0.3,1e+308] has a component outside (0, 10]"},
        {R"("color": {"wheel")", R"("color": {"cto_kelvin": 1e308, "wheel")",
         "color.cto_kelvin: 1e+308 is out of range [1000, 10000]"},
        {R"("color": [1, 0, 0])", R"("color": [1e308, 0, 0])",
         "color.wheel.slots[0].color: [1e+308,0,0] has a component outside [0, 1]"},
        {R"("physical": [1, 20])", R"("physical": [1, 1e308])",
         "modes[0].channels[3].ranges[2].physical: [1,1e+308] has a component outside [0, 100]"},
        // A linear Pan range within the type's own travel, so a decoded state is one a cue takes.
        {R"({"slot": 1, "attribute": "Pan", "default": 32768})",
         R"({"slot": 1, "attribute": "Pan", "default": 32768, "ranges": [
              {"dmx": [0, 65535], "kind": "linear", "physical": [-300, 300]}]})",
         "modes[0].channels[0].ranges[0].physical: [-300,300] has a component outside [-270, 270]"},
        {R"({"dmx": [128, 255], "kind": "slot", "slot": 1})",
         R"({"dmx": [128, 200], "kind": "slot", "slot": 1}, {"dmx": [201, 255], "kind": "spin", "physical": [1, 1e308]})",
         "modes[0].channels[2].ranges[2].physical: [1,1e+308] has a component outside [-1000, 1000]"},
        {R"({"dmx": [128, 255], "kind": "slot", "slot": 1})",
         R"({"dmx": [128, 200], "kind": "slot", "slot": 1}, {"dmx": [201, 255], "kind": "shake", "slot": 1, "physical": [-1, 5]})",
         "modes[0].channels[2].ranges[2].physical: [-1,5] has a component outside [0, 100]"},
        {R"("default": 32768)", R"("default": 1e308)",
         "modes[0].channels[0].default: expected a whole number, got 1e+308"},
        // A typo'd duplicate fails like an unknown field.
        {R"("name": "Tiny",)", R"("name": "Tiny", "name": "Tinier",)", "duplicate field \"name\""},
        {R"({"slot": 2, "attribute": "Pan", "fine": true})",
         R"({"slot": 2, "attribute": "Pan", "fine": true, "slot": 5})",
         "modes[0].channels[1]: duplicate field \"slot\""},
    };
    for (const Bad& bad : table) {
        SCOPED_TRACE(bad.to);
        EXPECT_EQ(error_of(with(base, bad.from, bad.to)), at(bad.expected));
    }
}

TEST_F(FixtureTypeFile, NumbersBeyondADoubleAndDeepNesting) {
    const std::string file = (dir() / "type.json").string();
    // Line 4 is `  "physical": {"pan_range": 540, ...`.
    EXPECT_EQ(error_of(with(base, R"("pan_range": 540)", R"("pan_range": 1e999)")),
              file + ":4:33: number 1e999 is out of range");
    EXPECT_EQ(error_of(
                  with(base, R"("name": "Tiny",)", R"("name": "Tiny", "notes": )" + test::nested_arrays(100000) + ",")),
              file + ":3:91: nested deeper than 64 levels");  // the notes' 64th bracket: column 28 + 63
}

TEST_F(FixtureTypeFile, FilesThatAreNotTypeFiles) {
    const auto error = [](const fs::path& file) {
        auto type = io::load_fixture_type(file, gobo_dir);
        return type ? std::string("loaded") : type.error().message;
    };
    EXPECT_EQ(error("/dev/zero"), "/dev/zero: not a regular file (a character device)");
    test::make_fifo(dir() / "fifo.json");
    EXPECT_EQ(error(dir() / "fifo.json"), (dir() / "fifo.json").string() + ": not a regular file (a FIFO)");
    test::make_sparse_file(dir() / "huge.json", std::uintmax_t(1) << 30);
    EXPECT_EQ(error(dir() / "huge.json"),
              (dir() / "huge.json").string() +
                  ": too large: 1073741824 bytes, more than the 16 MiB a JSON file may have");
}
