// A spot as a projector camera (shared/gobo-projection.md): the head's pose gives the view, the
// beam angle and the gobo's aspect give the projection, the venue's bounds give near and far.
// Everything the shader needs per spot is computed here, on the CPU, and tested as plain math.
#pragma once

#include <glm/glm.hpp>

#include "previs/core/bounds.hpp"
#include "previs/core/spot.hpp"

namespace previs {

// The head's world transform (rigid). Local -Z is the beam, local +Y the gobo image's up.
glm::mat4 head_transform(const glm::vec3& position, const glm::vec3& mounting_deg, float pan_deg, float tilt_deg);
// A spot's beam frame: its head's, turned by the spot's beam_turn (a cell's own direction).
glm::mat4 head_transform(const Spot& s);

struct ClipRange {
    float near = 0.01f;
    float far = 100.0f;
};

// Near and far for a camera at `eye` looking along unit `forward` such that every point of
// `bounds` lies in front of far; near is as far out as the bounds allow, but never closer
// than far / 2000 (the lens itself usually sits inside the bounds).
ClipRange clip_range(const glm::vec3& eye, const glm::vec3& forward, const Aabb& bounds);

struct Projector {
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};
    glm::mat4 view_projection{1.0f};
    glm::vec3 position{0.0f};
    glm::vec3 direction{0.0f, 0.0f, -1.0f};  // beam axis, unit
    glm::vec3 up{0.0f, 1.0f, 0.0f};          // gobo up, unit
    ClipRange range;
};

// The projector frustum's full (vertical) angle: twice the beam profile's cutoff, at most
// kMaxFrustumDeg (photometry.hpp). The gobo image fills it.
float frustum_angle_deg(const Spot& spot);

// `aspect` = gobo width / height; the frustum is frustum_angle_deg(spot), or `frustum_deg`.
Projector make_projector(const Spot& spot, float aspect, const Aabb& bounds);
Projector make_projector(const Spot& spot, float frustum_deg, float aspect, const Aabb& bounds);

// `view_projection` with reversed depth, for the shadow maps: clip z = `near`, so that depth =
// near / distance along the axis, 1 at the near plane falling towards 0 at infinity (with
// glClipControl's zero-to-one depth); x, y and w are unchanged. A float then resolves the same
// share of the distance everywhere (about 1e-7), where OpenGL's depth from a near plane a
// centimetre out resolves about a millimetre at 12 m and rounds off several.
glm::mat4 reversed_depth(const glm::mat4& view_projection, float near);

}  // namespace previs
