#include "window_layout.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstdlib>
#include <system_error>

namespace previs::app {

namespace {

// Docked windows stay where the layout puts them; only their inner edge moves.
constexpr ImGuiWindowFlags kDocked = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse;
constexpr float kSidebarWidth = 340.0f, kBottomHeight = 270.0f;  // first run
constexpr float kMinSidebar = 200.0f, kMinBottom = 120.0f;
constexpr float kMinView = 160.0f;  // what the docks always leave the 3D view, per axis

}  // namespace

void WindowLayout::new_frame() {
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    display_ = {display.x, display.y};
    left_ = right_ = bottom_ = 0.0f;
}

bool WindowLayout::begin(Dock dock, const char* name) {
    const float w = display_.x, h = display_.y;
    // Each dock may take what leaves the view its minimum, given the docks already placed.
    const float free_x = std::max(w - left_ - right_ - kMinView, kMinSidebar);
    const float free_y = std::max(h - kMinView, kMinBottom);
    switch (dock) {
        case Dock::left:
            ImGui::SetNextWindowPos(ImVec2(0, 0), ImGuiCond_Always);
            ImGui::SetNextWindowSize(ImVec2(kSidebarWidth, h), ImGuiCond_FirstUseEver);
            ImGui::SetNextWindowSizeConstraints(ImVec2(kMinSidebar, h), ImVec2(free_x, h));
            break;
        case Dock::right:
            ImGui::SetNextWindowPos(ImVec2(w, 0), ImGuiCond_Always, ImVec2(1, 0));
            ImGui::SetNextWindowSize(ImVec2(kSidebarWidth, h), ImGuiCond_FirstUseEver);
            ImGui::SetNextWindowSizeConstraints(ImVec2(kMinSidebar, h), ImVec2(free_x, h));
            break;
        case Dock::bottom: {
            const float width = std::max(w - left_ - right_, 1.0f);
            ImGui::SetNextWindowPos(ImVec2(left_, h), ImGuiCond_Always, ImVec2(0, 1));
            ImGui::SetNextWindowSize(ImVec2(width, kBottomHeight), ImGuiCond_FirstUseEver);
            ImGui::SetNextWindowSizeConstraints(ImVec2(width, kMinBottom), ImVec2(width, free_y));
            break;
        }
    }
    const bool open = ImGui::Begin(name, nullptr, kDocked);
    const ImVec2 size = ImGui::GetWindowSize();
    switch (dock) {
        case Dock::left: left_ = size.x; break;
        case Dock::right: right_ = size.x; break;
        case Dock::bottom: bottom_ = size.y; break;
    }
    return open;
}

ViewRect WindowLayout::view() const {
    return {{left_, 0.0f}, {std::max(display_.x - left_ - right_, 1.0f), std::max(display_.y - bottom_, 1.0f)}};
}

PixelRect framebuffer_rect(const ViewRect& view, glm::vec2 display, glm::ivec2 framebuffer) {
    if (display.x <= 0.0f || display.y <= 0.0f) return {};
    const glm::vec2 scale = glm::vec2(framebuffer) / display;
    const glm::ivec2 lo = glm::round(view.origin * scale);
    const glm::ivec2 hi = glm::round((view.origin + view.size) * scale);
    return {{lo.x, framebuffer.y - hi.y}, hi - lo};
}

std::vector<ViewRect> split_view(const ViewRect& view, int count) {
    const glm::vec2 o = view.origin, s = view.size;
    if (count == 2) return {{o, {s.x * 0.5f, s.y}}, {{o.x + s.x * 0.5f, o.y}, {s.x * 0.5f, s.y}}};
    if (count == 4) {
        const glm::vec2 half = s * 0.5f;
        return {{o, half}, {{o.x + half.x, o.y}, half}, {{o.x, o.y + half.y}, half}, {o + half, half}};
    }
    return {view};
}

std::optional<std::filesystem::path> layout_file() {
    std::filesystem::path dir;
    if (const char* config = std::getenv("XDG_CONFIG_HOME"); config && *config) dir = config;
    else if (const char* home = std::getenv("HOME"); home && *home) dir = std::filesystem::path(home) / ".config";
    else return std::nullopt;
    dir /= "previs";
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) return std::nullopt;
    return dir / "window.ini";
}

}  // namespace previs::app
