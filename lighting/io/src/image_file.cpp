#include "previs/core/text.hpp"
#include "previs/io/image_file.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>

#include "input.hpp"
#include "oiio_module.hpp"
#include "png_writer.hpp"
#include "previs/io/atomic_file.hpp"

namespace previs::io {

namespace {

std::string lower_extension(const std::filesystem::path& file) {
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    return ext;
}

}  // namespace

Result<ImageEncoding> encoding_for(const std::filesystem::path& file) {
    const std::string ext = lower_extension(file);
    if (ext == ".png" || ext == ".jpg" || ext == ".jpeg") return ImageEncoding::display8;
    if (ext == ".exr") return ImageEncoding::linear_half;
    return fail(file.string() + ": unsupported image extension " + in_quotes(ext) + " (use .png, .jpg or .exr)");
}

namespace {

std::unexpected<Error> cannot_encode(const std::filesystem::path& file, std::string_view why) {
    return fail(file.string() + ": cannot encode image: " + one_line(why));
}

// Display values to bytes as OpenImageIO converted them before PNG went through libpng: scaled,
// rounded half up, clamped (NaN to 0), so that a float image gives the same file as its bytes.
std::vector<std::uint8_t> to_bytes(const float* values, std::size_t count) {
    std::vector<std::uint8_t> bytes(count);
    for (std::size_t i = 0; i < count; ++i) {
        const float scaled = values[i] * 255.0f + 0.5f;
        bytes[i] = scaled > 0.0f ? std::uint8_t(std::min(scaled, 255.0f)) : 0;
    }
    return bytes;
}

// The one encoder: `data` holds width x height x channels samples, floats when `float_samples`,
// else bytes. PNG through libpng (png_writer.hpp); JPEG and EXR through OpenImageIO's module.
Result<std::vector<unsigned char>> encode(const std::filesystem::path& file, int width, int height, int channels,
                                          bool float_samples, const void* data, PngSettings png) {
    auto encoding = encoding_for(file);
    if (!encoding) return std::unexpected(encoding.error());
    if (lower_extension(file) == ".png") {
        std::vector<std::uint8_t> converted;
        if (float_samples)
            converted = to_bytes(static_cast<const float*>(data), std::size_t(width) * height * channels);
        auto bytes = encode_png(width, height, channels,
                                float_samples ? converted.data() : static_cast<const std::uint8_t*>(data), png);
        if (!bytes) return cannot_encode(file, bytes.error().message);
        return bytes;
    }
    const auto codec = oiio_codec();
    if (!codec) return cannot_encode(file, codec.error().message);
    auto bytes = (*codec)->encode(file.string(), width, height, channels, float_samples, data,
                                  *encoding == ImageEncoding::linear_half);
    if (!bytes) return cannot_encode(file, bytes.error().message);
    return bytes;
}

Result<void> write_bytes(const std::filesystem::path& file, const Result<std::vector<unsigned char>>& bytes) {
    if (!bytes) return std::unexpected(bytes.error());
    return write_file_atomic(file, std::string_view(reinterpret_cast<const char*>(bytes->data()), bytes->size()));
}

}  // namespace

Result<std::vector<unsigned char>> encode_image(const std::filesystem::path& file, const Image& image,
                                                PngSettings png) {
    return encode(file, image.width, image.height, image.channels, true, image.pixels.data(), png);
}

Result<std::vector<unsigned char>> encode_image(const std::filesystem::path& file, const DisplayImage& image,
                                                PngSettings png) {
    if (encoding_for(file) == ImageEncoding::linear_half)
        return fail(file.string() + ": an EXR holds linear values, not a display image's");
    return encode(file, image.width, image.height, image.channels, false, image.pixels.data(), png);
}

Result<void> save_image(const std::filesystem::path& file, const Image& image) {
    return write_bytes(file, encode_image(file, image));
}

Result<void> save_image(const std::filesystem::path& file, const DisplayImage& image) {
    return write_bytes(file, encode_image(file, image));
}

}  // namespace previs::io
