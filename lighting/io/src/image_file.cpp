#include "previs/io/image_file.hpp"

#include <OpenImageIO/imageio.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>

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
    // Write beside the target under a temporary name with the same extension (OpenImageIO picks
    // the format from it), then rename over the target: readers never see half a file.
    const std::filesystem::path parent = file.parent_path().empty() ? "." : file.parent_path();
    const std::filesystem::path temp =
        parent / ("." + file.stem().string() + ".tmp" + std::to_string(::getpid()) +
                  file.extension().string());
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
    std::error_code ec;
    std::filesystem::rename(temp, file, ec);
    if (ec) {
        std::filesystem::remove(temp, ec);
        return fail(file.string() + ": cannot write image: " + ec.message());
    }
    return {};
}

}  // namespace previs::io
