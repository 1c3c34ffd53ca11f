// A text input of bounded length. imgui_stdlib's std::string InputText grows with what is pasted,
// and Dear ImGui 1.86 reserves vertices for a whole line at once, so a pasted 100,000-character
// line overflows its 16-bit index buffer (an abort). Every field the window has is one of these.
#pragma once

#include <imgui.h>

#include <cstddef>
#include <string>

namespace previs::app {

inline constexpr std::size_t kNumberBytes = 32;  // a number field: cue, fixture, universe, address
inline constexpr std::size_t kPathBytes = 4096;  // a file name field: PATH_MAX

// As ImGui::InputTextWithHint (hint may be null), holding at most `max_bytes`: typing stops there
// and a paste is cut there.
bool text_field(const char* label, const char* hint, std::string& text, std::size_t max_bytes,
                ImGuiInputTextFlags flags = 0);

}  // namespace previs::app
