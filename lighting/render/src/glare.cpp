#include "previs/render/glare.hpp"

#include <algorithm>

#include "previs/render/program.hpp"
#include "shader_locations.hpp"

namespace previs::gl {

Result<Glare> Glare::create() {
    auto down = build_program({"fullscreen.vert", "glare_down.frag"});
    if (!down) return std::unexpected(down.error());
    auto up = build_program({"fullscreen.vert", "glare_up.frag"});
    if (!up) return std::unexpected(up.error());
    Glare g;
    g.down_ = std::move(*down);
    g.up_ = std::move(*up);
    g.linear_ = create_sampler();
    glSamplerParameteri(g.linear_.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glSamplerParameteri(g.linear_.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glSamplerParameteri(g.linear_.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glSamplerParameteri(g.linear_.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    return g;
}

void Glare::resize(glm::ivec2 size) {
    if (size == size_) return;
    size_ = size;
    levels_.clear();
    glm::ivec2 level = size;
    for (int i = 0; i < kGlareLevels; ++i) {
        level = glm::max(level / 2, glm::ivec2(1));
        Level l{create_texture(GL_TEXTURE_2D), create_framebuffer(), level};
        glTextureStorage2D(l.texture.id(), 1, GL_RGBA16F, level.x, level.y);
        // The output pass reads the finest level without the sampler.
        glTextureParameteri(l.texture.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTextureParameteri(l.texture.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTextureParameteri(l.texture.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTextureParameteri(l.texture.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        glNamedFramebufferTexture(l.framebuffer.id(), GL_COLOR_ATTACHMENT0, l.texture.id(), 0);
        levels_.push_back(std::move(l));
    }
}

void Glare::build(GLuint scene, glm::ivec2 size, float exposure, GLuint empty_vertex_array) {
    resize(size);
    glDisable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_BLEND);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glBindVertexArray(empty_vertex_array);
    glBindSampler(0, linear_.id());
    const auto draw_into = [](const Level& l) {
        glBindFramebuffer(GL_FRAMEBUFFER, l.framebuffer.id());
        glViewport(0, 0, l.size.x, l.size.y);
        glDrawArrays(GL_TRIANGLES, 0, 3);
    };
    glUseProgram(down_.id());
    for (std::size_t i = 0; i < levels_.size(); ++i) {
        glProgramUniform1f(down_.id(), glare_loc::exposure, i == 0 ? exposure : 0.0f);
        glBindTextureUnit(0, i == 0 ? scene : levels_[i - 1].texture.id());
        draw_into(levels_[i]);
    }
    glUseProgram(up_.id());
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFunc(GL_ONE, GL_ONE);
    for (std::size_t i = levels_.size() - 1; i > 0; --i) {
        const Level& target = levels_[i - 1];
        glProgramUniform2f(up_.id(), glare_loc::target_texel, 1.0f / float(target.size.x), 1.0f / float(target.size.y));
        glBindTextureUnit(0, levels_[i].texture.id());
        draw_into(target);
    }
    glDisable(GL_BLEND);
    glBindSampler(0, 0);
}

}  // namespace previs::gl
