// Gobo images as linear RGB transmission: PNG through libpng, JPEG, EXR, ... through OpenImageIO,
// SVG through librsvg. The conventions are in gobos/README.md.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "previs/core/image.hpp"
#include "previs/core/result.hpp"

namespace previs::io {

// The side of the square an SVG is drawn into: the built-in gobos' size.
inline constexpr int kSvgGoboSize = 512;

// Reads a gobo image as the light it lets through, in linear RGB. A raster image is decoded from
// sRGB unless it says otherwise; a grey one becomes three equal channels; alpha multiplies the
// colour (as in GDTF, transparent is the gobo holder). An SVG is drawn as QLC+ draws its gobos:
// black is metal and transparent is open within a round aperture, fitted into kSvgGoboSize
// squared. An image must be a regular file, at most 4096 x 4096 pixels.
Result<Image> load_gobo_image(const std::filesystem::path& file);
// The same from a file's bytes (a wheel image inside a GDTF archive): `name`'s extension picks
// the format, `label` names it in messages.
Result<Image> read_gobo_image(std::string_view bytes, const std::string& name, const std::string& label);

// Whether a gobo name is an image path (it has a slash or a dot) rather than the bare name of a
// built-in image ("star").
bool is_gobo_path(std::string_view gobo);

// The file a wheel slot's gobo stands for: a bare name is the built-in gobo_dir/NAME.png; a path
// is the image as the type's reader found it, inside the folder the path rule allows it
// (inside_folder.hpp: a JSON type's own folder, QLC+'s gobo folders).
std::filesystem::path gobo_file(const std::string& gobo, const std::filesystem::path& gobo_dir);

}  // namespace previs::io
