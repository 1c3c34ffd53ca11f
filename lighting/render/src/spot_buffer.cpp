#include "previs/render/spot_buffer.hpp"

#include <algorithm>
#include <cmath>

#include "previs/core/photometry.hpp"
#include "previs/core/projector.hpp"
#include "previs/core/units.hpp"

namespace previs::gl {

SpotGpu pack_spot(const Spot& spot, float aspect, const Aabb& bounds) {
    const SpotOptics& o = spot.optics;
    // A prism spreads copies of the gobo around the axis: widen the projector so that its frustum
    // holds them all (the shader scales its uv back to the gobo's), and the profile with it, by the
    // same factor on the tangent of each angle, so that the copies keep the gobo's own light.
    const float spread = o.prism_facets > 1 ? 1.0f + 2.0f * kPrismOffset : 1.0f;
    const auto widen = [&](float deg) {
        return std::min(179.0f, 2.0f * degrees(std::atan(spread * std::tan(radians(deg) * 0.5f))));
    };
    const float frustum = widen(frustum_angle_deg(spot));
    const BeamProfile profile = beam_profile({widen(spot.beam_angle_deg), widen(spot.field_angle_deg)});
    const Projector p = make_projector(spot, frustum, aspect, bounds);
    const float half = radians(frustum) * 0.5f;
    const float r1 = radians(o.gobo_rotation_deg), r2 = radians(o.gobo2_rotation_deg);
    return SpotGpu{
        .view_projection = p.view_projection,
        .position_intensity = glm::vec4(p.position, spot.candela * spot.intensity),
        .direction_inv_scale = glm::vec4(p.direction, float(profile.inv_scale)),
        .color_exponent = glm::vec4(spot.color, float(profile.exponent)),
        // Nothing is lit beyond the frustum's half-angle (the profile's cutoff where the frustum
        // is not held to kMaxFrustumDeg) or the far plane; the near plane scales the shadow maps'
        // depth (reversed_depth).
        .cone_cull = glm::vec4(std::cos(half), std::sin(half), p.range.far, p.range.near),
        .gobo_rotation = glm::vec4(std::cos(r1), std::sin(r1), std::cos(r2), std::sin(r2)),
        // Blur as a mip bias: 0..1 maps to up to 5 levels (a 512 gobo down to 16 texels).
        .optics = glm::vec4(radians(o.prism_rotation_deg), kPrismOffset, 0.5f * o.iris, 5.0f * o.blur),
        // No shadow map until ShadowMaps gives it one.
        .frame = glm::vec4(spread, aspect, -1.0f, float(profile.floor_gain)),
        .gobo = glm::ivec4(int(spot.gobo_index), o.gobo2 ? int(*o.gobo2) : -1, o.prism_facets > 1 ? o.prism_facets : 1,
                           o.prism_linear ? 1 : 0),
        .shadow_map = glm::vec4(1.0f, 0.0f, 0.0f, 0.0f),
    };
}

}  // namespace previs::gl
