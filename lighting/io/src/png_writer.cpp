#include "png_writer.hpp"

#include <png.h>

#include <string>

namespace previs::io {

namespace {

// libpng's write structures and what its callbacks reach through them. As in png_reader.cpp,
// libpng reports an error by calling `failed`, which longjmps back to the setjmp of encode_png;
// nothing with a destructor is created between that setjmp and the calls it guards.
struct PngWriter {
    std::vector<unsigned char> bytes;
    std::string message;
    png_structp png = nullptr;
    png_infop info = nullptr;

    ~PngWriter() {
        if (png) png_destroy_write_struct(&png, info ? &info : nullptr);
    }

    static void failed(png_structp png, png_const_charp message) {
        auto* writer = static_cast<PngWriter*>(png_get_error_ptr(png));
        writer->message = message && *message ? message : "unknown error";
        png_longjmp(png, 1);
    }
    static void warned(png_structp, png_const_charp) {}
    static void write_bytes(png_structp png, png_bytep data, png_size_t n) {
        auto* writer = static_cast<PngWriter*>(png_get_io_ptr(png));
        writer->bytes.insert(writer->bytes.end(), data, data + n);
    }
    static void flush(png_structp) {}
};

int color_type(int channels) {
    switch (channels) {
        case 1: return PNG_COLOR_TYPE_GRAY;
        case 2: return PNG_COLOR_TYPE_GRAY_ALPHA;
        case 3: return PNG_COLOR_TYPE_RGB;
        default: return PNG_COLOR_TYPE_RGB_ALPHA;
    }
}

}  // namespace

Result<std::vector<unsigned char>> encode_png(int width, int height, int channels, const std::uint8_t* samples,
                                              PngSettings settings) {
    if (channels < 1 || channels > 4) return fail("a PNG holds 1 to 4 channels, not " + std::to_string(channels));
    PngWriter w;
    w.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &w, PngWriter::failed, PngWriter::warned);
    if (!w.png) return fail("out of memory");
    w.info = png_create_info_struct(w.png);
    if (!w.info) return fail("out of memory");
    w.bytes.reserve(std::size_t(width) * std::size_t(height) * std::size_t(channels) / 4);
    const std::size_t row_bytes = std::size_t(width) * std::size_t(channels);
    if (setjmp(png_jmpbuf(w.png))) return fail(w.message);
    png_set_write_fn(w.png, &w, PngWriter::write_bytes, PngWriter::flush);
    png_set_compression_level(w.png, settings.level);
    png_set_filter(w.png, PNG_FILTER_TYPE_BASE, settings.filter);
    png_set_IHDR(w.png, w.info, png_uint_32(width), png_uint_32(height), 8, color_type(channels), PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    // The picture's offset, zero, as OpenImageIO wrote it: the files stay byte for byte what
    // they were when it encoded them.
    png_set_oFFs(w.png, w.info, 0, 0, PNG_OFFSET_PIXEL);
    png_write_info(w.png, w.info);
    for (int y = 0; y < height; ++y) png_write_row(w.png, samples + std::size_t(y) * row_bytes);
    png_write_end(w.png, w.info);
    return std::move(w.bytes);
}

}  // namespace previs::io
