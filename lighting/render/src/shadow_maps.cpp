#include "previs/render/shadow_maps.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/type_ptr.hpp>

#include "previs/core/projector.hpp"
#include "shader_locations.hpp"

namespace previs::gl {

int ShadowMaps::size_for(std::size_t shadowed_count) {
    if (shadowed_count <= 32) return 1024;
    if (shadowed_count <= 128) return 512;
    return 256;
}

// A zero matrix never matches a projector: the layer is drawn before it is read.
void ShadowMaps::invalidate() { std::fill(drawn_.begin(), drawn_.end(), glm::mat4(0.0f)); }

int ShadowMaps::update(std::vector<SpotGpu>& spots, const VenueGeometry& venue, GLuint depth_program,
                       std::size_t max_maps, float share, std::size_t texels) {
    max_maps = std::min(max_maps, kMaxShadowMaps);
    std::vector<std::size_t> shadowed;  // the spots that get a map this frame, in rig order
    for (std::size_t i = 0; i < spots.size() && shadowed.size() < max_maps; ++i)
        if (lights(spots[i])) shadowed.push_back(i);
    for (SpotGpu& s : spots) s.frame.z = -1.0f;
    // A blackout keeps what is there: the maps wait for the spots to light again.
    coarse_ = 0;
    if (shadowed.empty()) return 0;

    // A spot that left the rig gives its layer back (a new spot at its index is matched by its
    // projector, as any spot is).
    layer_of_.resize(spots.size(), -1);
    for (int& owner : owner_)
        if (owner >= int(spots.size())) owner = -1;

    const int size = size_for(shadowed.size());
    if (size != size_ || shadowed.size() > owner_.size()) {
        // The first array has as many layers as are needed; a larger one at least twice the
        // layers, so that a rig lit a few spots at a time does not allocate every frame.
        const std::size_t grown =
            owner_.empty() || size != size_ ? shadowed.size() : std::max(shadowed.size(), 2 * owner_.size());
        const auto layers = GLsizei(std::clamp<std::size_t>(grown, std::min<std::size_t>(8, max_maps), max_maps));
        size_ = size;
        array_ = create_texture(GL_TEXTURE_2D_ARRAY);
        glTextureStorage3D(array_.id(), 1, GL_DEPTH_COMPONENT32F, size_, size_, std::max(layers, GLsizei(1)));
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
        owner_.assign(std::size_t(std::max(layers, GLsizei(1))), -1);
        drawn_.assign(owner_.size(), glm::mat4(0.0f));
        drawn_side_.assign(owner_.size(), 0);
        std::fill(layer_of_.begin(), layer_of_.end(), -1);
    }

    // Layers for the spots that have none: first those no spot holds, then those of spots
    // without a map this frame (dark, or past max_maps), lowest layer first.
    std::vector<bool> wanted(spots.size(), false);
    for (const std::size_t i : shadowed) wanted[i] = true;
    std::vector<int> free;
    for (int layer = 0; layer < int(owner_.size()); ++layer)
        if (owner_[layer] < 0) free.push_back(layer);
    for (int layer = 0; layer < int(owner_.size()); ++layer)
        if (owner_[layer] >= 0 && !wanted[std::size_t(owner_[layer])]) free.push_back(layer);
    std::size_t next_free = 0;
    for (const std::size_t i : shadowed) {
        if (layer_of_[i] >= 0) continue;
        const int layer = free[next_free++];  // there are as many layers as max_maps spots need
        if (owner_[layer] >= 0) layer_of_[std::size_t(owner_[layer])] = -1;
        owner_[layer] = int(i);
        layer_of_[i] = layer;
        drawn_[layer] = glm::mat4(0.0f);
    }

    // The texels across a map drawn at `share`: at least 16, and the whole layer at 1.
    const int side = !(share < 1.0f)
                         ? size_
                         : std::clamp(int(std::ceil(float(size_) * std::max(share, 0.0f))), std::min(16, size_), size_);
    int rendered = 0;
    for (const std::size_t i : shadowed) {
        const int layer = layer_of_[i];
        spots[i].frame.z = float(layer);
        const bool current = drawn_[layer] == spots[i].view_projection;
        const std::size_t cost = std::size_t(side) * std::size_t(side);
        if ((!current || drawn_side_[layer] < side) && cost <= texels) {
            draw_layer(layer, spots[i], venue, depth_program, side, rendered == 0);
            drawn_[layer] = spots[i].view_projection;
            drawn_side_[layer] = side;
            texels -= cost;
            ++rendered;
        }
        coarse_ += drawn_side_[layer] < size_;
        spots[i].shadow_map =
            glm::vec4(float(drawn_side_[layer]) / float(size_), float(drawn_side_[layer]), 0.0f, 0.0f);
    }
    if (rendered > 0) {
        glDisable(GL_POLYGON_OFFSET_FILL);
        glDisable(GL_SCISSOR_TEST);
        glClipControl(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);  // the default, for the other passes
    }
    return rendered;
}

void ShadowMaps::draw_layer(int layer, const SpotGpu& spot, const VenueGeometry& venue, GLuint depth_program, int side,
                            bool first) {
    if (first) {
        glUseProgram(depth_program);
        // Reversed depth (reversed_depth): a float resolves the same share of the distance
        // everywhere, so neither the rounding nor the bias grows with the distance.
        glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_GREATER);
        glDepthMask(GL_TRUE);
        glDisable(GL_CULL_FACE);
        glDisable(GL_BLEND);
        glEnable(GL_SCISSOR_TEST);  // the clear too: a coarse map fills a corner of its layer
        // The map holds the surfaces' true depths, but for a few units of rounding: the
        // receivers lift their lookups off their surfaces against acne (surface_visibility in
        // spot_light.glsl), so an occluder's foot shadows the floor right up to it. The units
        // are relative to each primitive's depth in a float buffer.
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(0.0f, -16.0f);
    }
    glViewport(0, 0, side, side);
    glScissor(0, 0, side, side);
    glNamedFramebufferTextureLayer(framebuffer_.id(), GL_DEPTH_ATTACHMENT, array_.id(), 0, layer);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
    const float clear_depth = 0.0f;
    glClearNamedFramebufferfv(framebuffer_.id(), GL_DEPTH, 0, &clear_depth);
    const glm::mat4 view_projection = reversed_depth(spot.view_projection, spot.cone_cull.w);
    glProgramUniformMatrix4fv(depth_program, scene_loc::view_projection, 1, GL_FALSE, glm::value_ptr(view_projection));
    venue.draw(depth_program, false);
}

}  // namespace previs::gl
