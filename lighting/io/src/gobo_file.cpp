#include "previs/io/gobo_file.hpp"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>

namespace previs::io {

namespace {

float srgb_to_linear(float c) {
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

}  // namespace

Result<Image> load_gobo_image(const std::filesystem::path& file) {
    if (!std::filesystem::is_regular_file(file))
        return fail(file.string() + ": gobo image not found");
    auto in = OIIO::ImageInput::open(file.string());
    if (!in) return fail(file.string() + ": cannot read gobo image: " + OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
        return fail(file.string() + ": gobo image is empty");
    std::vector<float> raw(std::size_t(spec.width) * spec.height * spec.nchannels);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, raw.data()))
        return fail(file.string() + ": cannot read gobo image: " + in->geterror());
    // Integer files (PNG, JPEG) hold display-encoded values unless they say otherwise.
    const std::string space = spec.get_string_attribute("oiio:ColorSpace");
    const bool decode = !spec.format.is_floating_point() && space != "Linear" && space != "linear";

    Image image(spec.width, spec.height, 3);
    const int colour_channels = std::min(spec.nchannels, 3);
    for (std::size_t p = 0; p < std::size_t(spec.width) * spec.height; ++p) {
        for (int c = 0; c < 3; ++c) {
            float v = raw[p * spec.nchannels + std::size_t(colour_channels == 3 ? c : 0)];
            v = std::clamp(v, 0.0f, 1.0f);
            image.pixels[p * 3 + c] = decode ? srgb_to_linear(v) : v;
        }
    }
    return image;
}

}  // namespace previs::io
