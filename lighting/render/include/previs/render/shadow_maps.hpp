// One depth map per spot, rendered with the spot's own projector matrices (depth reversed:
// reversed_depth) into a layer of a float depth texture array. A layer is re-rendered only when
// its projector (pose, zoom) changes or the venue does: static looks cost nothing after their
// first frame. A dark spot's layer is drawn only once the spot lights (a blackout draws none).
#pragma once

#include <glm/glm.hpp>
#include <vector>

#include "previs/render/gl_object.hpp"
#include "previs/render/spot_buffer.hpp"
#include "previs/render/venue_geometry.hpp"

namespace previs::gl {

class ShadowMaps {
public:
    // Brings every lit spot's layer up to date; returns how many were re-rendered. `depth_program` is
    // scene.vert + depth.frag.
    int update(const std::vector<SpotGpu>& spots, const VenueGeometry& venue, GLuint depth_program);
    void invalidate() { drawn_.clear(); }
    GLuint texture() const { return array_.id(); }
    int size() const { return size_; }

    // Resolution per layer: finer for few spots, coarser for many (their beams are narrower).
    static int size_for(std::size_t spot_count);

private:
    Texture array_;
    Framebuffer framebuffer_;
    int size_ = 0;
    int layers_ = 0;
    std::vector<glm::mat4> drawn_;  // the projector each layer was last rendered with
};

}  // namespace previs::gl
