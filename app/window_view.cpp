#include "window_view.hpp"

#include <epoxy/gl.h>

#include <algorithm>
#include <cmath>

namespace previs::app {

namespace {

ViewKey key_for(std::span<const Spot> spots, const Camera& camera, const gl::FrameSettings& settings, const Show& show,
                const PixelRect& pixels, std::uint64_t loads) {
    return {.spots = {spots.begin(), spots.end()},
            .air = settings.atmosphere,
            .camera = camera,
            .origin = pixels.origin,
            .size = pixels.size,
            .render_size = pixels.size,
            .mode = int(settings.view),
            .debug_spot = settings.debug_spot,
            .exposure_ev100 = settings.exposure_ev100.value_or(show.exposure_ev100),
            .loads = loads};
}

}  // namespace

Result<bool> WindowView::draw(gl::Renderer& renderer, const Show& show, std::span<const Spot> spots,
                              const Camera& camera, gl::FrameSettings settings, const PixelRect& pixels,
                              RenderScale::Time now, std::optional<RenderScale::Time> last_input, bool may_sample) {
    status_.drawn = false;
    ViewKey key = key_for(spots, camera, settings, show, pixels, loads);
    const bool moving = last_ && view_moved(*last_, key);
    status_.moving = moving;
    const float scale = scale_.scale(quality, moving, now);
    key.render_size = glm::max(glm::ivec2(glm::round(glm::vec2(pixels.size) * scale)), glm::ivec2(1));
    const bool changed = view_changed(drawn_, key);
    // Samples gather on the full-resolution still picture only.
    wanted_ = antialias && scale == 1.0f ? still_samples(quality, scale_.settled(now)) : 1;
    const bool sample =
        wanted_ > 1 && (changed || (may_sample && add_still_sample(status_.samples, wanted_, last_input, now)));
    if (changed || sample) {
        if (!picture_ || picture_->size() != key.render_size) picture_.emplace(key.render_size);
        settings.size = key.render_size;
        settings.origin = {0, 0};
        settings.air_scale = air_scale_for(scale);
        settings.shadow_share = shadow_share_for(scale);
        if (sample) {
            settings.samples = wanted_;
            settings.progressive_sample = changed ? 0 : status_.samples;
        }
        const auto drawn = renderer.render(show, spots, camera, settings, picture_->framebuffer());
        if (!drawn) {
            drawn_.reset();
            last_ = std::move(key);
            return std::unexpected(drawn.error());
        }
        status_.drawn = true;
        status_.scale = float(key.render_size.x) / float(std::max(pixels.size.x, 1));
        status_.samples = drawn->samples_in_picture;
        ++status_.draws;
        drawn_ = key;
    } else if (!moving) {
        // Still, not yet settled: the maps the moving frames drew coarse are made whole, a few a
        // frame, before the still frame needs them.
        renderer.refine_shadows(spots, settings, kShadowRefineTexels);
    }
    last_ = std::move(key);
    return status_.drawn;
}

void WindowView::present(const PixelRect& pixels, GLuint framebuffer) const {
    if (!picture_) return;  // the caller's scissor test holds
    const glm::ivec2 from = picture_->size(), lo = pixels.origin, hi = pixels.origin + pixels.size;
    glBlitNamedFramebuffer(picture_->framebuffer(), framebuffer, 0, 0, from.x, from.y, lo.x, lo.y, hi.x, hi.y,
                           GL_COLOR_BUFFER_BIT, from == pixels.size ? GL_NEAREST : GL_LINEAR);
}

void WindowView::frame_took(double ms) {
    if (!status_.drawn) return;
    status_.frame_ms = float(ms);
    scale_.drawn(status_.scale, ms);
}

glm::vec2 WindowView::picture_scale() const {
    if (!drawn_ || drawn_->size.x <= 0 || drawn_->size.y <= 0) return glm::vec2(1.0f);
    return glm::vec2(drawn_->render_size) / glm::vec2(drawn_->size);
}

}  // namespace previs::app
