// A picture as a plain 2D texture (RGBA8, mipmapped), e.g. gobo thumbnails for the UI.
#pragma once

#include "previs/core/image.hpp"
#include "previs/render/gl_object.hpp"

namespace previs::gl {

// Linear values are sRGB-encoded on the way, as a UI draws them without conversion. A picture
// larger than 1024 on a side is resampled to fit, keeping its aspect ratio.
Texture upload_display_texture(const Image& image);

}  // namespace previs::gl
