// The window's still picture gathers anti-aliasing samples one a frame once settled, in adaptive
// and full quality, and pauses while the user is at work. The clock is jumped, never waited on.
#include <gtest/gtest.h>

#include "previs/core/still_samples.hpp"

namespace previs {
namespace {

using namespace std::chrono_literals;
const RenderScale::Time t0{};

TEST(StillSamples, AdaptiveAndFullAntiAliasTheStillPictureFastNever) {
    EXPECT_EQ(still_samples(ViewQuality::adaptive, true), 4);
    EXPECT_EQ(still_samples(ViewQuality::full, true), 4);
    EXPECT_EQ(still_samples(ViewQuality::fast, true), 1);
    EXPECT_EQ(still_samples(ViewQuality::adaptive, false), 1);  // moving, or not settled yet
    EXPECT_EQ(still_samples(ViewQuality::full, false), 1);
    EXPECT_EQ(still_samples(ViewQuality::full, true, {.samples = 8}), 8);
}

TEST(StillSamples, OneMoreUntilCompleteNotWhileTheUserIsAtWork) {
    EXPECT_TRUE(add_still_sample(1, 4, std::nullopt, t0));
    EXPECT_TRUE(add_still_sample(3, 4, std::nullopt, t0));
    EXPECT_FALSE(add_still_sample(4, 4, std::nullopt, t0));  // complete: nothing more is drawn
    EXPECT_FALSE(add_still_sample(1, 1, std::nullopt, t0));  // a plain picture wants no samples
    // A key at 1 s: the picture waits 0.3 s of rest.
    EXPECT_FALSE(add_still_sample(1, 4, t0 + 1s, t0 + 1s + 299ms));
    EXPECT_TRUE(add_still_sample(1, 4, t0 + 1s, t0 + 1s + 300ms));
}

}  // namespace
}  // namespace previs
