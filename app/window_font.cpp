#include "window_font.hpp"

#include <filesystem>

namespace previs::app {

namespace {

constexpr const char* kFontFile = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
constexpr float kFontPixels = 15.0f;

// Pairs of first and last code points, zero-terminated; ImGui keeps the pointer until the atlas
// is built, so it lives for the program.
constexpr ImWchar kRanges[] = {
    0x0020, 0x00FF,  // Basic Latin and Latin-1: accents, °, µ, ©, ®
    0x0100, 0x017F,  // Latin Extended-A (Central European manufacturers' names)
    0x0370, 0x03FF,  // Greek: Ω, λ, θ
    0x2000, 0x206F,  // General Punctuation: dashes, quotes, …
    0x2100, 0x214F,  // Letterlike Symbols: ™, ℃
    0x2190, 0x21FF,  // Arrows
    0x2200, 0x22FF,  // Mathematical Operators: ±, ≤, ≥
    0x25A0, 0x25FF,  // Geometric Shapes
    0,
};

}  // namespace

std::optional<std::string> load_window_font(ImGuiIO& io) {
    std::error_code ec;
    if (std::filesystem::exists(kFontFile, ec) &&
        io.Fonts->AddFontFromFileTTF(kFontFile, kFontPixels, nullptr, kRanges))
        return std::nullopt;
    return std::string(kFontFile) + " not found (Debian's fonts-dejavu-core): names show ASCII only";
}

}  // namespace previs::app
