#include "previs/render/shadow_maps.hpp"

#include <algorithm>
#include <glm/gtc/type_ptr.hpp>

#include "previs/core/projector.hpp"
#include "shader_locations.hpp"

namespace previs::gl {

int ShadowMaps::size_for(std::size_t spot_count) {
    if (spot_count <= 32) return 1024;
    if (spot_count <= 128) return 512;
    return 256;
}

int ShadowMaps::update(const std::vector<SpotGpu>& spots, const VenueGeometry& venue, GLuint depth_program) {
    const int size = size_for(spots.size());
    const int layers = std::max<int>(int(spots.size()), 1);
    if (size != size_ || layers > layers_) {
        size_ = size;
        layers_ = std::max(layers, 8);
        array_ = create_texture(GL_TEXTURE_2D_ARRAY);
        glTextureStorage3D(array_.id(), 1, GL_DEPTH_COMPONENT32F, size_, size_, layers_);
        glTextureParameteri(array_.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTextureParameteri(array_.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        // Outside the map nothing is shadowed (the frustum test decides there).
        glTextureParameteri(array_.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
        glTextureParameteri(array_.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
        const float far[4] = {0, 0, 0, 0};  // reversed depth: 0 is infinitely far
        glTextureParameterfv(array_.id(), GL_TEXTURE_BORDER_COLOR, far);
        glTextureParameteri(array_.id(), GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
        glTextureParameteri(array_.id(), GL_TEXTURE_COMPARE_FUNC, GL_GEQUAL);
        framebuffer_ = create_framebuffer();
        glNamedFramebufferDrawBuffer(framebuffer_.id(), GL_NONE);
        drawn_.clear();
    }
    drawn_.resize(spots.size(), glm::mat4(0.0f));  // a zero matrix never matches a projector

    int rendered = 0;
    for (std::size_t i = 0; i < spots.size(); ++i) {
        // A dark spot's layer waits until the spot lights (nothing samples it: the tile culling
        // leaves dark spots out), and what drawn_ says the layer holds stays true meanwhile.
        if (!lights(spots[i]) || drawn_[i] == spots[i].view_projection) continue;
        if (rendered == 0) {
            glUseProgram(depth_program);
            // Reversed depth (reversed_depth): a float resolves the same share of the distance
            // everywhere, so neither the rounding nor the bias grows with the distance.
            glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
            glEnable(GL_DEPTH_TEST);
            glDepthFunc(GL_GREATER);
            glDepthMask(GL_TRUE);
            glDisable(GL_CULL_FACE);
            glDisable(GL_BLEND);
            glDisable(GL_SCISSOR_TEST);
            // Slope-scaled bias against acne, away from the lens (towards 0): scene.frag's
            // 2 x 2 comparison filter reads texels up to one away in x and in y, where a
            // plane's depth differs by up to twice its steepest slope. The units are relative
            // to each primitive's depth in a float buffer.
            glEnable(GL_POLYGON_OFFSET_FILL);
            glPolygonOffset(-2.0f, -16.0f);
            glViewport(0, 0, size_, size_);
        }
        glNamedFramebufferTextureLayer(framebuffer_.id(), GL_DEPTH_ATTACHMENT, array_.id(), 0, GLint(i));
        glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
        const float clear_depth = 0.0f;
        glClearNamedFramebufferfv(framebuffer_.id(), GL_DEPTH, 0, &clear_depth);
        const glm::mat4 view_projection = reversed_depth(spots[i].view_projection, spots[i].cone_cull.w);
        glProgramUniformMatrix4fv(depth_program, scene_loc::view_projection, 1, GL_FALSE,
                                  glm::value_ptr(view_projection));
        venue.draw(depth_program, false);
        drawn_[i] = spots[i].view_projection;
        ++rendered;
    }
    if (rendered > 0) {
        glDisable(GL_POLYGON_OFFSET_FILL);
        glClipControl(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);  // the default, for the other passes
    }
    return rendered;
}

}  // namespace previs::gl
