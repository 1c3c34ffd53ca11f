// The window's whole picture, kept between frames in a framebuffer of its own: the panels are
// painted into it only when they changed, so a frame in which only the 3D views changed paints
// the views (and the overlay drawn over them) again and leaves the panels as they were. GL does
// not keep the window's back buffer across a swap, so each painted frame copies the canvas there.
// On llvmpipe at 1600x900 painting the panels costs about 15 ms, the copy about 2 (bench --window).
#pragma once

#include <glm/glm.hpp>
#include <optional>

#include "previs/render/renderer.hpp"

namespace previs::gl {

class WindowCanvas {
public:
    // The canvas for a window framebuffer of `size`, bound for drawing. Whether it is new (its
    // first frame, or the window was resized): then everything must be painted.
    bool begin(glm::ivec2 size);
    GLuint framebuffer() const { return target_ ? target_->framebuffer() : 0; }
    // The canvas into the window's back buffer (framebuffer 0), for the swap.
    void show() const;

private:
    std::optional<OffscreenTarget> target_;
};

}  // namespace previs::gl
