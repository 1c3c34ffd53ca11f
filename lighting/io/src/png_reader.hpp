// PNG files read with libpng itself, silently. OpenImageIO's PNG reader records libpng's error
// but returns from libpng's error callback, after which libpng's default handler prints
// "libpng error: ..." on stderr: a corrupt gobo gave two lines, libpng's and previs's. Here an
// error comes back as the message of a Result and warnings are dropped, so nothing is printed.
#pragma once

#include <memory>
#include <string_view>

#include "previs/core/result.hpp"

namespace previs::io {

// Whether `bytes` start as a PNG file does.
bool is_png(std::string_view bytes);

class PngReader {
public:
    // Reads the header of the PNG in `bytes`, which must outlive the reader. The error is
    // libpng's message ("IHDR: CRC error", "the file ends early").
    static Result<PngReader> open(std::string_view bytes);

    PngReader(PngReader&&) noexcept;
    PngReader& operator=(PngReader&&) noexcept;
    ~PngReader();

    int width() const;
    int height() const;
    // 1 grey, 2 grey and alpha, 3 RGB, 4 RGBA: palettes, fewer than 8 bits and tRNS expanded.
    int channels() const;
    bool sixteen_bit() const;
    // The file says its values are linear light (gAMA 1.0); else they are display-encoded, sRGB
    // (an sRGB chunk, another gAMA, or nothing said: what PNG files hold).
    bool linear() const;

    // The pixels, row by row, channels() samples a pixel: bytes, or native 16-bit words where
    // sixteen_bit(). `out` holds width() * height() * channels() samples. Once only.
    Result<void> read(void* out);

private:
    struct State;
    explicit PngReader(std::unique_ptr<State> state);
    std::unique_ptr<State> state_;
};

}  // namespace previs::io
