// The window's layout: panels docked around the 3D view instead of floating over it (ImGui 1.86
// has no docking). A sidebar on each side and the cue list below the view; each is resized by
// dragging its inner edge, and the sizes persist in ImGui's ini file in the user's config folder.
#pragma once

#include <filesystem>
#include <glm/glm.hpp>
#include <optional>
#include <vector>

namespace previs::app {

// A rectangle in ImGui's coordinates: pixels of the window, from its top left.
struct ViewRect {
    glm::vec2 origin{0.0f};
    glm::vec2 size{0.0f};

    bool contains(glm::vec2 p) const {
        return p.x >= origin.x && p.y >= origin.y && p.x < origin.x + size.x && p.y < origin.y + size.y;
    }
    // `p` in normalised device coordinates of the rectangle: x right, y up, each -1..1.
    glm::vec2 ndc(glm::vec2 p) const {
        return {(p.x - origin.x) / size.x * 2.0f - 1.0f, 1.0f - (p.y - origin.y) / size.y * 2.0f};
    }
};

// The same rectangle in a framebuffer's pixels with GL's origin at the bottom left (for the
// renderer's viewport): `display` is ImGui's display size, `framebuffer` the framebuffer's, which
// differ on a high-density screen.
struct PixelRect {
    glm::ivec2 origin{0};
    glm::ivec2 size{0};
};
PixelRect framebuffer_rect(const ViewRect& view, glm::vec2 display, glm::ivec2 framebuffer);

// The 3D view split into `count` views, each drawn at its own size: 1 the whole; 2 side by side;
// 4 in two rows of two (left to right, top to bottom). Other counts: the whole.
std::vector<ViewRect> split_view(const ViewRect& view, int count);

enum class Dock { left, right, bottom };

class WindowLayout {
public:
    // Call once a frame, after ImGui::NewFrame and before the docked windows.
    void new_frame();
    // ImGui::Begin for the window `name`, placed in `dock`; call ImGui::End after it whatever it
    // returns. Begin the sidebars before the bottom panel, which spans the width between them.
    bool begin(Dock dock, const char* name);
    // What the docked windows leave for the 3D view this frame.
    ViewRect view() const;

private:
    glm::vec2 display_{0.0f};
    float left_ = 0.0f, right_ = 0.0f, bottom_ = 0.0f;  // this frame's docked sizes
};

// Where the layout persists: $XDG_CONFIG_HOME/previs/window.ini, else ~/.config/previs/window.ini;
// nullopt where neither is set or the folder cannot be made (the layout then lasts one run).
std::optional<std::filesystem::path> layout_file();

}  // namespace previs::app
