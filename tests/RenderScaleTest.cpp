// The window's render scale: lower while the picture moves, to hold the target frame time; full
// resolution once it has been still for the settle time. The clock is jumped, never waited on.
#include <gtest/gtest.h>

#include <cmath>

#include "previs/core/render_scale.hpp"

namespace previs {
namespace {

using namespace std::chrono_literals;
const RenderScale::Time t0{};
// Aiming at the target itself, for round figures; the default aims below it (AimsBelowTheTarget).
const RenderScale::Settings kAtTarget{.aim = 1.0};

// A full frame of 200 ms is four times the pixels 50 ms allow: half the side.
TEST(RenderScale, AMovingPictureDropsToTheScaleThatHoldsTheTarget) {
    RenderScale s(kAtTarget);
    EXPECT_FLOAT_EQ(s.scale(ViewQuality::adaptive, true, t0), 1.0f);
    s.drawn(1.0f, 200.0);
    EXPECT_FLOAT_EQ(s.scale(ViewQuality::adaptive, true, t0 + 200ms), 0.5f);
    // 40 ms at 0.5: a little more fits (0.5 * sqrt(50 / 40)).
    s.drawn(0.5f, 40.0);
    EXPECT_NEAR(s.scale(ViewQuality::adaptive, true, t0 + 240ms), 0.5590f, 1e-4f);
}

// A quick frame raises the scale by at most a quarter; a slow one lowers it at once; never below
// the floor nor above full.
TEST(RenderScale, TheScaleRisesSlowlyAndStaysInItsRange) {
    RenderScale s(kAtTarget);
    s.drawn(1.0f, 200.0);  // 0.5
    s.drawn(0.5f, 5.0);    // would fit 1.58: 0.5 * 1.25
    EXPECT_FLOAT_EQ(s.moving_scale(), 0.625f);
    s.drawn(0.625f, 10000.0);
    EXPECT_FLOAT_EQ(s.moving_scale(), 0.1f);
    for (int i = 0; i < 20; ++i) s.drawn(s.moving_scale(), 1.0);
    EXPECT_FLOAT_EQ(s.moving_scale(), 1.0f);
}

// Motion stops at 1 s: the moving scale holds through the settle time (a pause in a drag), then
// the still picture is drawn at full resolution.
TEST(RenderScale, FullResolutionOnceStillForTheSettleTime) {
    RenderScale s(kAtTarget);
    s.drawn(1.0f, 200.0);
    EXPECT_FLOAT_EQ(s.scale(ViewQuality::adaptive, true, t0 + 1s), 0.5f);
    EXPECT_FLOAT_EQ(s.scale(ViewQuality::adaptive, false, t0 + 1s + 150ms), 0.5f);
    EXPECT_FLOAT_EQ(s.scale(ViewQuality::adaptive, false, t0 + 1s + 200ms), 1.0f);
    EXPECT_FLOAT_EQ(s.scale(ViewQuality::adaptive, true, t0 + 2s), 0.5f);  // moving again
}

// By default the moving frames aim at 0.8 of the target, so that a loaded machine's scatter stays
// under it: a full frame of 200 ms gives sqrt(40 / 200) of the side.
TEST(RenderScale, AimsBelowTheTarget) {
    RenderScale s;
    s.drawn(1.0f, 200.0);
    EXPECT_NEAR(s.moving_scale(), 0.4472f, 1e-4f);
}

// Settled: never moved, or still for the settle time.
TEST(RenderScale, SettledOnceStillForTheSettleTime) {
    RenderScale s;
    EXPECT_TRUE(s.settled(t0));
    s.scale(ViewQuality::full, true, t0 + 1s);  // the motion counts whatever the quality
    EXPECT_FALSE(s.settled(t0 + 1s + 199ms));
    EXPECT_TRUE(s.settled(t0 + 1s + 200ms));
}

// The air: at full resolution half a side as every still; below, cut first, to a quarter a side,
// while it keeps a twentieth of the view's side.
TEST(RenderScale, TheAirDropsBeforeTheSurfaces) {
    EXPECT_EQ(air_scale_for(1.0f), 2);
    EXPECT_EQ(air_scale_for(0.99f), 4);
    EXPECT_EQ(air_scale_for(0.2f), 4);
    EXPECT_EQ(air_scale_for(0.19f), 3);
    EXPECT_EQ(air_scale_for(0.15f), 3);
    EXPECT_EQ(air_scale_for(0.14f), 2);
    EXPECT_EQ(air_scale_for(0.1f), 2);
}

// Moving heads' shadow maps: the render scale rounded up to a power of two, an eighth at least;
// whole at full resolution (and for anything not a scale below 1).
TEST(RenderScale, MovingShadowMapsFollowTheScaleDownToAQuarter) {
    EXPECT_EQ(shadow_share_for(1.0f), 1.0f);
    EXPECT_EQ(shadow_share_for(std::nanf("")), 1.0f);
    EXPECT_EQ(shadow_share_for(0.99f), 1.0f);
    EXPECT_EQ(shadow_share_for(0.51f), 1.0f);
    EXPECT_EQ(shadow_share_for(0.5f), 0.5f);
    EXPECT_EQ(shadow_share_for(0.31f), 0.5f);
    EXPECT_EQ(shadow_share_for(0.25f), 0.25f);
    EXPECT_EQ(shadow_share_for(0.2f), 0.25f);
    EXPECT_EQ(shadow_share_for(0.125f), 0.125f);
    EXPECT_EQ(shadow_share_for(0.1f), 0.125f);
    EXPECT_EQ(shadow_share_for(0.0f), 0.125f);
}

// A still picture from the start is drawn at full resolution.
TEST(RenderScale, NeverMovedIsFull) {
    RenderScale s(kAtTarget);
    s.drawn(1.0f, 400.0);
    EXPECT_FLOAT_EQ(s.scale(ViewQuality::adaptive, false, t0 + 5s), 1.0f);
}

// The Stage panel's choices: always full, or always the moving scale.
TEST(RenderScale, FullAndFastIgnoreTheMotion) {
    RenderScale s(kAtTarget);
    s.drawn(1.0f, 200.0);
    EXPECT_FLOAT_EQ(s.scale(ViewQuality::full, true, t0), 1.0f);
    EXPECT_FLOAT_EQ(s.scale(ViewQuality::fast, false, t0 + 10s), 0.5f);
    EXPECT_EQ(view_quality_name(ViewQuality::fast), "fast");
}

}  // namespace
}  // namespace previs
