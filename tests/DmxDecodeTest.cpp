// DMX -> physical decoding of previs::core, fed from literal byte arrays (as OLA's ArtNetNodeTest
// feeds a literal packet), with fixture types built in code; and encoding, its inverse, checked
// against literal bytes and by decoding what it wrote.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <iterator>
#include <span>
#include <vector>

#include "previs/core/dmx.hpp"
#include "previs/core/fixture_type.hpp"

namespace previs {
namespace {

DmxRange linear(std::uint32_t a, std::uint32_t b, float from, float to) {
    return {a, b, RangeKind::linear, from, to, 0};
}
DmxRange slot(std::uint32_t a, std::uint32_t b, int s) { return {a, b, RangeKind::slot, 0, 0, s}; }
DmxRange kind(std::uint32_t a, std::uint32_t b, RangeKind k, float from = 0, float to = 0, int s = 0) {
    return {a, b, k, from, to, s};
}
DmxChannel channel(Attribute a, int coarse, std::vector<DmxRange> ranges) {
    DmxChannel c;
    c.attribute = a;
    c.coarse = coarse;
    c.ranges = std::move(ranges);
    return c;
}

const glm::vec3 kRed{1.0f, 0.05f, 0.02f};
const glm::vec3 kBlue{0.1f, 0.2f, 1.0f};

// Slot offsets of the "Extended" mode.
enum Slot {
    kPan,
    kPanFine,
    kTilt,
    kDimmer,
    kShutter,
    kGobo1,
    kGobo1Rot,
    kColor1,
    kCyan,
    kMagenta,
    kYellow,
    kCto,
    kZoom,
    kFocus,
    kIris,
    kFrost,
    kPrism,
    kPrismRot,
    kGobo2,
    kGobo2Rot,
    kFootprint
};

// A moving-head spot as a DMX chart would describe it.
FixtureType make_spot() {
    FixtureType t;
    t.manufacturer = "Test";
    t.name = "Spot";
    t.dimmer_curve = DimmerCurve::square;
    t.color_wheel = Wheel{"Colours", {{"Open", "", glm::vec3(1.0f)}, {"Red", "", kRed}, {"Blue", "", kBlue}}};

    DmxMode m;
    m.name = "Extended";
    m.footprint = kFootprint;
    DmxChannel pan = channel(Attribute::Pan, kPan, {linear(0, 65535, -270, 270)});
    pan.fine = kPanFine;
    m.channels.push_back(pan);
    m.channels.push_back(channel(Attribute::Tilt, kTilt, {linear(0, 255, -135, 135)}));
    m.channels.push_back(channel(Attribute::Dimmer, kDimmer, {linear(0, 255, 0, 1)}));
    m.channels.push_back(channel(Attribute::Shutter1, kShutter,
                                 {kind(0, 9, RangeKind::closed), kind(10, 19, RangeKind::open),
                                  kind(20, 199, RangeKind::strobe, 1, 25), kind(200, 255, RangeKind::open)}));
    // 100..127 is in no range.
    m.channels.push_back(
        channel(Attribute::Gobo1, kGobo1,
                {slot(0, 9, 0), slot(10, 19, 1), slot(20, 29, 2), slot(30, 39, 3),
                 kind(40, 69, RangeKind::shake, 0.5f, 5.0f, 1), kind(70, 99, RangeKind::shake, 0.5f, 5.0f, 2),
                 kind(128, 191, RangeKind::spin, 10, 100), kind(192, 255, RangeKind::spin, -10, -100)}));
    m.channels.push_back(channel(Attribute::Gobo1PosRotate, kGobo1Rot,
                                 {linear(0, 127, -180, 180), kind(128, 191, RangeKind::spin, 0, -60),
                                  kind(192, 255, RangeKind::spin, 60, 0)}));
    m.channels.push_back(channel(Attribute::Color1, kColor1, {slot(0, 15, 0), slot(16, 31, 1), slot(32, 47, 2)}));
    m.channels.push_back(channel(Attribute::ColorSub_C, kCyan, {linear(0, 255, 0, 1)}));
    m.channels.push_back(channel(Attribute::ColorSub_M, kMagenta, {linear(0, 255, 0, 1)}));
    m.channels.push_back(channel(Attribute::ColorSub_Y, kYellow, {linear(0, 255, 0, 1)}));
    m.channels.push_back(channel(Attribute::CTO, kCto, {linear(0, 255, 0, 1)}));
    m.channels.push_back(channel(Attribute::Zoom, kZoom, {linear(0, 255, 36, 8)}));  // narrows
    m.channels.push_back(channel(Attribute::Focus1, kFocus, {linear(0, 255, 0, 1)}));
    m.channels.push_back(channel(Attribute::Iris, kIris, {linear(0, 255, 1, 0.1f)}));
    m.channels.push_back(channel(Attribute::Frost1, kFrost, {linear(0, 255, 0, 1)}));
    m.channels.push_back(channel(Attribute::Prism1, kPrism, {slot(0, 127, 0), slot(128, 255, 1)}));
    m.channels.push_back(channel(Attribute::Prism1PosRotate, kPrismRot,
                                 {linear(0, 127, 0, 360), kind(128, 255, RangeKind::spin, -30, 30)}));
    m.channels.push_back(channel(Attribute::Gobo2, kGobo2, {slot(0, 127, 0), slot(128, 255, 4)}));
    m.channels.push_back(channel(Attribute::Gobo2PosRotate, kGobo2Rot,
                                 {linear(0, 127, 0, 360), kind(128, 255, RangeKind::spin, -20, 20)}));
    t.modes.push_back(m);

    DmxMode basic;
    basic.name = "Basic";
    basic.footprint = 3;
    basic.channels.push_back(channel(Attribute::Pan, 0, {linear(0, 255, -270, 270)}));
    basic.channels.push_back(channel(Attribute::Tilt, 1, {linear(0, 255, -135, 135)}));
    basic.channels.push_back(channel(Attribute::Dimmer, 2, {linear(0, 255, 0, 1)}));
    t.modes.push_back(basic);
    return t;
}

// Everything at rest: pan and tilt centred, dark, shutter open, open wheels, no CMY or CTO.
constexpr std::uint8_t kRest[kFootprint] = {
    0x80, 0x00, 0x80, 0x00, 0xFF, 0x00, 0x40, 0x00, 0x00, 0x00,
    0x00, 0x00, 0x00, 0x80, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
};

struct Decoder {
    FixtureType type = make_spot();
    std::uint8_t frame[kFootprint];
    Decoder() { std::copy(std::begin(kRest), std::end(kRest), frame); }
    FixtureState operator()(const FixtureState& defaults = {}) const {
        return decode(type, type.modes[0], frame, defaults);
    }
};

constexpr float kPanStep = 540.0f / 65535.0f;

TEST(DmxDecode, ChannelValueIsCoarseTimes256PlusFine) {
    const std::uint8_t frame[] = {0x12, 0x34, 0xAB};
    DmxChannel c = channel(Attribute::Pan, 0, {});
    EXPECT_EQ(channel_value(c, frame), 0x12u);
    c.fine = 1;
    EXPECT_EQ(channel_value(c, frame), 0x1234u);
    c.coarse = 2;
    c.fine = 0;  // the fine slot may come first
    EXPECT_EQ(channel_value(c, frame), 0xAB12u);
}

TEST(DmxDecode, SixteenBitPan) {
    const FixtureType type = make_spot();
    const DmxMode& mode = type.modes[0];
    std::uint8_t frame[kFootprint];
    std::copy(std::begin(kRest), std::end(kRest), frame);

    const std::uint8_t centre[] = {0x80, 0x00};
    std::copy(std::begin(centre), std::end(centre), frame);
    EXPECT_NEAR(decode(type, mode, frame).pan_deg, 0.0f, kPanStep);
    EXPECT_GT(decode(type, mode, frame).pan_deg, 0.0f);  // 32768 is just past the middle

    frame[kPanFine] = 0x01;  // the fine byte moves it by one step
    EXPECT_NEAR(decode(type, mode, frame).pan_deg, -270.0f + 32769.0f * kPanStep, 1e-3f);

    frame[kPan] = 0xFF;
    frame[kPanFine] = 0xFF;
    EXPECT_NEAR(decode(type, mode, frame).pan_deg, 270.0f, 1e-4f);
    frame[kPan] = 0x00;
    frame[kPanFine] = 0x00;
    EXPECT_NEAR(decode(type, mode, frame).pan_deg, -270.0f, 1e-4f);
    frame[kPan] = 0x40;  // a quarter: -135 within one step
    EXPECT_NEAR(decode(type, mode, frame).pan_deg, -135.0f, kPanStep);
}

TEST(DmxDecode, EightBitTilt) {
    const std::uint8_t frame[] = {0x80, 0x00, 0x40, 0x00, 0xFF, 0x00, 0x40, 0x00, 0x00, 0x00,
                                  0x00, 0x00, 0x00, 0x80, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00};
    const FixtureType type = make_spot();
    EXPECT_NEAR(decode(type, type.modes[0], frame).tilt_deg, -135.0f + 270.0f * 64.0f / 255.0f, 1e-4f);
    const std::uint8_t high[] = {0x80, 0x00, 0xC0, 0x00, 0xFF, 0x00, 0x40, 0x00, 0x00, 0x00,
                                 0x00, 0x00, 0x00, 0x80, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00};
    EXPECT_NEAR(decode(type, type.modes[0], high).tilt_deg, -135.0f + 270.0f * 192.0f / 255.0f, 1e-4f);
}

TEST(DmxDecode, DimmerCurves) {
    Decoder d;
    d.frame[kDimmer] = 128;
    const float x = 128.0f / 255.0f;
    EXPECT_NEAR(d().dimmer, x * x, 1e-6f);
    d.type.dimmer_curve = DimmerCurve::linear;
    EXPECT_NEAR(d().dimmer, x, 1e-6f);
    d.type.dimmer_curve = DimmerCurve::s_curve;
    d.frame[kDimmer] = 64;
    const float y = 64.0f / 255.0f;
    EXPECT_NEAR(d().dimmer, y * y * (3 - 2 * y), 1e-6f);
    d.frame[kDimmer] = 255;
    EXPECT_FLOAT_EQ(d().dimmer, 1.0f);
    d.frame[kDimmer] = 0;
    EXPECT_FLOAT_EQ(d().dimmer, 0.0f);
}

TEST(DmxDecode, GoboWheelSlots) {
    Decoder d;
    for (const std::uint8_t v : {20, 25, 29}) {
        d.frame[kGobo1] = v;
        EXPECT_EQ(d().gobos[0].slot, 2) << int(v);
        EXPECT_EQ(d().gobos[0].shake_hz, 0.0f) << int(v);
    }
    d.frame[kGobo1] = 19;
    EXPECT_EQ(d().gobos[0].slot, 1);
    d.frame[kGobo1] = 30;
    EXPECT_EQ(d().gobos[0].slot, 3);
    d.frame[kGobo1] = 0;
    EXPECT_EQ(d().gobos[0].slot, 0);
    d.frame[kGobo2] = 200;
    EXPECT_EQ(d().gobos[1].slot, 4);
    EXPECT_EQ(d().gobos[0].slot, 0);  // the wheels are independent
}

TEST(DmxDecode, GoboShake) {
    Decoder d;
    d.frame[kGobo1] = 40;
    EXPECT_EQ(d().gobos[0].slot, 1);
    EXPECT_FLOAT_EQ(d().gobos[0].shake_hz, 0.5f);
    d.frame[kGobo1] = 69;
    EXPECT_FLOAT_EQ(d().gobos[0].shake_hz, 5.0f);
    d.frame[kGobo1] = 80;
    EXPECT_EQ(d().gobos[0].slot, 2);
    EXPECT_NEAR(d().gobos[0].shake_hz, 0.5f + 4.5f * 10.0f / 29.0f, 1e-5f);
}

TEST(DmxDecode, GoboRotateIndexVersusSpin) {
    Decoder d;
    FixtureState spinning;
    spinning.gobos[0].spin_rpm = 33.0f;

    d.frame[kGobo1Rot] = 96;  // index range
    FixtureState s = d(spinning);
    EXPECT_NEAR(s.gobos[0].rotation_deg, -180.0f + 360.0f * 96.0f / 127.0f, 1e-4f);
    EXPECT_EQ(s.gobos[0].spin_rpm, 0.0f);

    d.frame[kGobo1Rot] = 160;  // first spin range, 0..-60: counter-clockwise
    s = d();
    EXPECT_NEAR(s.gobos[0].spin_rpm, -60.0f * 32.0f / 63.0f, 1e-4f);
    EXPECT_LT(s.gobos[0].spin_rpm, 0.0f);
    d.frame[kGobo1Rot] = 128;
    EXPECT_FLOAT_EQ(d().gobos[0].spin_rpm, 0.0f);
    d.frame[kGobo1Rot] = 191;
    EXPECT_FLOAT_EQ(d().gobos[0].spin_rpm, -60.0f);

    d.frame[kGobo1Rot] = 200;  // second, 60..0: clockwise, slowing
    s = d();
    EXPECT_NEAR(s.gobos[0].spin_rpm, 60.0f - 60.0f * 8.0f / 63.0f, 1e-4f);
    EXPECT_GT(s.gobos[0].spin_rpm, 0.0f);

    FixtureState indexed;
    indexed.gobos[0].rotation_deg = 45.0f;
    EXPECT_FLOAT_EQ(d(indexed).gobos[0].rotation_deg, 45.0f);  // a spin keeps the index

    d.frame[kGobo2Rot] = 255;
    EXPECT_FLOAT_EQ(d().gobos[1].spin_rpm, 20.0f);
    d.frame[kGobo2Rot] = 127;
    EXPECT_FLOAT_EQ(d().gobos[1].rotation_deg, 360.0f);
}

TEST(DmxDecode, GoboWheelSpinWinsOverRotateIndexInAnyChannelOrder) {
    Decoder d;
    d.frame[kGobo1] = 128;   // wheel spin, 10 rpm
    d.frame[kGobo1Rot] = 0;  // rotate channel indexed
    EXPECT_FLOAT_EQ(d().gobos[0].spin_rpm, 10.0f);
    std::swap(d.type.modes[0].channels[4], d.type.modes[0].channels[5]);
    ASSERT_EQ(d.type.modes[0].channels[4].attribute, Attribute::Gobo1PosRotate);
    EXPECT_FLOAT_EQ(d().gobos[0].spin_rpm, 10.0f);
    d.frame[kGobo1] = 255;
    EXPECT_FLOAT_EQ(d().gobos[0].spin_rpm, -100.0f);
}

TEST(DmxDecode, CmyFilters) {
    Decoder d;
    d.frame[kCyan] = 255;
    EXPECT_FLOAT_EQ(d().color.x, 0.0f);
    EXPECT_FLOAT_EQ(d().color.y, 1.0f);
    EXPECT_FLOAT_EQ(d().color.z, 1.0f);
    d.frame[kCyan] = 0;
    d.frame[kMagenta] = 128;
    d.frame[kYellow] = 255;
    const glm::vec3 c = d().color;
    EXPECT_FLOAT_EQ(c.x, 1.0f);
    EXPECT_NEAR(c.y, 1.0f - 128.0f / 255.0f, 1e-6f);
    EXPECT_FLOAT_EQ(c.z, 0.0f);
}

TEST(DmxDecode, ColourWheelSlotColours) {
    Decoder d;
    d.frame[kColor1] = 20;
    FixtureState s = d();
    EXPECT_EQ(s.color_slot, 1);
    EXPECT_FLOAT_EQ(s.color.x, kRed.x);
    EXPECT_FLOAT_EQ(s.color.y, kRed.y);
    EXPECT_FLOAT_EQ(s.color.z, kRed.z);
    d.frame[kColor1] = 40;
    d.frame[kYellow] = 255;  // yellow filter on blue: what is left is blue's red and green
    s = d();
    EXPECT_EQ(s.color_slot, 2);
    EXPECT_FLOAT_EQ(s.color.x, kBlue.x);
    EXPECT_FLOAT_EQ(s.color.y, kBlue.y);
    EXPECT_FLOAT_EQ(s.color.z, 0.0f);
    d.frame[kColor1] = 0;
    d.frame[kYellow] = 0;
    EXPECT_EQ(d().color, glm::vec3(1.0f));
}

TEST(DmxDecode, Cto) {
    Decoder d;
    d.frame[kCto] = 255;
    glm::vec3 c = d().color;
    EXPECT_FLOAT_EQ(c.x, 1.0f);
    EXPECT_NEAR(c.y, 0.63f, 1e-6f);
    EXPECT_NEAR(c.z, 0.32f, 1e-6f);
    d.frame[kCto] = 0;
    EXPECT_EQ(d().color, glm::vec3(1.0f));
    d.frame[kCto] = 51;  // 20 %
    c = d().color;
    EXPECT_NEAR(c.y, 1.0f - 0.2f * 0.37f, 1e-5f);
    EXPECT_NEAR(c.z, 1.0f - 0.2f * 0.68f, 1e-5f);
    d.frame[kCto] = 255;
    d.frame[kColor1] = 20;  // multiplies the wheel colour
    c = d().color;
    EXPECT_NEAR(c.y, kRed.y * 0.63f, 1e-6f);
    EXPECT_NEAR(c.z, kRed.z * 0.32f, 1e-6f);
}

TEST(DmxDecode, AdditiveRgbLevels) {
    FixtureType t;
    t.rgb = true;
    DmxMode m;
    m.name = "RGB";
    m.footprint = 4;
    m.channels.push_back(channel(Attribute::ColorAdd_R, 0, {linear(0, 255, 0, 1)}));
    m.channels.push_back(channel(Attribute::ColorAdd_G, 1, {linear(0, 255, 0, 1)}));
    m.channels.push_back(channel(Attribute::ColorAdd_B, 2, {linear(0, 255, 0, 1)}));
    m.channels.push_back(channel(Attribute::CTO, 3, {linear(0, 255, 0, 1)}));
    const std::uint8_t frame[] = {0xFF, 0x80, 0x00, 0x00};
    const glm::vec3 c = decode(t, m, frame).color;
    EXPECT_FLOAT_EQ(c.x, 1.0f);
    EXPECT_NEAR(c.y, 128.0f / 255.0f, 1e-6f);
    EXPECT_FLOAT_EQ(c.z, 0.0f);
    const std::uint8_t warm[] = {0xFF, 0xFF, 0xFF, 0xFF};
    const glm::vec3 w = decode(t, m, warm).color;
    EXPECT_NEAR(w.y, 0.63f, 1e-6f);
    EXPECT_NEAR(w.z, 0.32f, 1e-6f);
    const std::uint8_t dark[] = {0x00, 0x00, 0x00, 0x00};
    EXPECT_EQ(decode(t, m, dark).color, glm::vec3(0.0f));
}

// An RGBW LED: red, green, blue and a white emitter, as an LED PAR's 4-channel mode.
DmxMode rgbw_mode() {
    DmxMode m;
    m.name = "RGBW";
    m.footprint = 4;
    m.channels.push_back(channel(Attribute::ColorAdd_R, 0, {linear(0, 255, 0, 1)}));
    m.channels.push_back(channel(Attribute::ColorAdd_G, 1, {linear(0, 255, 0, 1)}));
    m.channels.push_back(channel(Attribute::ColorAdd_B, 2, {linear(0, 255, 0, 1)}));
    m.channels.push_back(channel(Attribute::ColorAdd_W, 3, {linear(0, 255, 0, 1)}));
    return m;
}

// White adds to every primary, and full white is full whichever emitters make it.
TEST(DmxDecode, WhiteEmitterAddsToEachPrimary) {
    FixtureType t;
    t.rgb = true;
    const DmxMode m = rgbw_mode();
    const std::uint8_t white_only[] = {0x00, 0x00, 0x00, 0xFF};
    EXPECT_EQ(decode(t, m, white_only).color, glm::vec3(1.0f));
    const std::uint8_t pastel[] = {0xFF, 0x00, 0x00, 0x33};  // red with a fifth of white
    const glm::vec3 p = decode(t, m, pastel).color;
    EXPECT_FLOAT_EQ(p.x, 1.0f);  // 1 + 0.2, held at 1
    EXPECT_NEAR(p.y, 0.2f, 1e-6f);
    EXPECT_NEAR(p.z, 0.2f, 1e-6f);
    const std::uint8_t all[] = {0xFF, 0xFF, 0xFF, 0xFF};
    EXPECT_EQ(decode(t, m, all).color, glm::vec3(1.0f));
    const std::uint8_t dark[] = {0x00, 0x00, 0x00, 0x00};
    EXPECT_EQ(decode(t, m, dark).color, glm::vec3(0.0f));
}

TEST(DmxDecode, ShutterStrobeClosedOpen) {
    Decoder d;
    d.frame[kShutter] = 20;
    FixtureState s = d();
    EXPECT_EQ(s.shutter, ShutterMode::strobe);
    EXPECT_FLOAT_EQ(s.strobe_hz, 1.0f);
    d.frame[kShutter] = 199;
    EXPECT_FLOAT_EQ(d().strobe_hz, 25.0f);
    d.frame[kShutter] = 110;
    EXPECT_NEAR(d().strobe_hz, 1.0f + 24.0f * 90.0f / 179.0f, 1e-4f);
    d.frame[kShutter] = 5;
    FixtureState strobing;
    strobing.shutter = ShutterMode::strobe;
    strobing.strobe_hz = 7.0f;
    s = d(strobing);
    EXPECT_EQ(s.shutter, ShutterMode::closed);
    EXPECT_EQ(s.strobe_hz, 0.0f);
    d.frame[kShutter] = 15;
    EXPECT_EQ(d(strobing).shutter, ShutterMode::open);
    d.frame[kShutter] = 255;
    EXPECT_EQ(d(strobing).shutter, ShutterMode::open);
}

TEST(DmxDecode, OpticsAndPrism) {
    Decoder d;
    d.frame[kZoom] = 255;
    d.frame[kFocus] = 51;
    d.frame[kIris] = 255;
    d.frame[kFrost] = 255;
    d.frame[kPrism] = 200;
    d.frame[kPrismRot] = 127;
    FixtureState s = d();
    EXPECT_FLOAT_EQ(s.zoom_deg, 8.0f);
    EXPECT_NEAR(s.focus, 0.2f, 1e-6f);
    EXPECT_FLOAT_EQ(s.iris, 0.1f);
    EXPECT_FLOAT_EQ(s.frost, 1.0f);
    EXPECT_EQ(s.prism_slot, 1);
    EXPECT_FLOAT_EQ(s.prism_rotation_deg, 360.0f);
    EXPECT_EQ(s.prism_spin_rpm, 0.0f);
    d.frame[kZoom] = 0;
    d.frame[kPrismRot] = 128;
    s = d();
    EXPECT_FLOAT_EQ(s.zoom_deg, 36.0f);
    EXPECT_FLOAT_EQ(s.prism_spin_rpm, -30.0f);
    d.frame[kPrism] = 0;
    EXPECT_EQ(d().prism_slot, 0);
}

TEST(DmxDecode, OneValueRangeGivesFrom) {
    FixtureType t;
    DmxMode m;
    m.name = "One";
    m.footprint = 1;
    m.channels.push_back(channel(Attribute::Zoom, 0, {linear(7, 7, 12.5f, 40.0f)}));
    const std::uint8_t frame[] = {7};
    EXPECT_FLOAT_EQ(decode(t, m, frame).zoom_deg, 12.5f);
}

TEST(DmxDecode, ValueInNoRangeKeepsTheDefault) {
    Decoder d;
    FixtureState defaults;
    defaults.gobos[0].slot = 3;
    defaults.gobos[0].shake_hz = 2.0f;
    d.frame[kGobo1] = 110;  // between the shake and spin ranges
    const FixtureState s = d(defaults);
    EXPECT_EQ(s.gobos[0].slot, 3);
    EXPECT_EQ(s.gobos[0].shake_hz, 2.0f);
    d.frame[kGobo1] = 10;  // in range again: it does change
    EXPECT_EQ(d(defaults).gobos[0].slot, 1);

    FixtureType t;
    DmxMode m;
    m.name = "Gap";
    m.footprint = 1;
    m.channels.push_back(channel(Attribute::Dimmer, 0, {linear(0, 99, 0, 1)}));
    FixtureState lit;
    lit.dimmer = 0.75f;
    const std::uint8_t over[] = {200};
    EXPECT_EQ(decode(t, m, over, lit).dimmer, 0.75f);
}

TEST(DmxDecode, ModeLackingAttributesKeepsDefaults) {
    const FixtureType type = make_spot();
    const DmxMode* basic = type.find_mode("Basic");
    ASSERT_NE(basic, nullptr);
    FixtureState defaults;
    defaults.zoom_deg = 17.0f;
    defaults.color = {0.2f, 0.4f, 0.6f};
    defaults.color_slot = 2;
    defaults.gobos[0] = {3, 30.0f, 5.0f, 1.0f};
    defaults.gobos[1].slot = 1;
    defaults.prism_slot = 1;
    defaults.prism_spin_rpm = 4.0f;
    defaults.focus = 0.9f;
    defaults.iris = 0.3f;
    defaults.frost = 0.4f;
    defaults.shutter = ShutterMode::strobe;
    defaults.strobe_hz = 9.0f;
    const std::uint8_t frame[] = {0xFF, 0x00, 0xFF};
    const FixtureState s = decode(type, *basic, frame, defaults);
    EXPECT_FLOAT_EQ(s.pan_deg, 270.0f);
    EXPECT_FLOAT_EQ(s.tilt_deg, -135.0f);
    EXPECT_FLOAT_EQ(s.dimmer, 1.0f);
    EXPECT_EQ(s.zoom_deg, 17.0f);
    EXPECT_EQ(s.color, defaults.color);
    EXPECT_EQ(s.color_slot, 2);
    EXPECT_EQ(s.gobos[0].slot, 3);
    EXPECT_EQ(s.gobos[0].rotation_deg, 30.0f);
    EXPECT_EQ(s.gobos[0].spin_rpm, 5.0f);
    EXPECT_EQ(s.gobos[0].shake_hz, 1.0f);
    EXPECT_EQ(s.gobos[1].slot, 1);
    EXPECT_EQ(s.prism_slot, 1);
    EXPECT_EQ(s.prism_spin_rpm, 4.0f);
    EXPECT_EQ(s.focus, 0.9f);
    EXPECT_EQ(s.iris, 0.3f);
    EXPECT_EQ(s.frost, 0.4f);
    EXPECT_EQ(s.shutter, ShutterMode::strobe);
    EXPECT_EQ(s.strobe_hz, 9.0f);
}

TEST(DmxDecode, RestFrameDecodesToRest) {
    Decoder d;
    const FixtureState s = d();
    EXPECT_NEAR(s.pan_deg, 0.0f, kPanStep);
    EXPECT_NEAR(s.tilt_deg, 135.0f / 255.0f, 1e-4f);  // 128 of 0..255: half a step past centre
    EXPECT_EQ(s.dimmer, 0.0f);
    EXPECT_EQ(s.shutter, ShutterMode::open);
    EXPECT_EQ(s.gobos[0].slot, 0);
    EXPECT_NEAR(s.gobos[0].rotation_deg, -180.0f + 360.0f * 64.0f / 127.0f, 1e-4f);
    EXPECT_EQ(s.color, glm::vec3(1.0f));
    EXPECT_FLOAT_EQ(s.zoom_deg, 36.0f);
    EXPECT_NEAR(s.focus, 128.0f / 255.0f, 1e-6f);
}

// Encoding: physical values -> the slots decode() turns back into them.

struct Encoder {
    FixtureType type = make_spot();
    std::uint8_t frame[kFootprint];
    Encoder() { std::copy(std::begin(kRest), std::end(kRest), frame); }
    void operator()(const FixtureState& s, ParamSet params = kAllParams) {
        encode(type, type.modes[0], s, params, frame);
    }
    FixtureState decoded(const FixtureState& defaults = {}) const {
        return decode(type, type.modes[0], frame, defaults);
    }
};

TEST(DmxEncode, SixteenBitPanBytes) {
    Encoder e;
    FixtureState s;
    s.pan_deg = 0.0f;  // 32767.5 of 0..65535: the nearer step is 32768
    e(s);
    EXPECT_EQ(e.frame[kPan], 0x80);
    EXPECT_EQ(e.frame[kPanFine], 0x00);
    s.pan_deg = 270.0f;
    e(s);
    EXPECT_EQ(e.frame[kPan], 0xFF);
    EXPECT_EQ(e.frame[kPanFine], 0xFF);
    s.pan_deg = -135.0f;  // a quarter: 16383.75 -> 16384
    e(s);
    EXPECT_EQ(e.frame[kPan], 0x40);
    EXPECT_EQ(e.frame[kPanFine], 0x00);
    s.pan_deg = -270.0f + 32769.0f * kPanStep;
    e(s);
    EXPECT_EQ(e.frame[kPan], 0x80);
    EXPECT_EQ(e.frame[kPanFine], 0x01);
}

TEST(DmxEncode, OutOfRangeTakesTheNearestEnd) {
    Encoder e;
    FixtureState s;
    s.tilt_deg = 200.0f;
    e(s);
    EXPECT_EQ(e.frame[kTilt], 255);
    s.tilt_deg = -200.0f;
    e(s);
    EXPECT_EQ(e.frame[kTilt], 0);
    s.zoom_deg = 50.0f;  // wider than 36: the wide end, which is 0 on this narrowing channel
    e(s);
    EXPECT_EQ(e.frame[kZoom], 0);
    s.zoom_deg = 8.0f;
    e(s);
    EXPECT_EQ(e.frame[kZoom], 255);
}

TEST(DmxEncode, DimmerCurvesInverted) {
    Encoder e;
    FixtureState s;
    s.dimmer = 0.25f;  // square: sqrt = 0.5, 127.5 -> 128
    e(s);
    EXPECT_EQ(e.frame[kDimmer], 128);
    e.type.dimmer_curve = DimmerCurve::linear;  // 63.75 -> 64
    e(s);
    EXPECT_EQ(e.frame[kDimmer], 64);
    e.type.dimmer_curve = DimmerCurve::s_curve;
    const float y = 64.0f / 255.0f;
    s.dimmer = y * y * (3 - 2 * y);
    e(s);
    EXPECT_EQ(e.frame[kDimmer], 64);
    s.dimmer = 1.0f;
    e(s);
    EXPECT_EQ(e.frame[kDimmer], 255);
    s.dimmer = 0.0f;
    e(s);
    EXPECT_EQ(e.frame[kDimmer], 0);
}

TEST(DmxEncode, WheelSlotsShakeAndSpin) {
    Encoder e;
    FixtureState s;
    s.gobos[0].slot = 2;  // 20..29: the middle
    e(s);
    EXPECT_EQ(e.frame[kGobo1], 24);
    s.gobos[0].slot = 0;  // 0..9 holds the channel's default, 0
    e(s);
    EXPECT_EQ(e.frame[kGobo1], 0);
    s.gobos[0] = {1, 0.0f, 0.0f, 0.5f};  // slot 1 shaking at 0.5 Hz: the start of 40..69
    e(s);
    EXPECT_EQ(e.frame[kGobo1], 40);
    s.gobos[0] = {2, 0.0f, 0.0f, 5.0f};
    e(s);
    EXPECT_EQ(e.frame[kGobo1], 99);
    // The rotate channel can spin, so it carries the spin and the wheel keeps the slot.
    s.gobos[0] = {1, 0.0f, -30.0f, 0.0f};
    e(s);
    EXPECT_EQ(e.frame[kGobo1], 14);
    EXPECT_EQ(e.frame[kGobo1Rot], 160);  // 128 + 31.5 of 0..-60 over 128..191
    s.gobos[0] = {1, 0.0f, 0.0f, 0.0f};  // indexed at 0: 63.5 of -180..180 over 0..127
    e(s);
    EXPECT_EQ(e.frame[kGobo1Rot], 64);
    s.gobos[0].rotation_deg = 500.0f;  // an angle: 140, 112.9 -> 113
    e(s);
    EXPECT_EQ(e.frame[kGobo1Rot], 113);
    s.gobos[1].slot = 4;
    s.gobos[1].spin_rpm = 20.0f;
    e(s);
    EXPECT_EQ(e.frame[kGobo2], 191);
    EXPECT_EQ(e.frame[kGobo2Rot], 255);
    s.color_slot = 2;
    s.prism_slot = 1;
    s.prism_rotation_deg = 180.0f;
    e(s);
    EXPECT_EQ(e.frame[kColor1], 39);
    EXPECT_EQ(e.frame[kPrism], 191);
    EXPECT_EQ(e.frame[kPrismRot], 64);  // 63.5 -> 64
}

TEST(DmxEncode, AWheelWithoutASpinningRotateChannelCarriesTheSpin) {
    Encoder e;
    // Without a rotate channel, the wheel's spin ranges are all there is to spin the gobo.
    auto& channels = e.type.modes[0].channels;
    channels.erase(std::find_if(channels.begin(), channels.end(),
                                [](const DmxChannel& c) { return c.attribute == Attribute::Gobo1PosRotate; }));
    FixtureState s;
    s.gobos[0] = {3, 0.0f, -55.0f, 0.0f};
    e(s);
    EXPECT_EQ(e.frame[kGobo1], 224);  // 192 + 31.5 of -10..-100 over 192..255
    EXPECT_NEAR(e.decoded().gobos[0].spin_rpm, -55.0f, 90.0f / 63.0f);
    e(s, param_bit(Param::Gobo1));  // the slot alone: no spin
    EXPECT_EQ(e.frame[kGobo1], 34);
    s.gobos[0].spin_rpm = 0.0f;
    e.frame[kGobo1] = 200;
    e(s, param_bit(Param::Gobo1Pos));  // the spin alone, stopped: the wheel goes back to a slot
    EXPECT_EQ(e.frame[kGobo1], 34);
    e.frame[kGobo1] = 20;
    e(s, param_bit(Param::Gobo1Pos));  // not spinning: the slot is not the spin's to change
    EXPECT_EQ(e.frame[kGobo1], 20);
}

TEST(DmxEncode, ShutterOpenClosedStrobe) {
    Encoder e;
    FixtureState s;
    s.shutter = ShutterMode::open;  // the default 0 is closed: the middle of 10..19
    e(s);
    EXPECT_EQ(e.frame[kShutter], 14);
    s.shutter = ShutterMode::closed;
    e(s);
    EXPECT_EQ(e.frame[kShutter], 0);
    s.shutter = ShutterMode::strobe;
    s.strobe_hz = 1.0f;
    e(s);
    EXPECT_EQ(e.frame[kShutter], 20);
    s.strobe_hz = 25.0f;
    e(s);
    EXPECT_EQ(e.frame[kShutter], 199);
    s.strobe_hz = 40.0f;  // faster than the fixture can: its fastest
    e(s);
    EXPECT_EQ(e.frame[kShutter], 199);
}

TEST(DmxEncode, ColourAsWheelSlotTimesCmy) {
    Encoder e;
    FixtureState s;
    s.color_slot = 1;
    s.color = kRed * glm::vec3(0.5f, 1.0f, 1.0f);  // the red wheel with half cyan
    e(s);
    EXPECT_EQ(e.frame[kColor1], 23);
    EXPECT_EQ(e.frame[kCyan], 128);  // 127.5 -> 128
    EXPECT_EQ(e.frame[kMagenta], 0);
    EXPECT_EQ(e.frame[kYellow], 0);
    EXPECT_EQ(e.frame[kCto], 0);
    const glm::vec3 c = e.decoded().color;
    EXPECT_FLOAT_EQ(c.x, 1.0f - 128.0f / 255.0f);  // half a step off 0.5
    EXPECT_FLOAT_EQ(c.y, kRed.y);
    EXPECT_FLOAT_EQ(c.z, kRed.z);

    s.color_slot = 0;
    s.color = {0.0f, 0.5f, 1.0f};
    e(s);
    EXPECT_EQ(e.frame[kColor1], 0);
    EXPECT_EQ(e.frame[kCyan], 255);
    EXPECT_EQ(e.frame[kMagenta], 128);
    EXPECT_EQ(e.frame[kYellow], 0);
    s.color = {2.0f, -1.0f, 1.0f};  // clamped to what a filter can do
    e(s);
    EXPECT_EQ(e.frame[kCyan], 0);
    EXPECT_EQ(e.frame[kMagenta], 255);
}

TEST(DmxEncode, RgbEmittersTakeTheColour) {
    FixtureType t;
    t.rgb = true;
    DmxMode m;
    m.name = "RGB";
    m.footprint = 4;
    m.channels.push_back(channel(Attribute::ColorAdd_R, 0, {linear(0, 255, 0, 1)}));
    m.channels.push_back(channel(Attribute::ColorAdd_G, 1, {linear(0, 255, 0, 1)}));
    m.channels.push_back(channel(Attribute::ColorAdd_B, 2, {linear(0, 255, 0, 1)}));
    m.channels.push_back(channel(Attribute::CTO, 3, {linear(0, 255, 0, 1)}));
    FixtureState s;
    s.color = {1.0f, 0.5f, 0.0f};
    std::uint8_t frame[] = {9, 9, 9, 9};
    encode(t, m, s, kAllParams, frame);
    EXPECT_EQ(frame[0], 255);
    EXPECT_EQ(frame[1], 128);
    EXPECT_EQ(frame[2], 0);
    EXPECT_EQ(frame[3], 0);
}

// The white emitter takes what the primaries share; they make the rest, and decode() gives back
// the colour.
TEST(DmxEncode, WhiteEmitterTakesWhatThePrimariesShare) {
    FixtureType t;
    t.rgb = true;
    const DmxMode m = rgbw_mode();
    FixtureState s;
    s.color = {1.0f, 0.6f, 0.2f};
    std::uint8_t frame[] = {9, 9, 9, 9};
    encode(t, m, s, kAllParams, frame);
    EXPECT_EQ(frame[0], 204);  // 0.8
    EXPECT_EQ(frame[1], 102);  // 0.4
    EXPECT_EQ(frame[2], 0);
    EXPECT_EQ(frame[3], 51);  // 0.2
    const glm::vec3 back = decode(t, m, frame).color;
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(back[i], s.color[i], 1.0f / 255.0f) << i;
    s.color = glm::vec3(1.0f);  // white from the white emitter alone
    encode(t, m, s, kAllParams, frame);
    EXPECT_EQ(std::vector<std::uint8_t>(std::begin(frame), std::end(frame)), (std::vector<std::uint8_t>{0, 0, 0, 255}));
}

TEST(DmxEncode, OtherParamsKeepTheirSlots) {
    Encoder e;
    std::fill(std::begin(e.frame), std::end(e.frame), std::uint8_t(0xAA));
    FixtureState s;
    s.pan_deg = 270.0f;
    s.dimmer = 1.0f;
    s.color_slot = 2;
    e(s, param_bit(Param::Pan) | param_bit(Param::Dimmer));
    for (int i = 0; i < kFootprint; ++i) {
        if (i == kPan || i == kPanFine || i == kDimmer) EXPECT_EQ(e.frame[i], 0xFF) << i;
        else EXPECT_EQ(e.frame[i], 0xAA) << i;
    }
    e(s, ParamSet{});
    EXPECT_EQ(e.frame[kColor1], 0xAA);
    e(s, param_bit(Param::Color));  // every colour channel, CMY and CTO included
    EXPECT_EQ(e.frame[kColor1], 39);
    EXPECT_EQ(e.frame[kCyan], 0);
    EXPECT_EQ(e.frame[kCto], 0);
    EXPECT_EQ(e.frame[kGobo1], 0xAA);
}

TEST(DmxEncode, DecodeGivesBackWhatWasEncoded) {
    Encoder e;
    FixtureState s;
    s.pan_deg = 33.3f;
    s.tilt_deg = -71.0f;
    s.zoom_deg = 20.0f;
    s.dimmer = 0.6f;
    s.color_slot = 2;
    s.color = kBlue * glm::vec3(0.7f, 1.0f, 0.4f);
    s.gobos[0] = {2, 0.0f, 0.0f, 3.0f};  // shaking
    s.gobos[0].rotation_deg = 100.0f;
    s.gobos[1] = {4, 200.0f, 0.0f, 0.0f};
    s.prism_slot = 1;
    s.prism_spin_rpm = 12.0f;
    s.focus = 0.3f;
    s.iris = 0.5f;
    s.frost = 0.8f;
    s.shutter = ShutterMode::strobe;
    s.strobe_hz = 9.0f;
    e(s);
    const FixtureState d = e.decoded();
    EXPECT_NEAR(d.pan_deg, s.pan_deg, kPanStep);
    EXPECT_NEAR(d.tilt_deg, s.tilt_deg, 270.0f / 255.0f / 2.0f);
    EXPECT_NEAR(d.zoom_deg, s.zoom_deg, 28.0f / 255.0f / 2.0f);
    EXPECT_NEAR(d.dimmer, s.dimmer, 2.0f / 255.0f);
    EXPECT_EQ(d.color_slot, 2);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(d.color[i], s.color[i], 1.0f / 510.0f) << i;
    EXPECT_EQ(d.gobos[0].slot, 2);
    EXPECT_NEAR(d.gobos[0].shake_hz, 3.0f, 4.5f / 29.0f / 2.0f);
    EXPECT_NEAR(d.gobos[0].rotation_deg, 100.0f, 360.0f / 127.0f / 2.0f);
    EXPECT_EQ(d.gobos[0].spin_rpm, 0.0f);
    EXPECT_EQ(d.gobos[1].slot, 4);
    EXPECT_NEAR(d.gobos[1].rotation_deg, 200.0f, 360.0f / 127.0f / 2.0f);
    EXPECT_EQ(d.prism_slot, 1);
    EXPECT_NEAR(d.prism_spin_rpm, 12.0f, 60.0f / 127.0f / 2.0f);
    EXPECT_NEAR(d.focus, 0.3f, 0.5f / 255.0f);
    EXPECT_NEAR(d.iris, 0.5f, 0.9f / 255.0f / 2.0f);
    EXPECT_NEAR(d.frost, 0.8f, 0.5f / 255.0f);
    EXPECT_EQ(d.shutter, ShutterMode::strobe);
    EXPECT_NEAR(d.strobe_hz, 9.0f, 24.0f / 179.0f / 2.0f);
}

// A hazer's chart as the JEM Compact Hazer Pro class gives it: output and fan each idle below 20,
// 5 % at 20 up to 100 % at 210 and above; the third slot unmodelled.
FixtureType make_hazer() {
    FixtureType t;
    t.manufacturer = "Test";
    t.name = "Hazer";
    t.luminous_flux_lm = 0.0f;
    t.haze_percent = 40.0f;
    DmxMode m;
    m.name = "3-channel";
    m.footprint = 3;
    const std::vector<DmxRange> levels{linear(0, 19, 0, 0), linear(20, 210, 0.05f, 1), linear(211, 255, 1, 1)};
    m.channels.push_back(channel(Attribute::Haze1, 0, levels));
    m.channels.push_back(channel(Attribute::Fan1, 1, levels));
    t.modes.push_back(m);
    return t;
}

TEST(DmxDecode, HazerOutputAndFan) {
    const FixtureType t = make_hazer();
    const DmxMode& m = t.modes[0];
    const auto decoded = [&](std::uint8_t haze, std::uint8_t fan) {
        const std::uint8_t slots[3] = {haze, fan, 77};
        return decode(t, m, slots);
    };
    EXPECT_EQ(decoded(0, 0).haze_output, 0.0f);
    EXPECT_EQ(decoded(19, 19).fan, 0.0f);  // idle
    EXPECT_FLOAT_EQ(decoded(20, 0).haze_output, 0.05f);
    EXPECT_FLOAT_EQ(decoded(130, 0).haze_output, 0.6f);  // 0.05 + 110 / 190 x 0.95
    EXPECT_FLOAT_EQ(decoded(0, 115).fan, 0.525f);        // 0.05 + 95 / 190 x 0.95
    EXPECT_EQ(decoded(210, 255).haze_output, 1.0f);
    EXPECT_EQ(decoded(255, 255).fan, 1.0f);
    const FixtureState s = decoded(130, 115);
    EXPECT_FLOAT_EQ(s.haze_output, 0.6f);
    EXPECT_FLOAT_EQ(s.fan, 0.525f);
    EXPECT_EQ(s.dimmer, FixtureState{}.dimmer) << "a hazer's channels drive nothing else";
    EXPECT_EQ(s.color, FixtureState{}.color);
    EXPECT_EQ(mode_params(m), param_bit(Param::Haze1) | param_bit(Param::Fan1));
}

TEST(DmxEncode, HazerOutputAndFanToTheirBytes) {
    const FixtureType t = make_hazer();
    const DmxMode& m = t.modes[0];
    FixtureState s;
    s.haze_output = 0.6f;
    s.fan = 1.0f;
    std::vector<std::uint8_t> slots{9, 9, 9};
    encode(t, m, s, param_bit(Param::Haze1), slots);
    EXPECT_EQ(slots, (std::vector<std::uint8_t>{130, 9, 9}));  // the fan is not asked for
    encode(t, m, s, mode_params(m), slots);
    EXPECT_EQ(slots, (std::vector<std::uint8_t>{130, 210, 9}));
    s.haze_output = 0.0f;
    s.fan = 0.05f;
    encode(t, m, s, mode_params(m), slots);
    EXPECT_EQ(slots, (std::vector<std::uint8_t>{0, 20, 9}));
}

TEST(FixtureType, AttributeNamesAreGdtfAndRoundTrip) {
    EXPECT_EQ(attribute_name(Attribute::Pan), "Pan");
    EXPECT_EQ(attribute_name(Attribute::Focus1), "Focus1");
    EXPECT_EQ(attribute_name(Attribute::Prism1PosRotate), "Prism1PosRotate");
    EXPECT_EQ(attribute_name(Attribute::Gobo2PosRotate), "Gobo2PosRotate");
    EXPECT_EQ(attribute_name(Attribute::ColorAdd_R), "ColorAdd_R");
    EXPECT_EQ(attribute_name(Attribute::ColorAdd_W), "ColorAdd_W");
    EXPECT_EQ(attribute_name(Attribute::ColorSub_Y), "ColorSub_Y");
    EXPECT_EQ(attribute_name(Attribute::CTO), "CTO");
    EXPECT_EQ(attribute_name(Attribute::Shutter1), "Shutter1");
    EXPECT_EQ(attribute_name(Attribute::Haze1), "Haze1");  // GDTF's Haze(n) and Fan(n)
    EXPECT_EQ(attribute_name(Attribute::Fan1), "Fan1");
    int count = 0;
    for (int i = 0; i <= int(Attribute::Fan1); ++i, ++count) {
        const auto a = static_cast<Attribute>(i);
        EXPECT_EQ(parse_attribute(attribute_name(a)), a) << attribute_name(a);
    }
    EXPECT_EQ(count, 25);
    EXPECT_EQ(parse_attribute("Frost1"), Attribute::Frost1);
    EXPECT_EQ(parse_attribute("pan"), std::nullopt);  // GDTF names are case-sensitive
    EXPECT_EQ(parse_attribute("Gobo3"), std::nullopt);
    EXPECT_EQ(parse_attribute(""), std::nullopt);
}

TEST(FixtureType, FindMode) {
    const FixtureType t = make_spot();
    ASSERT_NE(t.find_mode("Extended"), nullptr);
    EXPECT_EQ(t.find_mode("Extended"), &t.modes[0]);
    EXPECT_EQ(t.find_mode("Basic"), &t.modes[1]);
    EXPECT_EQ(t.find_mode("basic"), nullptr);
    EXPECT_EQ(t.find_mode(""), nullptr);
}

}  // namespace
}  // namespace previs
