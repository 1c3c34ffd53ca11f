// make_gobos: writes the project's built-in gobo images (512x512 8-bit RGB PNG).
//
// Convention (GDTF): black = opaque, white = transparent, colour gobos are RGB, and
// everything outside the round aperture (radius 0.95 of the half-size) is black.
//
// Each gobo is a function colour(x, y) on [-1,1]^2 with +x right and +y UP (image row 0
// is the top). Every pixel averages 4x4 samples, so edges are anti-aliased. The stored
// value is that average (the fraction of light passed), written as-is.
//
// Usage: previs-make-gobos <output-dir>

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

namespace {

struct Rgb {
    float r, g, b;
};
constexpr Rgb kBlack{0, 0, 0};
constexpr Rgb kWhite{1, 1, 1};

constexpr int kSize = 512;
constexpr int kSamples = 4;          // per axis, per pixel
constexpr float kAperture = 0.95f;   // aperture radius, fraction of the half-size
constexpr double kPi = std::numbers::pi;

Rgb open_if(bool inside) { return inside ? kWhite : kBlack; }

bool in_rect(float x, float y, float x0, float y0, float x1, float y1) {
    return x >= x0 && x <= x1 && y >= y0 && y <= y1;
}

bool in_disc(float x, float y, float cx, float cy, float r) {
    return (x - cx) * (x - cx) + (y - cy) * (y - cy) <= r * r;
}

struct Pt {
    float x, y;
};

// Even-odd rule.
bool in_polygon(float x, float y, const std::vector<Pt>& poly) {
    bool inside = false;
    for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
        const Pt a = poly[i], b = poly[j];
        if ((a.y > y) != (b.y > y) && x < a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y))
            inside = !inside;
    }
    return inside;
}

// ---- the gobos ---------------------------------------------------------------------------

Rgb open(float, float) { return kWhite; }

// 19 round holes on a hexagonal lattice: the centre, a ring of 6, a ring of 12.
Rgb dots(float x, float y) {
    constexpr float d = 0.38f, r = 0.13f;
    for (int i = -2; i <= 2; ++i)
        for (int j = -2; j <= 2; ++j) {
            if (std::abs(i) + std::abs(j) + std::abs(i + j) > 4) continue;  // hex distance <= 2
            const float cx = d * (i + 0.5f * j);
            const float cy = d * (std::sqrt(3.0f) / 2 * j);
            if (in_disc(x, y, cx, cy, r)) return kWhite;
        }
    return kBlack;
}

// Five-pointed star, one point straight up.
Rgb star(float x, float y) {
    constexpr float outer = 0.88f, inner = outer * 0.382f;
    std::vector<Pt> poly;
    for (int k = 0; k < 10; ++k) {
        const double a = kPi / 2 + k * kPi / 5;
        const float rad = (k % 2 == 0) ? outer : inner;
        poly.push_back({static_cast<float>(rad * std::cos(a)), static_cast<float>(rad * std::sin(a))});
    }
    return open_if(in_polygon(x, y, poly));
}

// Leaf breakup: a fixed sum of sine waves over a domain-warped plane, thresholded.
Rgb breakup(float x, float y) {
    struct Wave {
        float kx, ky, phase, amp;
    };
    constexpr std::array<Wave, 8> waves{{{9.1f, 3.7f, 0.3f, 1.0f},
                                         {-4.3f, 10.2f, 1.9f, 0.9f},
                                         {7.4f, -8.9f, 4.1f, 0.8f},
                                         {-12.8f, -5.1f, 2.6f, 0.7f},
                                         {2.2f, 14.3f, 5.3f, 0.6f},
                                         {16.7f, 6.8f, 0.9f, 0.4f},
                                         {-9.1f, 17.4f, 3.7f, 0.35f},
                                         {21.3f, -11.6f, 1.4f, 0.25f}}};
    const float wx = x + 0.12f * std::sin(5.3f * y + 1.1f);  // warp: bends the blobs
    const float wy = y + 0.12f * std::sin(4.7f * x + 0.4f);
    float v = 0;
    for (const Wave& w : waves) v += w.amp * std::sin(w.kx * wx + w.ky * wy + w.phase);
    return open_if(v > 0.25f);
}

// A 2x2 window: four panes, separated by a cross of mullions.
Rgb window(float x, float y) {
    const float ax = std::abs(x), ay = std::abs(y);
    return open_if(in_rect(ax, ay, 0.06f, 0.06f, 0.52f, 0.68f));
}

// Seven parallel horizontal bars.
Rgb lines(float, float y) {
    constexpr float pitch = 0.26f, half = pitch / 4;
    for (int k = -3; k <= 3; ++k)
        if (std::abs(y - k * pitch) <= half) return kWhite;
    return kBlack;
}

// Stained glass: six pie sectors, clockwise from the top, with thin black leading.
Rgb color(float x, float y) {
    constexpr std::array<Rgb, 6> glass{{{1, 0, 0},       // red
                                        {1, 0.75f, 0},   // amber
                                        {0, 1, 0},       // green
                                        {0, 1, 1},       // cyan
                                        {0, 0, 1},       // blue
                                        {1, 0, 1}}};     // magenta
    constexpr float leading = 0.035f;  // full width of the lead lines
    constexpr double sector = kPi / 3;
    // Clockwise angle from straight up, in [0, 2pi).
    double a = std::atan2(x, y);
    if (a < 0) a += 2 * kPi;
    const int index = std::min(5, static_cast<int>(a / sector));
    const double from_edge = std::min(a - index * sector, (index + 1) * sector - a);
    const float r = std::hypot(x, y);
    if (r * std::sin(std::min(from_edge, kPi / 2)) < leading / 2) return kBlack;
    return glass[static_cast<std::size_t>(index)];
}

// A bold upright capital F: stem on the left, long top arm, shorter middle arm.
Rgb letter_f(float x, float y) {
    return open_if(in_rect(x, y, -0.42f, -0.66f, -0.14f, 0.66f) ||  // stem
                   in_rect(x, y, -0.42f, 0.38f, 0.50f, 0.66f) ||    // top arm
                   in_rect(x, y, -0.42f, -0.12f, 0.24f, 0.14f));    // middle arm
}

// An arrow pointing up, with a dot to the right of the shaft (breaks left-right symmetry).
Rgb arrow(float x, float y) {
    static const std::vector<Pt> head{{-0.42f, 0.22f}, {0.42f, 0.22f}, {0.0f, 0.80f}};
    return open_if(in_rect(x, y, -0.11f, -0.72f, 0.11f, 0.23f) || in_polygon(x, y, head) ||
                   in_disc(x, y, 0.40f, -0.42f, 0.12f));
}

struct Gobo {
    const char* name;
    Rgb (*colour)(float, float);
};
constexpr std::array<Gobo, 9> kGobos{{{"open", open},
                                      {"dots", dots},
                                      {"star", star},
                                      {"breakup", breakup},
                                      {"window", window},
                                      {"lines", lines},
                                      {"color", color},
                                      {"letter_f", letter_f},
                                      {"arrow", arrow}}};

// ---- rendering and output ----------------------------------------------------------------

float srgb_encode(float linear) {
    return linear <= 0.0031308f ? 12.92f * linear : 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
}

std::vector<unsigned char> render(Rgb (*colour)(float, float)) {
    std::vector<unsigned char> pixels(static_cast<std::size_t>(kSize) * kSize * 3);
    for (int row = 0; row < kSize; ++row)
        for (int col = 0; col < kSize; ++col) {
            Rgb sum = kBlack;
            for (int sy = 0; sy < kSamples; ++sy)
                for (int sx = 0; sx < kSamples; ++sx) {
                    const float x = 2.0f * (col + (sx + 0.5f) / kSamples) / kSize - 1.0f;
                    const float y = 1.0f - 2.0f * (row + (sy + 0.5f) / kSamples) / kSize;
                    if (x * x + y * y > kAperture * kAperture) continue;  // outside: black
                    const Rgb c = colour(x, y);
                    sum.r += c.r, sum.g += c.g, sum.b += c.b;
                }
            constexpr float n = kSamples * kSamples;
            unsigned char* p = &pixels[(static_cast<std::size_t>(row) * kSize + col) * 3];
            // The average is the open fraction, a linear quantity; PNG stores sRGB-encoded
            // values (and previs::io decodes them), so encode it.
            for (float v : {sum.r, sum.g, sum.b})
                *p++ = static_cast<unsigned char>(std::lround(srgb_encode(std::clamp(v / n, 0.0f, 1.0f)) * 255));
        }
    return pixels;
}

bool write_png(const std::string& path, const std::vector<unsigned char>& pixels) {
    auto out = OIIO::ImageOutput::create(path);
    if (!out) {
        std::fprintf(stderr, "%s: %s\n", path.c_str(), OIIO::geterror().c_str());
        return false;
    }
    const OIIO::ImageSpec spec(kSize, kSize, 3, OIIO::TypeDesc::UINT8);
    if (!out->open(path, spec) || !out->write_image(OIIO::TypeDesc::UINT8, pixels.data()) ||
        !out->close()) {
        std::fprintf(stderr, "%s: %s\n", path.c_str(), out->geterror().c_str());
        return false;
    }
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s <output-dir>\n", argv[0]);
        return 2;
    }
    const std::filesystem::path dir = argv[1];
    if (!std::filesystem::is_directory(dir)) {
        std::fprintf(stderr, "%s: not a directory\n", dir.c_str());
        return 1;
    }
    for (const Gobo& g : kGobos) {
        const std::string path = (dir / (std::string(g.name) + ".png")).string();
        if (!write_png(path, render(g.colour))) return 1;
        std::printf("wrote %s\n", path.c_str());
    }
    return 0;
}
