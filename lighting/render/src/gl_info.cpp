#include <epoxy/gl.h>

#include <cstdio>

#include "previs/render/context.hpp"

namespace previs::gl {

Info info() {
    auto text = [](GLenum name) {
        const auto* s = reinterpret_cast<const char*>(glGetString(name));
        return std::string(s ? s : "?");
    };
    return {text(GL_VENDOR), text(GL_RENDERER), text(GL_VERSION)};
}

#ifndef NDEBUG
namespace {
void GLAPIENTRY print_debug_message(GLenum, GLenum type, GLuint, GLenum severity, GLsizei,
                                    const GLchar* message, const void*) {
    if (severity == GL_DEBUG_SEVERITY_NOTIFICATION) return;
    std::fprintf(stderr, "GL %s: %s\n", type == GL_DEBUG_TYPE_ERROR ? "error" : "debug", message);
}
}  // namespace
void enable_debug_output() {
    glEnable(GL_DEBUG_OUTPUT);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    glDebugMessageCallback(print_debug_message, nullptr);
}
#else
void enable_debug_output() {}
#endif

}  // namespace previs::gl
