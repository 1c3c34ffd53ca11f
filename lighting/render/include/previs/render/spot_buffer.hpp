// The per-spot record the scene shader reads from its storage buffer. Every constant is
// computed here on the CPU (projector matrix, the beam profile's constants, photometry.hpp,
// on-axis intensity), so that the shader does a matrix product and evaluates the profile. Must match `struct Spot` in shaders/spot_light.glsl.
#pragma once

#include <cstddef>
#include <glm/glm.hpp>

#include "previs/core/bounds.hpp"
#include "previs/core/spot.hpp"

namespace previs::gl {

struct SpotGpu {
    glm::mat4 view_projection;
    glm::vec4 position_intensity;   // xyz m, w cd
    glm::vec4 direction_inv_scale;  // xyz unit, w the profile's 1 / s (per radian)
    glm::vec4 color_exponent;       // rgb linear, w the profile's exponent p
    glm::vec4 cone_cull;            // x cos(half-angle), y sin(half-angle), z far plane (m),
                                    // w near plane (m)
    glm::vec4 gobo_rotation;        // cos and sin of the first gobo's turn, then the second's
    glm::vec4 optics;               // x prism turn (rad), y prism offset (gobo heights),
                                    // z iris radius (gobo heights), w blur (mip levels)
    glm::vec4 frame;                // x projector uv -> gobo uv scale (the frustum is wider
                                    // than the gobo where a prism spreads it), y gobo aspect,
                                    // z its shadow map's layer or -1 (ShadowMaps::update),
                                    // w the profile's floor gain 1 / (1 - e)
    glm::ivec4 gobo;                // x layer, y second gobo's layer or -1, z prism facets,
                                    // w 1 for a linear prism
    glm::vec4 shadow_map;           // x the share of its layer's side the map fills (less than
                                    // 1 for a moving spot's while the window moves:
                                    // FrameSettings::shadow_share), y the map's texels across,
                                    // zw unused (ShadowMaps::update)
};

// std430 layout of the array element, as the GLSL declares it.
static_assert(sizeof(SpotGpu) == 208);
static_assert(sizeof(SpotGpu) % 16 == 0);
static_assert(offsetof(SpotGpu, view_projection) == 0);
static_assert(offsetof(SpotGpu, position_intensity) == 64);
static_assert(offsetof(SpotGpu, direction_inv_scale) == 80);
static_assert(offsetof(SpotGpu, color_exponent) == 96);
static_assert(offsetof(SpotGpu, cone_cull) == 112);
static_assert(offsetof(SpotGpu, gobo_rotation) == 128);
static_assert(offsetof(SpotGpu, optics) == 144);
static_assert(offsetof(SpotGpu, frame) == 160);
static_assert(offsetof(SpotGpu, gobo) == 176);
static_assert(offsetof(SpotGpu, shadow_map) == 192);

// How far a prism moves each copy of the gobo from the beam's axis, in gobo heights.
inline constexpr float kPrismOffset = 0.32f;

// `aspect` is the gobo image's width / height; `bounds` the venue's.
SpotGpu pack_spot(const Spot& spot, float aspect, const Aabb& bounds);

// Whether the spot throws any light: a dark one (dimmer, luminous intensity or filter 0, as in
// a blackout) lights nothing, so it needs no shadow map and the tile culling leaves it out.
inline bool lights(const SpotGpu& spot) {
    return spot.position_intensity.w > 0.0f &&
           glm::any(glm::greaterThan(glm::vec3(spot.color_exponent), glm::vec3(0.0f)));
}

}  // namespace previs::gl
