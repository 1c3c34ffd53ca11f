// Writing rendered frames: PNG and JPEG (8-bit, display-encoded) or EXR (half float, linear),
// chosen by the file's extension. Saves are atomic: a failed save leaves any old file intact.
#pragma once

#include <filesystem>
#include <vector>

#include "previs/core/image.hpp"
#include "previs/core/result.hpp"

namespace previs::io {

enum class ImageEncoding { display8, linear_half };

// zlib's level for PNG: chosen by measurement on 1920x1080 stills (README, "Writing images").
inline constexpr int kPngCompressionLevel = 6;

// PNG/JPEG -> display8, EXR -> linear_half; anything else is an error naming the extension.
Result<ImageEncoding> encoding_for(const std::filesystem::path& file);

// The file's bytes in the format its extension names, encoded in memory.
Result<std::vector<unsigned char>> encode_image(const std::filesystem::path& file, const Image& image);

// encode_image, then write_file_atomic: "FILE: cannot save: write: No space left on device".
Result<void> save_image(const std::filesystem::path& file, const Image& image);

}  // namespace previs::io
