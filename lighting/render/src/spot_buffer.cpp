#include "previs/render/spot_buffer.hpp"

#include <cmath>

#include "previs/core/projector.hpp"
#include "previs/core/units.hpp"

namespace previs::gl {

SpotGpu pack_spot(const Spot& spot, float aspect, const Aabb& bounds) {
    const SpotOptics& o = spot.optics;
    // A prism spreads copies of the gobo around the axis: widen the projector (and the cone) so
    // that its frustum holds them all, and let the shader scale its uv back to the gobo's.
    const float spread = o.prism_facets > 1 ? 1.0f + 2.0f * kPrismOffset : 1.0f;
    Spot wide = spot;
    wide.beam_angle_deg =
        std::min(179.0f, 2.0f * degrees(std::atan(spread * std::tan(radians(spot.beam_angle_deg) * 0.5f))));
    const Projector p = make_projector(wide, aspect, bounds);
    // The soft edge belongs to the gobo's own cone, so it keeps its width in degrees.
    const float softness = spot.edge_softness * spot.beam_angle_deg / wide.beam_angle_deg;
    const ConeConstants cone = cone_constants(wide.beam_angle_deg, softness);
    const float half = radians(wide.beam_angle_deg) * 0.5f;
    const float r1 = radians(o.gobo_rotation_deg), r2 = radians(o.gobo2_rotation_deg);
    return SpotGpu{
        .view_projection = p.view_projection,
        .position_intensity = glm::vec4(p.position, spot.candela * spot.intensity),
        .direction_cone_scale = glm::vec4(p.direction, cone.scale),
        .color_cone_offset = glm::vec4(spot.color, cone.offset),
        // Nothing is lit beyond the cone's outer half-angle or the far plane; the near plane
        // scales the shadow maps' depth (reversed_depth).
        .cone_cull = glm::vec4(std::cos(half), std::sin(half), p.range.far, p.range.near),
        .gobo_rotation = glm::vec4(std::cos(r1), std::sin(r1), std::cos(r2), std::sin(r2)),
        // Blur as a mip bias: 0..1 maps to up to 5 levels (a 512 gobo down to 16 texels).
        .optics = glm::vec4(radians(o.prism_rotation_deg), kPrismOffset, 0.5f * o.iris, 5.0f * o.blur),
        .frame = glm::vec4(spread, aspect, -1.0f, 0.0f),  // no shadow map until ShadowMaps gives it one
        .gobo = glm::ivec4(int(spot.gobo_index), o.gobo2 ? int(*o.gobo2) : -1, o.prism_facets > 1 ? o.prism_facets : 1,
                           o.prism_linear ? 1 : 0),
    };
}

}  // namespace previs::gl
