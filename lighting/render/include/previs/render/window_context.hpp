// A GLFW window with an OpenGL 4.5 core context: the interactive provider of gl::Context.
#pragma once

#include <glm/glm.hpp>
#include <memory>
#include <string>

#include "previs/render/context.hpp"

struct GLFWwindow;

namespace previs::gl {

class WindowContext final : public Context {
public:
    // Initialises GLFW (once per process) and opens a resizable window; the context is current on
    // return. `size` {0, 0}: the primary monitor's work area, maximised (where a window manager
    // maximises; Xvfb has none, so there the window is the work area's size).
    static Result<std::unique_ptr<WindowContext>> create(const std::string& title, glm::ivec2 size = {});
    ~WindowContext() override;
    WindowContext(const WindowContext&) = delete;
    WindowContext& operator=(const WindowContext&) = delete;

    void make_current() override;
    std::string platform() const override { return "GLFW window"; }

    GLFWwindow* window() const { return window_; }
    glm::ivec2 framebuffer_size() const;
    bool should_close() const;
    void swap_buffers();

private:
    explicit WindowContext(GLFWwindow* window) : window_(window) {}
    GLFWwindow* window_;
};

// True when a window could be opened here (a display is set).
bool display_available();

}  // namespace previs::gl
