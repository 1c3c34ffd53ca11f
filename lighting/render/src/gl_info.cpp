#include <epoxy/gl.h>

#include <cstdio>
#include <mutex>
#include <utility>

#include "previs/render/context.hpp"

namespace previs::gl {

Info info() {
    auto text = [](GLenum name) {
        const auto* s = reinterpret_cast<const char*>(glGetString(name));
        return std::string(s ? s : "?");
    };
    return {text(GL_VENDOR), text(GL_RENDERER), text(GL_VERSION)};
}

namespace {
// The errors enable_debug_error_checks keeps, written by the callback on the GL thread.
std::mutex debug_errors_mutex;
DebugErrors debug_errors;

// keep (userParam): non-null where errors are kept for take_debug_errors (the tests), null for the
// app, which only prints.
void GLAPIENTRY print_debug_message(GLenum, GLenum type, GLuint, GLenum severity, GLsizei, const GLchar* message,
                                    const void* keep) {
    if (keep && type == GL_DEBUG_TYPE_ERROR) {
        std::lock_guard lock(debug_errors_mutex);
        if (debug_errors.messages.size() < DebugErrors::kMaxKept) debug_errors.messages.emplace_back(message);
        ++debug_errors.count;
    }
    if (severity == GL_DEBUG_SEVERITY_NOTIFICATION) return;
    std::fprintf(stderr, "GL %s: %s\n", type == GL_DEBUG_TYPE_ERROR ? "error" : "debug", message);
}

void route_debug_messages(const void* keep) {
    glEnable(GL_DEBUG_OUTPUT);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    glDebugMessageCallback(print_debug_message, keep);
}
}  // namespace

#ifndef NDEBUG
void enable_debug_output() { route_debug_messages(nullptr); }
#else
void enable_debug_output() {}
#endif

void enable_debug_error_checks() { route_debug_messages(&debug_errors); }  // any non-null

DebugErrors take_debug_errors() {
    std::lock_guard lock(debug_errors_mutex);
    return std::exchange(debug_errors, {});
}

}  // namespace previs::gl
