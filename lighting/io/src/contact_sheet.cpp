// The contact sheet (contact_sheet.hpp): box-filtered thumbnails in a grid, captions rasterised on
// the CPU from stb_easy_font's quads.
#include "previs/io/contact_sheet.hpp"

#include <stb/stb_easy_font.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <vector>

namespace previs::io {

namespace {

// Layout of the sheet, in pixels.
constexpr int kMargin = 12;
constexpr int kGap = 8;
constexpr int kTitleScale = 2;
constexpr glm::vec3 kBackground{0.08f};
constexpr glm::vec3 kText{1.0f};
constexpr float kBandShade = 0.2f;  // the band keeps a fifth of the picture under it

// stb_easy_font indexes its tables by (c - 32): only printable ASCII may reach it.
std::string printable(std::string_view text) {
    std::string out(text);
    for (char& c : out)
        if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) c = '?';
    return out;
}

// The font's lines are 12 units apart; its glyphs reach about 9 units below their top.
int line_height(int scale) { return 12 * scale; }
int band_height(int scale) { return 10 * scale + 6; }

// `text` shortened with "..." until it spans at most `width` pixels.
std::string fit(std::string text, int width, int scale) {
    if (text_width(text, scale) <= width) return text;
    while (!text.empty() && text_width(text + "...", scale) > width) text.pop_back();
    return text + "...";
}

void fill(Image& image, int x0, int y0, int x1, int y1, glm::vec3 color) {
    for (int y = std::max(y0, 0); y < std::min(y1, image.height); ++y)
        for (int x = std::max(x0, 0); x < std::min(x1, image.width); ++x)
            for (int c = 0; c < 3; ++c) image.at(x, y, c) = color[c];
}

}  // namespace

Image thumbnail(const DisplayImage& still, int width) {
    assert(still.width > 0 && still.height > 0 && still.channels >= 3 && width > 0);
    const int height = std::max(1, int(std::lround(double(width) * still.height / still.width)));
    return resample(to_image(still), width, height);
}

int text_width(std::string_view text, int scale) {
    std::string s = printable(text);
    return stb_easy_font_width(s.data()) * scale;
}

void draw_text(Image& image, int x, int y, std::string_view text, int scale, glm::vec3 color) {
    std::string s = printable(text);
    // About 270 bytes a character, as the header says; a quad is four 16-byte vertices.
    std::vector<char> vertices(s.size() * 320 + 64);
    const int quads = stb_easy_font_print(0.0f, 0.0f, s.data(), nullptr, vertices.data(), int(vertices.size()));
    for (int q = 0; q < quads; ++q) {
        // Vertex 0 is the quad's top-left corner, vertex 2 its bottom-right; both on whole units.
        float corner[2][2];
        std::copy_n(vertices.data() + q * 64, sizeof(float) * 2, reinterpret_cast<char*>(corner[0]));
        std::copy_n(vertices.data() + q * 64 + 32, sizeof(float) * 2, reinterpret_cast<char*>(corner[1]));
        fill(image, x + int(std::lround(corner[0][0] * scale)), y + int(std::lround(corner[0][1] * scale)),
             x + int(std::lround(corner[1][0] * scale)), y + int(std::lround(corner[1][1] * scale)), color);
    }
}

Image contact_sheet(std::string_view title, std::span<const SheetCell> cells, int columns) {
    assert(!cells.empty() && columns > 0);
    const int w = cells.front().thumbnail.width, h = cells.front().thumbnail.height;
    columns = std::min<int>(columns, int(cells.size()));
    const int rows = (int(cells.size()) + columns - 1) / columns;
    const int title_h = line_height(kTitleScale);
    const int width = 2 * kMargin + columns * w + (columns - 1) * kGap;
    const int height = 2 * kMargin + title_h + rows * h + (rows - 1) * kGap;
    Image sheet(width, height, 3);
    fill(sheet, 0, 0, width, height, kBackground);
    draw_text(sheet, kMargin, kMargin, fit(std::string(title), width - 2 * kMargin, kTitleScale), kTitleScale, kText);

    // Small thumbnails get the font at its own size, so a caption still holds a few words.
    const int scale = w >= 240 ? 2 : 1;
    const int band = band_height(scale);
    for (std::size_t i = 0; i < cells.size(); ++i) {
        const Image& thumb = cells[i].thumbnail;
        assert(thumb.width == w && thumb.height == h && thumb.channels == 3);
        const int x0 = kMargin + int(i % std::size_t(columns)) * (w + kGap);
        const int y0 = kMargin + title_h + int(i / std::size_t(columns)) * (h + kGap);
        for (int y = 0; y < h; ++y) {
            const float shade = y >= h - band ? kBandShade : 1.0f;
            for (int x = 0; x < w; ++x)
                for (int c = 0; c < 3; ++c) sheet.at(x0 + x, y0 + y, c) = shade * thumb.at(x, y, c);
        }
        const int pad = 3 * scale;
        draw_text(sheet, x0 + pad, y0 + h - band + (band - 7 * scale) / 2, fit(cells[i].caption, w - 2 * pad, scale),
                  scale, kText);
    }
    return sheet;
}

}  // namespace previs::io
