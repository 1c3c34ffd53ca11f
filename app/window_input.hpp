// The window's keyboard and mouse input through previs::InputQueue instead of straight into
// ImGui 1.86's state, so that a press and its release between two frames are both seen, in order
// (input_queue.hpp). The ImGui GLFW backend stays untouched: it is initialised without its
// callbacks, which are installed here; it still tracks the cursor, the focus and the display.
#pragma once

#include <imgui.h>

#include "previs/core/input_queue.hpp"

struct GLFWwindow;

namespace previs::app {

// GLFW's key, character, button and scroll callbacks push into `queue` (which must outlive the
// window's callbacks); focus and cursor-enter go to the ImGui backend. Call after
// ImGui_ImplGlfw_InitForOpenGL(window, false).
void install_input_callbacks(GLFWwindow* window, InputQueue& queue);

// One frame of input into ImGui: call after ImGui_ImplGlfw_NewFrame (which reads the buttons'
// states from GLFW, overwritten here) and before ImGui::NewFrame.
void feed_imgui(const InputFrame& frame, ImGuiIO& io);

}  // namespace previs::app
