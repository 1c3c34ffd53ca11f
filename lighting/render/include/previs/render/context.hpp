// Where GL commands go: a headless EGL context or a GLFW window, behind one interface, so that
// one renderer serves `previs render`, `previs bench`, the tests and the window.
#pragma once

#include <memory>
#include <string>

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

}  // namespace previs::gl
