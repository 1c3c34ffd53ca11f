// Writing rendered frames: PNG and JPEG (8-bit, display-encoded) or EXR (half float, linear),
// chosen by the file's extension. Saves are atomic: a failed save leaves any old file intact.
#pragma once

#include <filesystem>
#include <vector>

#include "previs/core/image.hpp"
#include "previs/core/result.hpp"

namespace previs::io {

enum class ImageEncoding { display8, linear_half };

// zlib's level and libpng's row filter for PNG: chosen by measurement on the demo's 1920x1080
// stills (`previs bench --stills` prints every level; README, "Writing images").
struct PngSettings {
    int level = 6;        // zlib's, 0-9
    int filter = 0xf8;    // libpng's PNG_FILTER_* bits; 0xf8, all of them: libpng picks per row
};
inline constexpr PngSettings kPngSettings{};

// PNG/JPEG -> display8, EXR -> linear_half; anything else is an error naming the extension.
Result<ImageEncoding> encoding_for(const std::filesystem::path& file);

// The file's bytes in the format its extension names, encoded in memory; `png` applies when that
// format is PNG.
Result<std::vector<unsigned char>> encode_image(const std::filesystem::path& file, const Image& image,
                                                PngSettings png = kPngSettings);
// The same from 8-bit display values (PNG or JPEG), with no conversion on the way.
Result<std::vector<unsigned char>> encode_image(const std::filesystem::path& file, const DisplayImage& image,
                                                PngSettings png = kPngSettings);

// encode_image, then write_file_atomic: "FILE: cannot save: write: No space left on device".
Result<void> save_image(const std::filesystem::path& file, const Image& image);
Result<void> save_image(const std::filesystem::path& file, const DisplayImage& image);

}  // namespace previs::io
