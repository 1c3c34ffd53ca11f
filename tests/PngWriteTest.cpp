// PNG files written through libpng itself (png_writer.hpp), read back with OpenImageIO, an
// independent decoder.
#include <gtest/gtest.h>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "png_writer.hpp"
#include "previs/io/image_file.hpp"

namespace {

struct Decoded {
    int width = 0, height = 0, channels = 0;
    std::vector<std::uint8_t> samples;
};

Decoded decode(std::vector<unsigned char> bytes) {
    OIIO::Filesystem::IOMemReader reader(bytes.data(), bytes.size());
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);  // the samples as stored, not multiplied by alpha
    OIIO::Filesystem::IOProxy* proxy = &reader;
    config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
    auto in = OIIO::ImageInput::open("memory.png", &config, proxy);
    if (!in) {
        ADD_FAILURE() << OIIO::geterror();
        return {};
    }
    const OIIO::ImageSpec& spec = in->spec();
    Decoded d{spec.width, spec.height, spec.nchannels, {}};
    d.samples.resize(std::size_t(d.width) * d.height * d.channels);
    EXPECT_TRUE(in->read_image(0, 0, 0, d.channels, OIIO::TypeDesc::UINT8, d.samples.data())) << in->geterror();
    return d;
}

TEST(PngWrite, EveryChannelCountKeepsItsSamples) {
    for (int channels = 1; channels <= 4; ++channels) {
        std::vector<std::uint8_t> samples(std::size_t(3) * 2 * channels);
        for (std::size_t i = 0; i < samples.size(); ++i) samples[i] = std::uint8_t((i * 53 + 7) % 256);
        const auto bytes = previs::io::encode_png(3, 2, channels, samples.data(), previs::io::kPngSettings);
        ASSERT_TRUE(bytes) << bytes.error().message;
        const Decoded back = decode(*bytes);
        EXPECT_EQ(back.width, 3);
        EXPECT_EQ(back.height, 2);
        EXPECT_EQ(back.channels, channels);
        EXPECT_EQ(back.samples, samples) << channels << " channels";
    }
}

TEST(PngWrite, FloatValuesAreRoundedAndClampedToBytes) {
    previs::Image image(6, 1, 1);
    image.pixels = {-0.5f, std::nanf(""), 0.49f / 255.0f, 0.5f / 255.0f, 0.5f, 2.0f};
    const auto bytes = previs::io::encode_image("grey.png", image);
    ASSERT_TRUE(bytes) << bytes.error().message;
    EXPECT_EQ(decode(*bytes).samples, (std::vector<std::uint8_t>{0, 0, 0, 1, 128, 255}));
}

TEST(PngWrite, FiveChannelsAreRefused) {
    const std::vector<std::uint8_t> samples(5, 0);
    const auto bytes = previs::io::encode_png(1, 1, 5, samples.data(), previs::io::kPngSettings);
    ASSERT_FALSE(bytes);
    EXPECT_EQ(bytes.error().message, "a PNG holds 1 to 4 channels, not 5");
}

}  // namespace
