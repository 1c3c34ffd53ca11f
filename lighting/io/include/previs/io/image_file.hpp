// Writing rendered frames: PNG and JPEG (8-bit, display-encoded) or EXR (half float, linear),
// chosen by the file's extension. Saves are atomic: a failed save leaves any old file intact.
#pragma once

#include <filesystem>
#include <vector>

#include "previs/core/image.hpp"
#include "previs/core/result.hpp"

namespace previs::io {

enum class ImageEncoding { display8, linear_half };

// zlib's level and libpng's row filters for PNG. Chosen by measurement on the demo's 1920x1080
// cue stills (`previs bench --stills` prints the grid): Paeth at level 3 encodes in 34 ms against
// 85 ms for libpng's default (every filter tried per row, level 6), for files 20 % larger.
struct PngSettings {
    int level = 3;      // zlib's, 0-9
    int filter = 0x80;  // libpng's PNG_FILTER_* bits: PNG_FILTER_PAETH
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
