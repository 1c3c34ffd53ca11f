#include "previs/core/text.hpp"
#include "previs/io/image_file.hpp"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>

#include "previs/io/atomic_file.hpp"

namespace previs::io {

namespace {

// OpenImageIO's messages may span lines; ours are one.
std::string one_line(std::string text) {
    std::replace(text.begin(), text.end(), '\n', ' ');
    while (!text.empty() && text.back() == ' ') text.pop_back();
    return text;
}

}  // namespace

Result<ImageEncoding> encoding_for(const std::filesystem::path& file) {
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (ext == ".png" || ext == ".jpg" || ext == ".jpeg") return ImageEncoding::display8;
    if (ext == ".exr") return ImageEncoding::linear_half;
    return fail(file.string() + ": unsupported image extension " + in_quotes(ext) + " (use .png, .jpg or .exr)");
}

namespace {

// The one encoder: `data` holds width x height x channels samples of `type`, converted by
// OpenImageIO to the format the file's extension calls for.
Result<std::vector<unsigned char>> encode(const std::filesystem::path& file, int width, int height, int channels,
                                          OIIO::TypeDesc type, const void* data, PngSettings png) {
    auto encoding = encoding_for(file);
    if (!encoding) return std::unexpected(encoding.error());
    // Encoded in memory (the format picked by the name's extension), so that the bytes reach the
    // disk through the one exclusive, checked, atomic write every save uses.
    std::vector<unsigned char> bytes;
    OIIO::Filesystem::IOVecOutput memory(bytes);
    auto out = OIIO::ImageOutput::create(file.string(), &memory);
    if (!out) return fail(file.string() + ": cannot encode image: " + one_line(OIIO::geterror()));
    const OIIO::TypeDesc format = *encoding == ImageEncoding::display8 ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::HALF;
    OIIO::ImageSpec spec(width, height, channels, format);
    spec.attribute("png:compressionLevel", png.level);
    spec.attribute("png:filter", png.filter);
    if (!out->open(file.string(), spec) || !out->write_image(type, data) || !out->close())
        return fail(file.string() + ": cannot encode image: " + one_line(out->geterror()));
    return bytes;
}

Result<void> write_bytes(const std::filesystem::path& file, const Result<std::vector<unsigned char>>& bytes) {
    if (!bytes) return std::unexpected(bytes.error());
    return write_file_atomic(file, std::string_view(reinterpret_cast<const char*>(bytes->data()), bytes->size()));
}

}  // namespace

Result<std::vector<unsigned char>> encode_image(const std::filesystem::path& file, const Image& image,
                                                PngSettings png) {
    return encode(file, image.width, image.height, image.channels, OIIO::TypeDesc::FLOAT, image.pixels.data(), png);
}

Result<std::vector<unsigned char>> encode_image(const std::filesystem::path& file, const DisplayImage& image,
                                                PngSettings png) {
    if (encoding_for(file) == ImageEncoding::linear_half)
        return fail(file.string() + ": an EXR holds linear values, not a display image's");
    return encode(file, image.width, image.height, image.channels, OIIO::TypeDesc::UINT8, image.pixels.data(), png);
}

Result<void> save_image(const std::filesystem::path& file, const Image& image) {
    return write_bytes(file, encode_image(file, image));
}

Result<void> save_image(const std::filesystem::path& file, const DisplayImage& image) {
    return write_bytes(file, encode_image(file, image));
}

}  // namespace previs::io
