// Uniform locations as the shaders declare them (layout(location = N)); keep in step with
// shaders/scene.vert, scene.frag, body.vert, body.frag, cull.comp, haze.frag, accumulate.frag,
// glare_down.frag, glare_up.frag and tonemap.frag.
#pragma once

#include <epoxy/gl.h>

namespace previs::gl {

namespace scene_loc {
constexpr GLint model = 0, view_projection = 1, normal_matrix = 2, albedo = 5, roughness = 6, eye = 7, spot_count = 8,
                view = 9, debug_spot = 10, house_lux = 11, tiles_x = 12, words = 13, shadows_on = 14, extinction = 15,
                footprint = 16;
}
namespace edge_mask_loc {
constexpr GLint exposure = 0;
}
namespace recentre_loc {
constexpr GLint shift = 0;
}
namespace body_loc {
constexpr GLint view_projection = 0, albedo = 1, house_lux = 2;
}
namespace cull_loc {
constexpr GLint inverse_view_projection = 0, spot_count = 1, words = 2, tiles = 3, eye = 4, air = 5, air_every_spot = 6;
}
// haze.frag; haze_composite.frag uses the same locations for the uniforms they share, and its
// SAMPLE_SUM variant weight, edges_only and air_alone too.
namespace haze_loc {
constexpr GLint inverse_view_projection = 0, eye = 1, scale = 2, parts_x = 3, words = 4, scattering = 5, extinction = 6,
                anisotropy = 7, pixel_angle = 8, gobo_texels = 9, noise = 10, stratum = 11, step_share = 12,
                shadows_on = 14, centred = 15, air_weight = 16, weight = 17, edges_only = 18, air_alone = 19;
}
namespace accumulate_loc {
constexpr GLint weight = 0;
}
namespace output_loc {
constexpr GLint mode = 0, exposure = 1, origin = 2, look = 3, glare_gain = 4;
}
// glare_down.frag's exposure, glare_up.frag's target_texel.
namespace glare_loc {
constexpr GLint exposure = 0, target_texel = 0;
}

// Storage buffer and texture bindings.
constexpr GLuint kSpotsBinding = 0, kTileMasksBinding = 1, kAirMasksBinding = 3;
constexpr GLuint kGoboUnit = 0, kShadowUnit = 1, kDepthUnit = 0, kSceneDepthUnit = 2, kAirUnit = 0, kSpotTexelsUnit = 3,
                 kEdgesUnit = 4, kConeTexelsUnit = 1, kSurfacesUnit = 1;

}  // namespace previs::gl
