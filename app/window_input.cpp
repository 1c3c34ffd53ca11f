#include "window_input.hpp"

#include <imgui_impl_glfw.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace previs::app {

namespace {

static_assert(kInputKeys == sizeof(ImGuiIO::KeysDown) / sizeof(bool));
static_assert(kInputButtons == sizeof(ImGuiIO::MouseDown) / sizeof(bool));

InputQueue& queue_of(GLFWwindow* window) { return *static_cast<InputQueue*>(glfwGetWindowUserPointer(window)); }

void on_key(GLFWwindow* window, int key, int /*scancode*/, int action, int /*mods*/) {
    // ImGui repeats held keys itself (io.KeyRepeatDelay), as the backend's callback ignores them.
    if (action == GLFW_REPEAT) return;
    queue_of(window).push(InputEvent::key(key, action == GLFW_PRESS));
}

void on_char(GLFWwindow* window, unsigned int c) { queue_of(window).push(InputEvent::text(char32_t(c))); }

void on_button(GLFWwindow* window, int button, int action, int /*mods*/) {
    queue_of(window).push(InputEvent::button(button, action == GLFW_PRESS));
}

void on_scroll(GLFWwindow* window, double x, double y) {
    queue_of(window).push(InputEvent::wheel({float(x), float(y)}));
}

}  // namespace

void install_input_callbacks(GLFWwindow* window, InputQueue& queue) {
    glfwSetWindowUserPointer(window, &queue);
    glfwSetKeyCallback(window, on_key);
    glfwSetCharCallback(window, on_char);
    glfwSetMouseButtonCallback(window, on_button);
    glfwSetScrollCallback(window, on_scroll);
    glfwSetWindowFocusCallback(window, ImGui_ImplGlfw_WindowFocusCallback);
    glfwSetCursorEnterCallback(window, ImGui_ImplGlfw_CursorEnterCallback);
}

void feed_imgui(const InputFrame& frame, ImGuiIO& io) {
    for (int k = 0; k < kInputKeys; ++k) io.KeysDown[k] = frame.keys[k];
    io.KeyCtrl = frame.keys[GLFW_KEY_LEFT_CONTROL] || frame.keys[GLFW_KEY_RIGHT_CONTROL];
    io.KeyShift = frame.keys[GLFW_KEY_LEFT_SHIFT] || frame.keys[GLFW_KEY_RIGHT_SHIFT];
    io.KeyAlt = frame.keys[GLFW_KEY_LEFT_ALT] || frame.keys[GLFW_KEY_RIGHT_ALT];
    io.KeySuper = frame.keys[GLFW_KEY_LEFT_SUPER] || frame.keys[GLFW_KEY_RIGHT_SUPER];
    for (int b = 0; b < kInputButtons; ++b) io.MouseDown[b] = frame.buttons[b];
    io.MouseWheel += frame.wheel.y;
    io.MouseWheelH += frame.wheel.x;
    for (char32_t c : frame.text) io.AddInputCharacter(static_cast<unsigned int>(c));
}

}  // namespace previs::app
