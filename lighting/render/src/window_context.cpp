#include "previs/render/window_context.hpp"

#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cstdlib>

namespace previs::gl {

namespace {

std::string last_glfw_error() {
    const char* description = nullptr;
    glfwGetError(&description);
    return description ? description : "unknown GLFW error";
}

}  // namespace

bool display_available() {
    const char* x11 = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    return (x11 && *x11) || (wayland && *wayland);
}

Result<std::unique_ptr<WindowContext>> WindowContext::create(const std::string& title, glm::ivec2 size) {
    if (!glfwInit()) return fail("cannot open a window: " + last_glfw_error());
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
#ifndef NDEBUG
    glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, GLFW_TRUE);
#endif
    glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
    const bool fill_display = size == glm::ivec2(0);
    if (fill_display) {
        size = {1280, 720};  // no monitor reported: a common laptop size
        if (GLFWmonitor* monitor = glfwGetPrimaryMonitor()) {
            glm::ivec2 origin, area;
            glfwGetMonitorWorkarea(monitor, &origin.x, &origin.y, &area.x, &area.y);
            if (area.x > 0 && area.y > 0) size = area;
        }
        glfwWindowHint(GLFW_MAXIMIZED, GLFW_TRUE);
    }
    GLFWwindow* window = glfwCreateWindow(size.x, size.y, title.c_str(), nullptr, nullptr);
    if (!window) return fail("cannot open an OpenGL 4.5 core window: " + last_glfw_error());
    glfwMakeContextCurrent(window);
    glfwSwapInterval(1);
    return std::unique_ptr<WindowContext>(new WindowContext(window));
}

WindowContext::~WindowContext() {
    glfwDestroyWindow(window_);
    glfwTerminate();
}

void WindowContext::make_current() { glfwMakeContextCurrent(window_); }

glm::ivec2 WindowContext::framebuffer_size() const {
    glm::ivec2 s;
    glfwGetFramebufferSize(window_, &s.x, &s.y);
    return s;
}

bool WindowContext::should_close() const { return glfwWindowShouldClose(window_); }

void WindowContext::swap_buffers() { glfwSwapBuffers(window_); }

}  // namespace previs::gl
