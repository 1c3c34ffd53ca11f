#include "previs/io/image_file.hpp"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>

#include "previs/io/atomic_file.hpp"

namespace previs::io {

Result<ImageEncoding> encoding_for(const std::filesystem::path& file) {
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (ext == ".png" || ext == ".jpg" || ext == ".jpeg") return ImageEncoding::display8;
    if (ext == ".exr") return ImageEncoding::linear_half;
    return fail(file.string() + ": unsupported image extension \"" + ext +
                "\" (use .png, .jpg or .exr)");
}

Result<void> save_image(const std::filesystem::path& file, const Image& image) {
    auto encoding = encoding_for(file);
    if (!encoding) return std::unexpected(encoding.error());
    // OpenImageIO writes the file itself: give it a temporary beside the target with the same
    // extension (it picks the format from it), then rename that over the target.
    const std::filesystem::path temp = temporary_path(file);
    auto out = OIIO::ImageOutput::create(temp.string());
    if (!out) return fail(file.string() + ": cannot create image writer: " + OIIO::geterror());
    const OIIO::TypeDesc format =
        *encoding == ImageEncoding::display8 ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::HALF;
    OIIO::ImageSpec spec(image.width, image.height, image.channels, format);
    if (!out->open(temp.string(), spec) ||
        !out->write_image(OIIO::TypeDesc::FLOAT, image.pixels.data()) || !out->close()) {
        std::error_code ignored;
        std::filesystem::remove(temp, ignored);
        return fail(file.string() + ": cannot write image: " + out->geterror());
    }
    return replace_with_temporary(file, temp, "cannot write image");
}

}  // namespace previs::io
