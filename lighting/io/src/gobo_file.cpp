#include "previs/io/gobo_file.hpp"

#include <librsvg/rsvg.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "input.hpp"
#include "oiio_module.hpp"
#include "png_reader.hpp"

namespace previs::io {

namespace {

// Decoded as floats, the largest image takes 256 MiB; GDTF's largest wheel image is 1024 x 1024.
constexpr std::size_t kMaxPixels = std::size_t(4096) * 4096;
// OpenImageIO reads only what the header promises, so this only stops absurd files early.
constexpr std::uintmax_t kMaxImageBytes = std::uintmax_t(256) << 20;
constexpr std::uintmax_t kMaxSvgBytes = std::uintmax_t(16) << 20;

float srgb_to_linear(float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); }

std::unexpected<Error> cannot_read(const std::string& label, std::string_view why) {
    return fail(label + ": cannot read gobo image: " + one_line(why));
}

std::unexpected<Error> too_large(const std::string& label, int width, int height) {
    return fail(label + ": gobo image of " + std::to_string(width) + " x " + std::to_string(height) +
                " pixels is larger than 4096 x 4096");
}

// How a raster's decoded samples are laid out and what they mean.
struct Layout {
    int width = 0, height = 0;
    int channels = 0;    // 1 to 4
    int alpha = -1;      // the alpha channel, -1 for none
    bool decode = true;  // display-encoded (sRGB) values, else linear
};

// The light a raster lets through, in linear RGB. Alpha is honoured as GDTF defines it for wheel
// images: transparent is the gobo holder, so the light through a pixel is its colour, decoded,
// times its alpha. `to_unit` takes a sample to [0, 1].
template <class Sample, class ToUnit>
Result<Image> transmission(const std::vector<Sample>& raw, const Layout& l, ToUnit to_unit, const std::string& label) {
    const std::size_t pixels = std::size_t(l.width) * std::size_t(l.height), n = std::size_t(l.channels);
    const bool rgb = l.channels - (l.alpha >= 0 ? 1 : 0) >= 3;
    // 8-bit files (nearly every gobo) through a table: a GDTF's wheels are a dozen 1024 x 1024
    // images, and a power a channel would be most of its loading time.
    std::array<float, 256> table;
    for (int v = 0; v < 256; ++v)
        table[std::size_t(v)] = l.decode ? srgb_to_linear(float(v) / 255.0f) : float(v) / 255.0f;
    const auto to_linear = [&](Sample v) {
        if constexpr (sizeof(Sample) == 1) {
            return table[v];
        } else {
            const float unit = std::clamp(to_unit(v), 0.0f, 1.0f);
            return l.decode ? srgb_to_linear(unit) : unit;
        }
    };
    Image image(l.width, l.height, 3);
    float brightest = 0.0f;
    for (std::size_t p = 0; p < pixels; ++p) {
        const Sample* in = &raw[p * n];
        const float a = l.alpha >= 0 ? std::clamp(to_unit(in[l.alpha]), 0.0f, 1.0f) : 1.0f;
        for (std::size_t c = 0; c < 3; ++c) {
            const float t = to_linear(in[rgb ? c : 0]) * a;
            image.pixels[p * 3 + c] = t;
            brightest = std::max(brightest, t);
        }
    }
    // Drawn the other way round (black shapes on transparency, as QLC+'s PNGs are), a gobo would
    // silently project nothing.
    if (l.alpha >= 0 && brightest == 0.0f)
        return fail(label +
                    ": gobo image lets no light through: its transparent pixels are the gobo holder "
                    "(as in GDTF) and its opaque ones are black");
    return image;
}

// PNG through libpng itself (png_reader.hpp says why not through OpenImageIO).
Result<Image> read_png(std::string_view bytes, const std::string& label) {
    auto png = PngReader::open(bytes);
    if (!png) return cannot_read(label, png.error().message);
    // The header first: nothing is decoded that could not be held.
    if (std::size_t(png->width()) * std::size_t(png->height()) > kMaxPixels)
        return too_large(label, png->width(), png->height());
    const int n = png->channels();
    const Layout layout{png->width(), png->height(), n, n == 2 || n == 4 ? n - 1 : -1, !png->linear()};
    const std::size_t samples = std::size_t(png->width()) * std::size_t(png->height()) * std::size_t(n);
    if (png->sixteen_bit()) {
        std::vector<std::uint16_t> raw(samples);
        if (auto read = png->read(raw.data()); !read) return cannot_read(label, read.error().message);
        return transmission(
            raw, layout, [](std::uint16_t v) { return float(v) / 65535.0f; }, label);
    }
    std::vector<unsigned char> raw(samples);
    if (auto read = png->read(raw.data()); !read) return cannot_read(label, read.error().message);
    return transmission(
        raw, layout, [](unsigned char v) { return float(v) / 255.0f; }, label);
}

// JPEG, EXR, TIFF, ... through OpenImageIO's module. `name` picks the reader by its extension;
// `bytes`, when given, hold the file.
Result<Image> read_raster(const std::string& name, const std::string& label, const std::string_view* bytes) {
    const auto codec = oiio_codec();
    if (!codec) return cannot_read(label, codec.error().message);
    auto in = (*codec)->open(name, bytes);
    if (!in) return cannot_read(label, in.error().message);
    // The header first: nothing is decoded that could not be held.
    const RasterHeader& spec = (*in)->header();
    if (spec.width <= 0 || spec.height <= 0 || spec.channels <= 0) return fail(label + ": gobo image is empty");
    if (spec.deep || spec.depth > 1) return fail(label + ": gobo image is not a flat picture");
    if (std::size_t(spec.width) * std::size_t(spec.height) > kMaxPixels)
        return too_large(label, spec.width, spec.height);
    if (spec.channels > 4)
        return fail(label + ": gobo image has " + std::to_string(spec.channels) +
                    " channels (grey, grey and alpha, RGB or RGBA)");
    const int n = spec.channels;
    // Integer files (JPEG, TIFF) hold display-encoded values unless they say otherwise.
    const std::string& space = spec.color_space;
    const Layout layout{spec.width, spec.height, n,
                        spec.alpha_channel >= 0 && spec.alpha_channel < n ? spec.alpha_channel : -1,
                        !spec.floating_point && space != "Linear" && space != "linear"};
    const std::size_t samples = std::size_t(spec.width) * std::size_t(spec.height) * std::size_t(n);
    if (spec.eight_bit) {
        std::vector<unsigned char> raw(samples);
        if (auto read = (*in)->read(true, raw.data()); !read) return cannot_read(label, read.error().message);
        return transmission(
            raw, layout, [](unsigned char v) { return float(v) / 255.0f; }, label);
    }
    std::vector<float> raw(samples);
    if (auto read = (*in)->read(false, raw.data()); !read) return cannot_read(label, read.error().message);
    return transmission(
        raw, layout, [](float v) { return v; }, label);
}

// A PNG by what the file holds, not its name, as OpenImageIO tells formats apart.
bool holds_png(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    char head[8] = {};
    return in.read(head, sizeof head) && is_png(std::string_view(head, sizeof head));
}

Result<Image> load_raster(const std::filesystem::path& file) {
    PREVIS_TRY(size, check_input_file(file, "gobo image", kMaxImageBytes, "gobo image not found"));
    if (size == 0) return fail(path_text(file) + ": gobo image is an empty file");
    if (holds_png(file)) {
        PREVIS_TRY(bytes, read_input_file(file, "gobo image", kMaxImageBytes, "gobo image not found"));
        return read_png(bytes, path_text(file));
    }
    return read_raster(file.string(), path_text(file), nullptr);
}

// SVG through librsvg. QLC+'s gobo library draws the metal black on transparency; it is drawn
// here as QLC+'s own 3D view draws it: over a white disc (the aperture) on black, fitted into a
// square of kSvgGoboSize and centred.
Result<Image> read_svg(std::string_view text, const std::string& label) {
    GError* error = nullptr;
    const auto why = [&] {
        std::string message = error ? error->message : "unknown error";
        if (error) g_error_free(error);
        return message;
    };
    const auto unref = [](void* object) { g_object_unref(object); };
    std::unique_ptr<RsvgHandle, decltype(unref)> handle(
        rsvg_handle_new_from_data(reinterpret_cast<const guint8*>(text.data()), text.size(), &error), unref);
    if (!handle) return cannot_read(label, why());

    std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
        cairo_image_surface_create(CAIRO_FORMAT_ARGB32, kSvgGoboSize, kSvgGoboSize), cairo_surface_destroy);
    std::unique_ptr<cairo_t, decltype(&cairo_destroy)> cr(cairo_create(surface.get()), cairo_destroy);
    cairo_set_source_rgb(cr.get(), 0, 0, 0);
    cairo_paint(cr.get());
    cairo_arc(cr.get(), 0.5 * kSvgGoboSize, 0.5 * kSvgGoboSize, 0.5 * kSvgGoboSize, 0, 2 * std::numbers::pi);
    cairo_set_source_rgb(cr.get(), 1, 1, 1);
    cairo_fill(cr.get());
    const RsvgRectangle viewport{0, 0, double(kSvgGoboSize), double(kSvgGoboSize)};
    if (!rsvg_handle_render_document(handle.get(), cr.get(), &viewport, &error)) return cannot_read(label, why());
    if (cairo_status(cr.get()) != CAIRO_STATUS_SUCCESS)
        return cannot_read(label, cairo_status_to_string(cairo_status(cr.get())));
    cairo_surface_flush(surface.get());

    // ARGB32 is one native-endian word a pixel; the background makes every pixel opaque, so its
    // premultiplied colour is the colour.
    const unsigned char* data = cairo_image_surface_get_data(surface.get());
    const int stride = cairo_image_surface_get_stride(surface.get());
    Image image(kSvgGoboSize, kSvgGoboSize, 3);
    for (int y = 0; y < kSvgGoboSize; ++y)
        for (int x = 0; x < kSvgGoboSize; ++x) {
            std::uint32_t word;
            std::memcpy(&word, data + std::ptrdiff_t(y) * stride + x * 4, sizeof word);
            for (int c = 0; c < 3; ++c)
                image.at(x, y, c) = srgb_to_linear(float((word >> (16 - 8 * c)) & 0xFFu) / 255.0f);
        }
    return image;
}

Result<Image> load_svg(const std::filesystem::path& file) {
    PREVIS_TRY(text, read_input_file(file, "SVG file", kMaxSvgBytes, "gobo image not found"));
    return read_svg(text, path_text(file));
}

bool is_svg(const std::string& name) {
    std::string extension = std::filesystem::path(name).extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    return extension == ".svg";
}

}  // namespace

bool is_gobo_path(std::string_view gobo) { return gobo.find_first_of("/.") != std::string_view::npos; }

std::filesystem::path gobo_file(const std::string& gobo, const std::filesystem::path& gobo_dir) {
    if (is_gobo_path(gobo)) return gobo;
    return gobo_dir / (gobo + ".png");
}

Result<Image> load_gobo_image(const std::filesystem::path& file) {
    return is_svg(file.string()) ? load_svg(file) : load_raster(file);
}

Result<Image> read_gobo_image(std::string_view bytes, const std::string& name, const std::string& label) {
    if (is_svg(name)) {
        if (bytes.size() > kMaxSvgBytes) return fail(label + ": SVG file too large");
        return read_svg(bytes, label);
    }
    if (bytes.empty()) return fail(label + ": gobo image is an empty file");
    if (bytes.size() > kMaxImageBytes) return fail(label + ": gobo image too large");
    if (is_png(bytes)) return read_png(bytes, label);
    return read_raster(name, label, &bytes);
}

}  // namespace previs::io
