// resample: each output pixel is the mean of the area it covers, against hand-computed values.
#include <gtest/gtest.h>

#include <numeric>

#include "previs/core/image.hpp"
#include "previs/core/mip_chain.hpp"

namespace previs {
namespace {

Image row(std::initializer_list<float> values) {
    Image image(int(values.size()), 1, 1);
    image.pixels = values;
    return image;
}

// An image whose every pixel differs: 0.01 * (x + 7 y), in `channels` equal channels.
Image ramp(int width, int height, int channels = 1) {
    Image image(width, height, channels);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < channels; ++c) image.at(x, y, c) = 0.01f * float(x + 7 * y);
    return image;
}

float mean(const Image& image) {
    return std::accumulate(image.pixels.begin(), image.pixels.end(), 0.0f) / float(image.pixels.size());
}

TEST(Resample, TheSameSizeIsACopy) {
    const Image image = ramp(5, 3, 3);
    const Image same = resample(image, 5, 3);
    EXPECT_EQ(same.width, 5);
    EXPECT_EQ(same.channels, 3);
    EXPECT_EQ(same.pixels, image.pixels);
}

TEST(Resample, ShrinkingByTwoAveragesEachBlock) {
    const Image image = ramp(4, 4);
    const Image half = resample(image, 2, 2);
    ASSERT_EQ(half.width, 2);
    ASSERT_EQ(half.height, 2);
    // The block at (bx, by) holds x + 7y for x in 2bx..2bx+1, y in 2by..2by+1: mean 2bx + 0.5 + 7 (2by + 0.5).
    for (int by = 0; by < 2; ++by)
        for (int bx = 0; bx < 2; ++bx)
            EXPECT_NEAR(half.at(bx, by, 0), 0.01f * (2 * bx + 0.5f + 7 * (2 * by + 0.5f)), 1e-6f) << bx << "," << by;
}

TEST(Resample, GrowingByAWholeNumberRepeatsEachPixel) {
    const Image grown = resample(row({0.25f, 1.0f}), 6, 1);
    EXPECT_EQ(grown.pixels, (std::vector<float>{0.25f, 0.25f, 0.25f, 1.0f, 1.0f, 1.0f}));
}

TEST(Resample, AFractionalRatioWeighsByOverlap) {
    // Three pixels into two: each output covers one and a half inputs.
    const Image two = resample(row({0.3f, 0.6f, 0.9f}), 2, 1);
    EXPECT_NEAR(two.pixels[0], (0.3f + 0.5f * 0.6f) / 1.5f, 1e-6f);
    EXPECT_NEAR(two.pixels[1], (0.5f * 0.6f + 0.9f) / 1.5f, 1e-6f);
    // Two into three: the middle output straddles both inputs equally.
    const Image three = resample(row({0.2f, 0.8f}), 3, 1);
    EXPECT_NEAR(three.pixels[0], 0.2f, 1e-6f);
    EXPECT_NEAR(three.pixels[1], 0.5f, 1e-6f);
    EXPECT_NEAR(three.pixels[2], 0.8f, 1e-6f);
}

TEST(Resample, KeepsTheMean) {
    const Image image = ramp(37, 23, 3);
    EXPECT_NEAR(mean(resample(image, 10, 7)), mean(image), 1e-5f);
    EXPECT_NEAR(mean(resample(image, 64, 50)), mean(image), 1e-5f);
}

TEST(Resample, AThinStripIntoASquareLayer) {
    // 1 x 20000, white above black, into 256 x 1024: 20000 / 1024 = 19.53 rows each, the edge at
    // row 10000 falls exactly between output rows 511 and 512.
    Image strip(1, 20000, 1);
    for (int y = 0; y < 10000; ++y) strip.at(0, y, 0) = 1.0f;
    const Image layer = resample(strip, 256, 1024);
    ASSERT_EQ(layer.width, 256);
    ASSERT_EQ(layer.height, 1024);
    for (int x : {0, 128, 255}) {
        EXPECT_NEAR(layer.at(x, 0, 0), 1.0f, 1e-5f);
        EXPECT_NEAR(layer.at(x, 511, 0), 1.0f, 1e-5f);
        EXPECT_NEAR(layer.at(x, 512, 0), 0.0f, 1e-5f);
        EXPECT_NEAR(layer.at(x, 1023, 0), 0.0f, 1e-5f);
    }
}

}  // namespace
}  // namespace previs

// IEC 61966-2-1's curve: linear below 0.0031308, the 2.4 power above, clamped to [0, 1].
TEST(SrgbByte, EncodesLinearValuesAsTheStandardCurve) {
    EXPECT_EQ(previs::srgb_byte(0.0f), 0);
    EXPECT_EQ(previs::srgb_byte(1.0f), 255);
    EXPECT_EQ(previs::srgb_byte(0.5f), 188);   // 0.7354 of 255
    EXPECT_EQ(previs::srgb_byte(0.18f), 118);  // mid grey: 0.4614
    EXPECT_EQ(previs::srgb_byte(0.002f), 7);   // the linear part: 12.92 x 0.002 = 0.0258
    EXPECT_EQ(previs::srgb_byte(-1.0f), 0);
    EXPECT_EQ(previs::srgb_byte(3.0f), 255);
}

// GL's chain: down to 1 x 1, each level half the one above (an odd side rounds down), the mean of
// the texels it covers.
TEST(MipChain, HalvesEachSideDownToOnePixel) {
    EXPECT_EQ(previs::mip_levels(512, 512), 10);
    EXPECT_EQ(previs::mip_levels(1, 20), 5);
    EXPECT_EQ(previs::mip_levels(1, 1), 1);
    previs::Image level(4, 2, 1);
    for (int x = 0; x < 4; ++x) level.at(x, 0, 0) = level.at(x, 1, 0) = float(x);
    const previs::Image next = previs::next_mip_level(level);
    ASSERT_EQ(next.width, 2);
    ASSERT_EQ(next.height, 1);
    EXPECT_FLOAT_EQ(next.at(0, 0, 0), 0.5f);
    EXPECT_FLOAT_EQ(next.at(1, 0, 0), 2.5f);
    const previs::Image last = previs::next_mip_level(next);
    EXPECT_EQ(last.width, 1);
    EXPECT_EQ(last.height, 1);
    EXPECT_FLOAT_EQ(last.at(0, 0, 0), 1.5f);
}
