#include "previs/core/projector.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <numbers>

#include "previs/core/photometry.hpp"

namespace previs {

namespace {

// In double precision: the matrices are composed from several rotations and a translation of a
// few metres, and float rounding would show in the gobo coordinates at the 1e-5 level.
glm::dmat4 head_transform_d(const glm::vec3& position, const glm::vec3& mounting_deg, float pan_deg, float tilt_deg) {
    glm::dmat4 m(1.0);
    m = glm::translate(m, glm::dvec3(position));
    m = glm::rotate(m, glm::radians(double(mounting_deg.z)), glm::dvec3(0, 0, 1));
    m = glm::rotate(m, glm::radians(double(mounting_deg.y)), glm::dvec3(0, 1, 0));
    m = glm::rotate(m, glm::radians(double(mounting_deg.x)), glm::dvec3(1, 0, 0));
    m = glm::rotate(m, glm::radians(double(pan_deg)), glm::dvec3(0, 0, 1));
    return glm::rotate(m, glm::radians(double(tilt_deg)), glm::dvec3(1, 0, 0));
}

}  // namespace

glm::mat4 head_transform(const glm::vec3& position, const glm::vec3& mounting_deg, float pan_deg, float tilt_deg) {
    return glm::mat4(head_transform_d(position, mounting_deg, pan_deg, tilt_deg));
}

namespace {
glm::dmat4 spot_frame_d(const Spot& s) {
    return head_transform_d(s.position, s.mounting_deg, s.pan_deg, s.tilt_deg) * glm::dmat4(glm::dmat3(s.beam_turn));
}
}  // namespace

glm::mat4 head_transform(const Spot& s) { return glm::mat4(spot_frame_d(s)); }

ClipRange clip_range(const glm::vec3& eye, const glm::vec3& forward, const Aabb& bounds) {
    if (bounds.empty()) return {};
    float nearest = std::numeric_limits<float>::max();
    float farthest = std::numeric_limits<float>::lowest();
    for (int i = 0; i < 8; ++i) {
        glm::vec3 corner{(i & 1) ? bounds.max.x : bounds.min.x, (i & 2) ? bounds.max.y : bounds.min.y,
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

float frustum_angle_deg(const Spot& spot) {
    const BeamProfile profile = beam_profile({spot.beam_angle_deg, spot.field_angle_deg});
    return float(2.0 * frustum_half_angle_rad(profile) * 180.0 / std::numbers::pi);
}

Projector make_projector(const Spot& spot, float aspect, const Aabb& bounds) {
    return make_projector(spot, frustum_angle_deg(spot), aspect, bounds);
}

Projector make_projector(const Spot& spot, float frustum_deg, float aspect, const Aabb& bounds) {
    assert(frustum_deg > 0.0f && frustum_deg < 180.0f);
    assert(aspect > 0.0f);
    const glm::dmat4 head = spot_frame_d(spot);
    Projector p;
    p.position = glm::vec3(head[3]);
    p.direction = glm::vec3(-glm::normalize(glm::dvec3(head[2])));
    p.up = glm::vec3(glm::normalize(glm::dvec3(head[1])));
    p.range = clip_range(p.position, p.direction, bounds);
    const glm::dmat4 view = glm::inverse(head);
    const glm::dmat4 projection =
        glm::perspective(glm::radians(double(frustum_deg)), double(aspect), double(p.range.near), double(p.range.far));
    p.view = glm::mat4(view);
    p.projection = glm::mat4(projection);
    p.view_projection = glm::mat4(projection * view);
    return p;
}

glm::mat4 reversed_depth(const glm::mat4& view_projection, float near) {
    glm::mat4 m = view_projection;
    for (int column = 0; column < 4; ++column) m[column][2] = column == 3 ? near : 0.0f;  // row z
    return m;
}

}  // namespace previs
