// The contact sheet `previs stills` writes beside its stills: every still scaled down into one grid,
// each captioned with its cue in stb_easy_font's bitmap font over a dark band, so that one image
// shows the whole show at a glance. Pure CPU image work: the same stills give the same pixels.
#pragma once

#include <span>
#include <string>
#include <string_view>

#include <glm/glm.hpp>

#include "previs/core/image.hpp"

namespace previs::io {

inline constexpr int kThumbnailWidth = 320;

// `still` resampled to `width` pixels across, the height keeping its aspect: each output pixel is
// the area-weighted mean of the input pixels it covers (a box filter, no aliasing of gobo detail).
Image thumbnail(const DisplayImage& still, int width = kThumbnailWidth);

struct SheetCell {
    Image thumbnail;      // every cell's the same size, RGB
    std::string caption;  // ASCII; other bytes are drawn as '?'; cut with "..." to fit
};

// The cells left to right in rows of `columns`, under a title line.
Image contact_sheet(std::string_view title, std::span<const SheetCell> cells, int columns);

// stb_easy_font text with its top-left at (x, y), `scale` pixels per font unit, clipped to the
// image; text_width is what it spans.
void draw_text(Image& image, int x, int y, std::string_view text, int scale, glm::vec3 color);
int text_width(std::string_view text, int scale);

}  // namespace previs::io
