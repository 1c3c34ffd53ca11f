// The GLSL sources of shaders/, embedded at build time; looked up by file name.
#pragma once

#include <optional>
#include <string_view>

namespace previs::shaders {

std::optional<std::string_view> find(std::string_view name);

}  // namespace previs::shaders
