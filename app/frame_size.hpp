// Parsing "WxH" frame sizes from the command line.
#pragma once

#include <glm/glm.hpp>
#include <optional>
#include <string_view>

namespace previs::app {

// "1280x720" -> {1280, 720}; sizes from 1 to 16384 per side; anything else -> nullopt.
std::optional<glm::ivec2> parse_frame_size(std::string_view text);

}  // namespace previs::app
