// Where GL commands go: a headless EGL context or a GLFW window, behind one interface, so that
// one renderer serves `previs render`, `previs bench`, the tests and the window.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "previs/core/result.hpp"

namespace previs::gl {

class Context {
public:
    virtual ~Context() = default;
    virtual void make_current() = 0;
    // Which provider made it, e.g. "EGL device (NVIDIA ...)", "EGL surfaceless", "GLFW window".
    virtual std::string platform() const = 0;
};

// OpenGL 4.5 core without a window: the EGL device platform first (a GPU), then Mesa's
// surfaceless platform (llvmpipe on a machine without one). The context is current on return.
Result<std::unique_ptr<Context>> create_headless_context();

struct Info {
    std::string vendor;
    std::string renderer;
    std::string version;
};
Info info();  // of the current context

// In debug builds, routes GL debug messages to stderr (a no-op with NDEBUG).
void enable_debug_output();

// In every build, for the GL tests: routes the current context's debug messages to stderr as
// enable_debug_output does, and keeps each error (GL_DEBUG_TYPE_ERROR) for take_debug_errors(),
// so that a test whose GL calls raised one can fail (tests/gl_test_suite.hpp).
void enable_debug_error_checks();
struct DebugErrors {
    std::size_t count = 0;              // every error since the last take_debug_errors()
    std::vector<std::string> messages;  // the first kMaxKept of them
    static constexpr std::size_t kMaxKept = 16;
};
// The errors kept since the last call, which are then forgotten.
DebugErrors take_debug_errors();

}  // namespace previs::gl
