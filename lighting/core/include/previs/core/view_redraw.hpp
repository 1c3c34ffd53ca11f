// Whether the window's 3D view must be drawn again: when nothing it shows changed since the
// picture it holds was drawn (the stage's spots and air, the camera, the view's pixels, the
// render scale, the view mode and the exposure, the renderer's copy of the show), the panels
// are drawn over that picture and typing, hovering and opening panels cost what ImGui costs.
// The spots carry every source of change on stage: the rig, the looks, playback, effects at the
// show clock, heads moving, the network; the air carries the haze.
#pragma once

#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <optional>
#include <vector>

#include "previs/core/atmosphere.hpp"
#include "previs/core/camera.hpp"
#include "previs/core/spot.hpp"

namespace previs {

// An exposure closer than this to the drawn one looks the same (0.7 % in brightness): an automatic
// exposure settling by ever smaller steps does not redraw every frame.
inline constexpr float kRedrawExposureStep = 0.01f;

// Everything a picture of the view depends on.
struct ViewKey {
    std::vector<Spot> spots;
    Atmosphere air;
    Camera camera;
    glm::ivec2 origin{0};  // the view's rectangle in the framebuffer's pixels
    glm::ivec2 size{0};
    glm::ivec2 render_size{0};  // the pixels it is drawn at (the render scale's), brought up to size
    int mode = 0;               // the renderer's view mode (core knows no GL: as a number)
    std::size_t debug_spot = 0;
    float exposure_ev100 = 0.0f;
    std::uint64_t loads = 0;  // times the renderer loaded the show (venue geometry, gobo images)
};

// Whether `now` differs from what `drawn` was drawn for (nullopt: nothing drawn yet).
bool view_changed(const std::optional<ViewKey>& drawn, const ViewKey& now);

// Whether the picture itself moves between `before` and `now`: the stage, the camera or the mode
// changed, not only the pixels it is drawn at (what the render scale reacts to).
bool view_moved(const ViewKey& before, const ViewKey& now);

}  // namespace previs
