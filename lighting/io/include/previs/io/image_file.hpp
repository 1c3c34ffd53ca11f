// Writing rendered frames: PNG and JPEG (8-bit, display-encoded) or EXR (half float, linear),
// chosen by the file's extension. Saves are atomic: a failed save leaves any old file intact.
#pragma once

#include <filesystem>

#include "previs/core/image.hpp"
#include "previs/core/result.hpp"

namespace previs::io {

enum class ImageEncoding { display8, linear_half };

// PNG/JPEG -> display8, EXR -> linear_half; anything else is an error naming the extension.
Result<ImageEncoding> encoding_for(const std::filesystem::path& file);

Result<void> save_image(const std::filesystem::path& file, const Image& image);

}  // namespace previs::io
