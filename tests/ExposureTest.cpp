// The exposure math: EV100 to a display scale, the light meter's reading, the log average an
// automatic exposure meters and its smoothing over time.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "previs/core/exposure.hpp"

namespace previs {
namespace {

TEST(Exposure, OneStopMoreIsHalfTheLight) {
    EXPECT_FLOAT_EQ(exposure_from_ev100(0.0f), 1.0f / 1.2f);
    EXPECT_FLOAT_EQ(exposure_from_ev100(6.0f), 1.0f / 76.8f);
    for (float ev : {-10.0f, -1.5f, 0.0f, 6.0f, 13.25f, 29.0f})
        EXPECT_EQ(exposure_from_ev100(ev + 1.0f), exposure_from_ev100(ev) / 2.0f) << ev;  // exactly
}

TEST(Exposure, LuminanceWeighsRec709) {
    EXPECT_FLOAT_EQ(luminance({1, 1, 1}), 1.0f);
    EXPECT_FLOAT_EQ(luminance({1, 0, 0}), 0.2126f);
    EXPECT_FLOAT_EQ(luminance({0, 2, 0}), 1.4304f);
    EXPECT_FLOAT_EQ(luminance({0, 0, 10}), 0.722f);
}

// L * 100 / 12.5 = 2^EV: 8 cd/m^2 is EV100 6, and what the meter reads renders as the same
// middle grey (12.5 / 100 / 1.2 before the tone curve) whatever the luminance.
TEST(Exposure, TheMeterRendersWhatItReadsAsMiddleGrey) {
    EXPECT_EQ(ev100_from_luminance(8.0f), 6.0f);
    EXPECT_EQ(ev100_from_luminance(0.125f), 0.0f);
    EXPECT_EQ(ev100_from_luminance(1024.0f), 13.0f);
    for (float l : {0.01f, 0.5f, 8.0f, 300.0f, 25000.0f})
        EXPECT_FLOAT_EQ(l * exposure_from_ev100(ev100_from_luminance(l)), 0.125f / 1.2f) << l;
    // Held in the show's range: black reads the floor, below EV100 -10.
    EXPECT_EQ(ev100_from_luminance(0.0f), kMinEv100);
    EXPECT_EQ(ev100_from_luminance(-1.0f), kMinEv100);
    EXPECT_EQ(ev100_from_luminance(1e12f), kMaxEv100);
    EXPECT_EQ(ev100_from_luminance(0.001f), std::log2(0.001f * 8.0f));
}

TEST(Exposure, TheLogAverageIsTheGeometricMeanOfWhatIsLit) {
    const std::vector<float> lit{1.0f, 4.0f, 16.0f};
    EXPECT_EQ(log_average_luminance(lit), 4.0f);
    const std::vector<float> with_background{0.0f, 1.0f, 0.0f, 4.0f, 16.0f, 5e-5f};
    EXPECT_EQ(log_average_luminance(with_background), 4.0f);
    const std::vector<float> black{0.0f, 0.0f, 1e-5f};
    EXPECT_EQ(log_average_luminance(black), std::nullopt);
    EXPECT_EQ(log_average_luminance({}), std::nullopt);
    // One bright pixel moves a log average far less than a mean: 1000 pixels at 1, one at 1e6.
    std::vector<float> hotspot(1000, 1.0f);
    hotspot.push_back(1e6f);
    EXPECT_NEAR(*log_average_luminance(hotspot), std::exp2(std::log2(1e6) / 1001.0), 1e-6);
}

// Samples as the scene target holds them: RGB luminance, illuminance in w. With 10 lux of house
// light, the spot-lit ones (above 20 lux) are metered; without any, every lit one.
TEST(Exposure, TheAutomaticExposureMetersWhatTheSpotsLight) {
    const std::vector<glm::vec4> stage{{0, 0, 0, 0},  {0.5f, 0.5f, 0.5f, 10}, {0.4f, 0.4f, 0.4f, 12},
                                       {2, 2, 2, 20}, {64, 64, 64, 500},      {1, 1, 1, 20.5f}};
    EXPECT_FLOAT_EQ(*metered_luminance(stage, 10.0f), 8.0f);  // the geometric mean of 64 and 1
    const std::vector<glm::vec4> house_only{{0, 0, 0, 0}, {0.5f, 0.5f, 0.5f, 10}, {2, 2, 2, 12}};
    EXPECT_FLOAT_EQ(*metered_luminance(house_only, 10.0f), 1.0f);
    EXPECT_FLOAT_EQ(*metered_luminance(stage, 0.0f), std::exp2((-1.0f + std::log2(0.4f) + 1 + 6 + 0) / 5.0f));
    const std::vector<glm::vec4> blackout{{0, 0, 0, 0}, {0, 0, 0, 0}};
    EXPECT_EQ(metered_luminance(blackout, 10.0f), std::nullopt);
}

TEST(Exposure, AdaptingIsFrameRateIndependent) {
    EXPECT_EQ(adapt_ev100(4.0f, 8.0f, 0.0, 0.5), 4.0f);
    EXPECT_FLOAT_EQ(adapt_ev100(4.0f, 8.0f, 0.5, 0.5), 4.0f + 4.0f * float(1.0 - std::exp(-1.0)));
    EXPECT_EQ(adapt_ev100(4.0f, 8.0f, 1e6, 0.5), 8.0f);
    EXPECT_EQ(adapt_ev100(4.0f, 8.0f, -1.0, 0.5), 4.0f);  // a clock going back changes nothing
    float stepped = 4.0f;
    for (int i = 0; i < 60; ++i) stepped = adapt_ev100(stepped, -2.0f, 1.0 / 60.0, 0.5);
    EXPECT_NEAR(stepped, adapt_ev100(4.0f, -2.0f, 1.0, 0.5), 1e-5f);
}

// Started from the show's EV 4 over a stage metering 8 cd/m2 (EV100 6): half a second later it is
// 1 - 1/e of the way there; locked, or in a blackout, it holds; off, the show's exposure renders.
TEST(Exposure, TheAutomaticExposureFollowsLocksAndHolds) {
    const std::vector<glm::vec4> stage{{64, 64, 64, 500}, {1, 1, 1, 20.5f}};
    const std::vector<glm::vec4> blackout{{0, 0, 0, 0}};
    AutoExposure automatic;
    EXPECT_EQ(automatic.exposure(), std::nullopt);
    automatic.follow(stage, 10.0f, 0.5);
    EXPECT_EQ(automatic.ev100, 6.0f);  // off: nothing moves
    automatic.start(4.0f);
    automatic.follow(stage, 10.0f, 0.5);
    const float target = ev100_from_luminance(8.0f);
    EXPECT_FLOAT_EQ(*automatic.exposure(), adapt_ev100(4.0f, target, 0.5, AutoExposure::kAdaptTime_s));
    const float there = automatic.ev100;
    automatic.follow(blackout, 10.0f, 10.0);
    EXPECT_EQ(automatic.ev100, there);
    automatic.locked = true;
    automatic.follow(stage, 10.0f, 10.0);
    EXPECT_EQ(automatic.ev100, there);
    automatic.start(there);  // starting again unlocks
    automatic.follow(stage, 10.0f, 1e6);
    EXPECT_FLOAT_EQ(automatic.ev100, target);
}

}  // namespace
}  // namespace previs
