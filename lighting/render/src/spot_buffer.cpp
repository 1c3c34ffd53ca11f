#include "previs/render/spot_buffer.hpp"

#include <cmath>

#include "previs/core/projector.hpp"
#include "previs/core/units.hpp"

namespace previs::gl {

SpotGpu pack_spot(const Spot& spot, float aspect, int gobo_layer, const Aabb& bounds) {
    const Projector p = make_projector(spot, aspect, bounds);
    const ConeConstants cone = cone_constants(spot.beam_angle_deg, spot.edge_softness);
    return SpotGpu{
        .view_projection = p.view_projection,
        .position_intensity = glm::vec4(p.position, spot.candela * spot.intensity),
        .direction_cone_scale = glm::vec4(p.direction, cone.scale),
        .color_cone_offset = glm::vec4(spot.color, cone.offset),
        // Nothing is lit beyond the cone's outer half-angle or the far plane.
        .cone_cull = glm::vec4(std::cos(radians(spot.beam_angle_deg) * 0.5f),
                               std::sin(radians(spot.beam_angle_deg) * 0.5f), p.range.far, 0.0f),
        .gobo = glm::ivec4(gobo_layer, 0, 0, 0),
    };
}

}  // namespace previs::gl
