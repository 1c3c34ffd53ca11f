// Shader programs built from the embedded sources in shaders/. Compile and link errors come
// back with the shader's file name and the driver's info log.
#pragma once

#include <initializer_list>
#include <string_view>

#include "previs/core/result.hpp"
#include "previs/render/gl_object.hpp"

namespace previs::gl {

// `defines` ("#define X\n" lines) go right after each shader's #version line.
Result<Program> build_program(std::initializer_list<std::string_view> shader_names, std::string_view defines = {});

}  // namespace previs::gl
