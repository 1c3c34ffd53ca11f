#include "previs/io/frame_size.hpp"

#include <unistd.h>

#include <charconv>
#include <cstdio>
#include <fstream>

namespace previs::io {

std::optional<glm::ivec2> parse_frame_size(std::string_view text) {
    const auto x = text.find('x');
    if (x == std::string_view::npos) return std::nullopt;
    glm::ivec2 size;
    const auto parse = [](std::string_view part, int& value) {
        const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), value);
        return ec == std::errc() && end == part.data() + part.size() && value >= 1 && value <= 16384;
    };
    if (!parse(text.substr(0, x), size.x) || !parse(text.substr(x + 1), size.y)) return std::nullopt;
    return size;
}

std::uint64_t frame_memory_bytes(glm::ivec2 size) {
    // Per pixel, an upper bound: the scene RGBA32F 16, its depth 4 and the tone-mapped RGBA8
    // target 4; an EXR's float RGBA readback 16, float RGB image 12 and half-float copy 6; and
    // room for the 8-bit readbacks of PNG and JPEG stills, the image saver's queue and the
    // encoders' copies (21).
    constexpr std::uint64_t bytes_per_pixel = 16 + 4 + 4 + 16 + 36 + 3;
    return std::uint64_t(size.x) * std::uint64_t(size.y) * bytes_per_pixel;
}

std::string frame_size_problem(glm::ivec2 size, std::uint64_t available) {
    const std::uint64_t needed = frame_memory_bytes(size);
    if (needed <= available) return {};
    const auto gib = [](std::uint64_t bytes) {
        char text[32];
        std::snprintf(text, sizeof text, "%.1f GiB", double(bytes) / double(1ull << 30));
        return std::string(text);
    };
    return std::to_string(size.x) + "x" + std::to_string(size.y) + " needs " + gib(needed) +
           " of memory for its buffers; " + gib(available) + " are available";
}

std::uint64_t available_memory_bytes() {
    std::ifstream meminfo("/proc/meminfo");
    std::string key;
    std::uint64_t kib = 0;
    std::string unit;
    while (meminfo >> key >> kib >> unit)
        if (key == "MemAvailable:") return kib * 1024;
    return std::uint64_t(::sysconf(_SC_PHYS_PAGES)) * std::uint64_t(::sysconf(_SC_PAGESIZE));
}

}  // namespace previs::io
