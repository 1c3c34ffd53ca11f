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
    return fail(file.string() + ": unsupported image extension \"" + ext +
                "\" (use .png, .jpg or .exr)");
}

Result<std::vector<unsigned char>> encode_image(const std::filesystem::path& file, const Image& image) {
    auto encoding = encoding_for(file);
    if (!encoding) return std::unexpected(encoding.error());
    // Encoded in memory (the format picked by the name's extension), so that the bytes reach the
    // disk through the one exclusive, checked, atomic write every save uses.
    std::vector<unsigned char> bytes;
    OIIO::Filesystem::IOVecOutput memory(bytes);
    auto out = OIIO::ImageOutput::create(file.string(), &memory);
    if (!out) return fail(file.string() + ": cannot encode image: " + one_line(OIIO::geterror()));
    const OIIO::TypeDesc format =
        *encoding == ImageEncoding::display8 ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::HALF;
    OIIO::ImageSpec spec(image.width, image.height, image.channels, format);
    spec.attribute("png:compressionLevel", kPngCompressionLevel);
    if (!out->open(file.string(), spec) || !out->write_image(OIIO::TypeDesc::FLOAT, image.pixels.data()) ||
        !out->close())
        return fail(file.string() + ": cannot encode image: " + one_line(out->geterror()));
    return bytes;
}

Result<void> save_image(const std::filesystem::path& file, const Image& image) {
    auto bytes = encode_image(file, image);
    if (!bytes) return std::unexpected(bytes.error());
    return write_file_atomic(file, std::string_view(reinterpret_cast<const char*>(bytes->data()), bytes->size()));
}

}  // namespace previs::io
