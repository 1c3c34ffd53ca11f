// Gobo images (PNG, JPEG, ... through OpenImageIO) as linear RGB transmission.
#pragma once

#include <filesystem>

#include "previs/core/image.hpp"
#include "previs/core/result.hpp"

namespace previs::io {

// Reads an image and converts it to linear RGB (sRGB-encoded files are decoded). A grey
// image becomes three equal channels; alpha, if any, is dropped.
Result<Image> load_gobo_image(const std::filesystem::path& file);

}  // namespace previs::io
