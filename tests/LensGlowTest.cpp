// A lens's luminance as a camera sees it: the beam's intensity towards the eye over the disc's
// seen area, worked out by hand here.
#include <gtest/gtest.h>

#include <cmath>

#include "previs/core/lens_glow.hpp"
#include "previs/core/units.hpp"

namespace previs {
namespace {

// Hung at 6 m, pan = tilt = 0: the beam points straight down.
Spot hung_spot() {
    Spot s;
    s.position = {0.0f, 0.0f, 6.0f};
    s.candela = 20000.0f;
    s.intensity = 0.5f;
    s.color = {1.0f, 0.5f, 0.25f};
    s.beam_angle_deg = 20.0f;
    s.field_angle_deg = 30.0f;
    return s;
}

TEST(LensGlowTest, OnTheAxisTheLensIsItsIntensityOverItsArea) {
    // 10,000 cd out of a disc of 5 cm radius (78.54 cm^2): 1.2732 Mcd/m^2, times the filter.
    const glm::vec3 l = lens_luminance(hung_spot(), 0.05f, {0.0f, 0.0f, 1.0f});
    EXPECT_NEAR(l.x, 1.27324e6f, 20.0f);
    EXPECT_NEAR(l.y, 0.63662e6f, 10.0f);
    EXPECT_NEAR(l.z, 0.31831e6f, 5.0f);
}

TEST(LensGlowTest, AtHalfTheBeamAngleItIsHalfAsBrightOverTheForeshortenedDisc) {
    // 10 degrees off the axis the beam gives half its peak: 5,000 cd over 78.54 cm^2 x cos 10.
    const float off = std::tan(radians(10.0f)) * 5.0f;
    const glm::vec3 l = lens_luminance(hung_spot(), 0.05f, {off, 0.0f, 1.0f});
    EXPECT_NEAR(l.x, 5000.0 / (3.14159265 * 0.0025 * std::cos(radians(10.0f))), 30.0);
}

TEST(LensGlowTest, FromBehindOrBeyondTheFieldTheLensIsDark) {
    EXPECT_EQ(lens_luminance(hung_spot(), 0.05f, {0.0f, 0.0f, 9.0f}), glm::vec3(0.0f));  // above it
    EXPECT_EQ(lens_luminance(hung_spot(), 0.05f, {5.0f, 0.0f, 5.9f}), glm::vec3(0.0f));  // beside it
    Spot dark = hung_spot();
    dark.intensity = 0.0f;
    EXPECT_EQ(lens_luminance(dark, 0.05f, {0.0f, 0.0f, 1.0f}), glm::vec3(0.0f));
}

}  // namespace
}  // namespace previs
