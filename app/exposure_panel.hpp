// The window's exposure: the show's exposure as a slider in EV, an automatic exposure that
// follows the frame (the log average of its luminance, smoothed) and can be locked where it is,
// and a spot meter reading the luminance and the illuminance at a clicked point of the view.
#pragma once

#include <glm/glm.hpp>
#include <optional>

#include "previs/core/exposure.hpp"
#include "previs/core/show.hpp"
#include "previs/render/renderer.hpp"

namespace previs::app {

// The light meter at one pixel of the view, from the renderer's scene target (read_scene_pixel).
struct MeterReading {
    float cd_m2 = 0.0f;  // the luminance seen there
    float lux = 0.0f;    // the illuminance on the surface there, from the renderer's own lighting
};

struct ExposureState {
    AutoExposure automatic;                 // the view's exposure following the frame (the show's is kept)
    bool metering = false;                  // clicks in the view read the meter (alt+click always does)
    std::optional<glm::ivec2> meter_pixel;  // framebuffer pixel, from the top left
    std::optional<MeterReading> reading;    // at meter_pixel, this frame
};

// The panel's section. Returns whether the show's exposure changed (the show has changes then).
bool exposure_section(Show& show, ExposureState& state);

// A click on the view at a framebuffer pixel: meters there when metering or with alt held.
// Returns whether the click was the meter's.
bool meter_click(ExposureState& state, glm::ivec2 pixel, bool alt);

// After a frame of `show` is rendered (or kept): the meter read at its pixel, and the automatic
// exposure following the frame `dt_s` on (only in the lit view, whose scene values are
// luminances). `picture_scale`: the scene target's pixels per view pixel (the render scale).
void after_frame(ExposureState& state, gl::Renderer& renderer, const Show& show, bool lit_view, float dt_s,
                 glm::vec2 picture_scale = glm::vec2(1.0f));

}  // namespace previs::app
