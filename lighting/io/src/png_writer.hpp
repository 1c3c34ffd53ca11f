// 8-bit PNG files written with libpng itself. OpenImageIO wrote them before, but loading its
// closure (some 260 shared libraries) cost every `previs render` more than its frame's encoding;
// now a process that writes only PNG never loads it (oiio_module.hpp).
#pragma once

#include <cstdint>
#include <vector>

#include "previs/core/result.hpp"
#include "previs/io/image_file.hpp"

namespace previs::io {

// The PNG file of `width` x `height` pixels of `channels` (1 grey, 2 grey and alpha, 3 RGB, 4 RGBA)
// 8-bit samples, rows top to bottom, at `settings`' zlib level and row filters. The error is
// libpng's message.
Result<std::vector<unsigned char>> encode_png(int width, int height, int channels, const std::uint8_t* samples,
                                              PngSettings settings);

}  // namespace previs::io
