#include "png_reader.hpp"

#include <png.h>

#include <cstring>
#include <string>
#include <utility>
#include <vector>

namespace previs::io {

namespace {

constexpr std::string_view kPngSignature("\x89PNG\r\n\x1a\n", 8);

}  // namespace

// libpng's structures and what its callbacks reach through them. libpng reports an error by
// calling `failed`, which must not return: it longjmps back to the setjmp of the call under way.
// Nothing with a destructor is created between a setjmp and the libpng calls it guards.
struct PngReader::State {
    std::string_view bytes;
    std::size_t at = 0;
    std::string message;
    png_structp png = nullptr;
    png_infop info = nullptr;
    int width = 0, height = 0, channels = 0;
    bool sixteen_bit = false, linear = false;

    ~State() {
        if (png) png_destroy_read_struct(&png, info ? &info : nullptr, nullptr);
    }

    static void failed(png_structp png, png_const_charp message) {
        auto* state = static_cast<State*>(png_get_error_ptr(png));
        state->message = message && *message ? message : "unknown error";
        png_longjmp(png, 1);
    }
    // A known-incorrect sRGB profile, an unknown chunk: no reason to refuse a picture.
    static void warned(png_structp, png_const_charp) {}
    static void read_bytes(png_structp png, png_bytep out, png_size_t n) {
        auto* state = static_cast<State*>(png_get_io_ptr(png));
        if (state->bytes.size() - state->at < n) png_error(png, "the file ends early (truncated)");
        std::memcpy(out, state->bytes.data() + state->at, n);
        state->at += n;
    }
};

bool is_png(std::string_view bytes) { return bytes.substr(0, kPngSignature.size()) == kPngSignature; }

PngReader::PngReader(std::unique_ptr<State> state) : state_(std::move(state)) {}
PngReader::PngReader(PngReader&&) noexcept = default;
PngReader& PngReader::operator=(PngReader&&) noexcept = default;
PngReader::~PngReader() = default;

Result<PngReader> PngReader::open(std::string_view bytes) {
    if (!is_png(bytes)) return fail("not a PNG file");
    auto state = std::make_unique<State>();
    State& s = *state;
    s.bytes = bytes;
    s.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &s, State::failed, State::warned);
    if (!s.png) return fail("out of memory");
    s.info = png_create_info_struct(s.png);
    if (!s.info) return fail("out of memory");
    png_set_read_fn(s.png, &s, State::read_bytes);
    if (setjmp(png_jmpbuf(s.png))) return fail(s.message);
    png_read_info(s.png, s.info);
    // Palettes to RGB, 1, 2 and 4 bits to 8, a tRNS chunk to alpha; 16 bits in native order;
    // interlaced files whole.
    png_set_expand(s.png);
    if (png_get_bit_depth(s.png, s.info) == 16) png_set_swap(s.png);
    png_set_interlace_handling(s.png);
    png_read_update_info(s.png, s.info);
    s.width = int(png_get_image_width(s.png, s.info));
    s.height = int(png_get_image_height(s.png, s.info));
    s.channels = png_get_channels(s.png, s.info);
    s.sixteen_bit = png_get_bit_depth(s.png, s.info) == 16;
    double gamma = 0.0;
    s.linear = !png_get_valid(s.png, s.info, PNG_INFO_sRGB) && png_get_gAMA(s.png, s.info, &gamma) && gamma == 1.0;
    return PngReader(std::move(state));
}

int PngReader::width() const { return state_->width; }
int PngReader::height() const { return state_->height; }
int PngReader::channels() const { return state_->channels; }
bool PngReader::sixteen_bit() const { return state_->sixteen_bit; }
bool PngReader::linear() const { return state_->linear; }

Result<void> PngReader::read(void* out) {
    State& s = *state_;
    const std::size_t row = png_get_rowbytes(s.png, s.info);
    std::vector<png_bytep> rows(std::size_t(s.height));
    for (std::size_t y = 0; y < rows.size(); ++y) rows[y] = static_cast<png_bytep>(out) + y * row;
    if (setjmp(png_jmpbuf(s.png))) return fail(s.message);
    png_read_image(s.png, rows.data());
    png_read_end(s.png, nullptr);
    return {};
}

}  // namespace previs::io
