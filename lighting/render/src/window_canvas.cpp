#include "previs/render/window_canvas.hpp"

#include <epoxy/gl.h>

namespace previs::gl {

bool WindowCanvas::begin(glm::ivec2 size) {
    const bool fresh = !target_ || target_->size() != size;
    if (fresh) target_.emplace(size);
    glBindFramebuffer(GL_FRAMEBUFFER, target_->framebuffer());
    glViewport(0, 0, size.x, size.y);
    return fresh;
}

void WindowCanvas::show() const {
    if (!target_) return;
    const glm::ivec2 size = target_->size();
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_FRAMEBUFFER_SRGB);  // the canvas holds display values: copied as they are
    glBlitNamedFramebuffer(target_->framebuffer(), 0, 0, 0, size.x, size.y, 0, 0, size.x, size.y, GL_COLOR_BUFFER_BIT,
                           GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace previs::gl
