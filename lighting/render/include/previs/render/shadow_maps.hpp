// One depth map per lit spot, rendered with the spot's own projector matrices (depth reversed:
// reversed_depth) into a layer of a float depth texture array, for at most kMaxShadowMaps spots:
// the first lit ones in rig order (a pure function of the frame, so a still is the same whatever
// came before it); a lit spot past them lights without a shadow. A layer is re-rendered only when
// its projector (pose, zoom) changes or the venue does: static looks cost nothing after their
// first frame. A spot keeps its layer while it is dark (a blackout draws none) unless a spot that
// lights needs it and no layer is free. While the window's view moves, a spot whose projector
// changed is drawn into a corner of its layer, a share of its side (FrameSettings::shadow_share:
// grandMA3's "light scale"), since re-drawing the maps of moving heads at full size is most of a
// fade's frame; a frame at a larger share draws such a map again at that share.
#pragma once

#include <cstddef>
#include <limits>
#include <glm/glm.hpp>
#include <vector>

#include "previs/render/gl_object.hpp"
#include "previs/render/spot_buffer.hpp"
#include "previs/render/venue_geometry.hpp"

namespace previs::gl {

// The most spots with a shadow map in one frame: 1,024 layers of 256 x 256 floats are 256 MiB,
// and GL 4.5 guarantees 2,048 layers.
inline constexpr std::size_t kMaxShadowMaps = 1024;

class ShadowMaps {
public:
    // Brings the maps of the first `max_maps` (at most kMaxShadowMaps) lit spots up to date, those
    // whose projector changed at `share` (0 to 1) of the layer's side, those drawn coarser than
    // `share` before at `share`, and sets each spot's frame.z to its layer, or -1, and its
    // shadow_map to the share and texels its map has; returns how many layers were re-rendered.
    // `depth_program` is scene.vert + depth.frag. At most `texels` are drawn (maps past them are
    // left as they are: for refining coarse maps a few a frame, Renderer::refine_shadows).
    int update(std::vector<SpotGpu>& spots, const VenueGeometry& venue, GLuint depth_program,
               std::size_t max_maps = kMaxShadowMaps, float share = 1.0f,
               std::size_t texels = std::numeric_limits<std::size_t>::max());
    // How many of the lit spots' maps the last update left coarser than their layer's side.
    int coarse_maps() const { return coarse_; }
    void invalidate();
    GLuint texture() const { return array_.id(); }
    int size() const { return size_; }

    // Resolution per layer for this many spots with a map: finer for few, coarser for many
    // (their beams are narrower).
    static int size_for(std::size_t shadowed_count);

private:
    // Draws `spot`'s map into `layer`, `side` texels across from its corner; `first` sets the
    // pass's state up.
    void draw_layer(int layer, const SpotGpu& spot, const VenueGeometry& venue, GLuint depth_program, int side,
                    bool first);

    Texture array_;
    Framebuffer framebuffer_;
    int size_ = 0;
    std::vector<int> layer_of_;     // by spot: the layer holding its map, -1 none
    std::vector<int> owner_;        // by layer: the spot whose map it holds, -1 none
    std::vector<glm::mat4> drawn_;  // by layer: the projector it was last rendered with
    std::vector<int> drawn_side_;   // by layer: the texels across it was rendered with
    int coarse_ = 0;
};

}  // namespace previs::gl
