// A fixture type's own body, as a GDTF's models and geometry tree give it: the base, the yoke that
// pan turns and the head that tilt turns, each a mesh in its own part's frame (metres, the fixture
// frame of DESIGN.md: hung, the beam along the head's -Z at pan = tilt = 0). Types without one
// are drawn with the simple body (FixtureType::body_size).
#pragma once

#include <glm/glm.hpp>
#include <memory>

#include "previs/core/mesh.hpp"

namespace previs {

struct FixtureModel {
    Mesh base;                     // in the base's frame: its origin is the fixture's mount point
    Mesh yoke;                     // in the yoke's frame; pan turns it about its own +Z
    Mesh head;                     // in the head's frame; tilt turns it about its own +X
    glm::mat4 yoke_in_base{1.0f};  // the yoke's frame at pan 0, in the base's
    glm::mat4 head_in_yoke{1.0f};  // the head's frame at tilt 0, in the yoke's
    glm::mat4 beam_in_head{1.0f};  // the lens, where the beam leaves along its -Z, in the head's
    float lens_radius = 0.05f;     // metres: the glowing disc drawn at the lens

    // Where the head's frame is at pan = tilt = 0, in the base's: the pivot pan and tilt turn about,
    // where Fixture::position puts the fixture.
    glm::vec3 pivot_in_base() const { return glm::vec3((yoke_in_base * head_in_yoke)[3]); }
    // Where the beam leaves, in the head's frame: Spot::position, the light's origin.
    glm::vec3 lens_in_head() const { return glm::vec3(beam_in_head[3]); }

    bool operator==(const FixtureModel&) const = default;
};

// The world transforms of a model's parts for a fixture whose pivot is at `pivot`, turned by its
// mounting (Euler XYZ, as head_transform) and its pan and tilt.
struct ModelPose {
    glm::mat4 base{1.0f};
    glm::mat4 yoke{1.0f};
    glm::mat4 head{1.0f};
};
ModelPose model_pose(const FixtureModel& model, const glm::vec3& pivot, const glm::vec3& mounting_deg, float pan_deg,
                     float tilt_deg);

// Shared and immutable, so that the rig's copies (the undo history, a frame's snapshot) do not
// copy meshes; equal when the models are.
struct SharedFixtureModel {
    std::shared_ptr<const FixtureModel> model;

    explicit operator bool() const { return model != nullptr; }
    const FixtureModel& operator*() const { return *model; }
    const FixtureModel* operator->() const { return model.get(); }
    bool operator==(const SharedFixtureModel& o) const {
        return model == o.model || (model && o.model && *model == *o.model);
    }
};

}  // namespace previs
