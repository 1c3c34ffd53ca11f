#include "previs/core/projector.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "previs/core/transform.hpp"
#include "previs/core/units.hpp"

namespace previs {

glm::mat4 head_transform(const glm::vec3& position, const glm::vec3& mounting_deg, float pan_deg,
                         float tilt_deg) {
    glm::mat4 m = glm::mat4(euler_rotation(mounting_deg));
    m[3] = glm::vec4(position, 1.0f);
    m = glm::rotate(m, radians(pan_deg), glm::vec3(0, 0, 1));
    return glm::rotate(m, radians(tilt_deg), glm::vec3(1, 0, 0));
}

ClipRange clip_range(const glm::vec3& eye, const glm::vec3& forward, const Aabb& bounds) {
    if (bounds.empty()) return {};
    float nearest = std::numeric_limits<float>::max();
    float farthest = std::numeric_limits<float>::lowest();
    for (int i = 0; i < 8; ++i) {
        glm::vec3 corner{(i & 1) ? bounds.max.x : bounds.min.x,
                         (i & 2) ? bounds.max.y : bounds.min.y,
                         (i & 4) ? bounds.max.z : bounds.min.z};
        float depth = glm::dot(corner - eye, forward);
        nearest = std::min(nearest, depth);
        farthest = std::max(farthest, depth);
    }
    ClipRange r;
    r.far = std::max(farthest * 1.01f, 0.1f);
    r.near = std::max(nearest * 0.99f, r.far / 2000.0f);
    return r;
}

Projector make_projector(const Spot& spot, float aspect, const Aabb& bounds) {
    assert(spot.beam_angle_deg > 0.0f && spot.beam_angle_deg < 180.0f);
    assert(aspect > 0.0f);
    const glm::mat4 head = head_transform(spot);
    Projector p;
    p.position = glm::vec3(head[3]);
    p.direction = -glm::normalize(glm::vec3(head[2]));
    p.up = glm::normalize(glm::vec3(head[1]));
    p.view = glm::inverse(head);
    p.range = clip_range(p.position, p.direction, bounds);
    p.projection = glm::perspective(radians(spot.beam_angle_deg), aspect, p.range.near, p.range.far);
    p.view_projection = p.projection * p.view;
    return p;
}

ConeConstants cone_constants(float beam_angle_deg, float edge_softness) {
    const float outer = radians(beam_angle_deg) * 0.5f;
    const float inner = outer * (1.0f - std::clamp(edge_softness, 0.0f, 1.0f));
    const float cos_outer = std::cos(outer);
    const float cos_inner = std::cos(inner);
    ConeConstants c;
    c.scale = 1.0f / std::max(1.0f / 1024.0f, cos_inner - cos_outer);
    c.offset = -cos_outer * c.scale;
    return c;
}

}  // namespace previs
