// Whether ImGui's panels look as they did last frame: their draw data (vertices, indices, clip
// rectangles, textures) compared with the last frame's. When neither they nor the 3D view changed,
// the window draws and swaps nothing and waits for input or the next frame's time instead.
#pragma once

#include <imgui.h>

#include <vector>

namespace previs::app {

class PanelDigest {
public:
    // Whether `data` differs from what the last call was given (the first call: true).
    bool changed(const ImDrawData& data);

private:
    std::vector<char> last_, next_;
};

}  // namespace previs::app
