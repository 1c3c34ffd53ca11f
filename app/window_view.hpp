// The window's 3D view as a kept picture: drawn into its own framebuffer only when what it shows
// changed (view_redraw.hpp), at the render scale that holds the target frame time while it moves
// (render_scale.hpp, the air at its own lower scale), then brought up to the view's rectangle of
// the window, under the panels. Once still it gathers anti-aliasing samples, one a frame
// (still_samples.hpp), then is drawn no more. Typing, hovering and opening panels then cost what
// ImGui costs.
#pragma once

#include <cstdint>
#include <optional>
#include <span>

#include "previs/core/render_scale.hpp"
#include "previs/core/result.hpp"
#include "previs/core/still_samples.hpp"
#include "previs/core/view_redraw.hpp"
#include "previs/render/renderer.hpp"
#include "window_layout.hpp"

namespace previs::app {

// What the status line shows of the last frames.
struct ViewStatus {
    float scale = 1.0f;       // of the picture shown
    float frame_ms = 0.0f;    // the last frame that drew the view
    bool drawn = false;       // this frame drew it
    bool moving = false;      // its picture changed since the last frame (not only its scale)
    std::uint64_t draws = 0;  // frames that drew it
    int samples = 1;          // anti-aliasing samples the picture holds
};

class WindowView {
public:
    ViewQuality quality = ViewQuality::adaptive;
    bool antialias = true;    // the still picture gathers samples (a screenshot's, as a headless render's, does not)
    std::uint64_t loads = 0;  // the caller counts the renderer's loads of the show here

    // The view of `show` in `pixels` of the window's framebuffer, drawn again into the kept
    // picture (at this frame's render scale) when `settings` (its view mode, exposure and air;
    // size and origin are set here), the spots or the camera changed since it was drawn. Whether
    // it was drawn; a renderer's failure is its message. Else, still and not complete, it adds an
    // anti-aliasing sample unless `may_sample` is false (another view's picture is gathering
    // them: the renderer keeps one sum) or the user's last input (`last_input`) is too recent.
    Result<bool> draw(gl::Renderer& renderer, const Show& show, std::span<const Spot> spots, const Camera& camera,
                      gl::FrameSettings settings, const PixelRect& pixels, RenderScale::Time now,
                      std::optional<RenderScale::Time> last_input = std::nullopt, bool may_sample = true);
    // Whether the picture is still gathering samples (it will be drawn again with nothing changed).
    bool sampling() const { return status_.samples < wanted_; }
    // The kept picture into `framebuffer` (the window's canvas) at `pixels` (brought up to its size).
    void present(const PixelRect& pixels, GLuint framebuffer) const;
    // The frame took `ms` from its start to its swap: for the render scale, when it drew the view.
    void frame_took(double ms);

    const ViewStatus& status() const { return status_; }
    // The picture's pixels per view pixel (the scale it was drawn at, per axis): for reading the
    // renderer's scene target at a view pixel.
    glm::vec2 picture_scale() const;

private:
    RenderScale scale_;
    std::optional<ViewKey> drawn_;  // what the picture shows
    std::optional<ViewKey> last_;   // what the last frame would have shown (for the motion)
    std::optional<gl::OffscreenTarget> picture_;
    ViewStatus status_;
    int wanted_ = 1;  // the samples the picture should hold (still_samples)
};

}  // namespace previs::app
