#include "frame_size.hpp"

#include <charconv>

namespace previs::app {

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

}  // namespace previs::app
