// The window's font: DejaVu Sans (Debian's fonts-dejavu-core) with Latin-1 and the symbol ranges
// fixture names use ("ROBIN Viva CMY™", "50 °", "µs", "→"), so they do not show as "?". Where it
// is not installed, ImGui's built-in font (ASCII only) with a note saying so.
#pragma once

#include <imgui.h>

#include <optional>
#include <string>

namespace previs::app {

// Adds the font to `io`'s atlas (before the first frame); the note to print when it fell back.
std::optional<std::string> load_window_font(ImGuiIO& io);

}  // namespace previs::app
