// The moving heads themselves: base, yoke and head drawn as simple shapes that follow pan and
// tilt, with the lens glowing with the light it sends towards the camera; a fixture without a lens (a hazer) as a box;
// a type with its own model (GDTF) as its meshes, turned about the model's axes.
// They take part in the scene pass only, first, on the venue's prepass depths: they cast no
// shadows, so that a moving head never invalidates the cached maps, and the culling does not
// need them (their own program lights them).
#pragma once

#include <array>
#include <memory>
#include <span>
#include <vector>

#include "previs/core/body_detail.hpp"
#include "previs/core/result.hpp"
#include "previs/core/spot.hpp"
#include "previs/render/gl_object.hpp"

namespace previs::gl {

class FixtureBodies {
public:
    static Result<FixtureBodies> create();

    // Draws every spot's body that `view_projection` can see into the bound framebuffer (depth
    // test on), each head's cylinder with as many sides as its size on screen needs
    // (body_detail.hpp): one instanced draw for the boxes, one per level of detail in use. Each
    // lens glows with the luminance the beam gives it towards `eye` (lens_luminance).
    void draw(std::span<const Spot> spots, const glm::mat4& view_projection, const glm::vec3& eye,
              int viewport_height_px, float house_lux);

    // One part of one body; must match the instanced attributes of shaders/body.vert.
    struct Instance {
        glm::mat4 model;
        glm::vec4 emission;
        bool operator==(const Instance&) const = default;
    };

private:
    FixtureBodies() = default;

    struct Part {
        GLsizei index_count;
        std::size_t first_index;
        GLint base_vertex;
    };
    Program program_;
    VertexArray vertex_array_;
    Buffer vertex_buffer_;
    Buffer index_buffer_;
    Part box_{};
    std::array<Part, kCircleSegments.size()> cylinders_{};  // one per level of detail
    Buffer instances_;
    std::size_t instance_capacity_ = 0;
    // What instances_ holds: the boxes, then the heads of each level; unchanged, not uploaded again.
    std::vector<Instance> uploaded_;
    // This frame's, kept between frames so that their memory is not allocated (and faulted in)
    // again for every frame.
    std::vector<Instance> frame_;
    std::array<std::vector<Instance>, kCircleSegments.size()> heads_;

    // Types' own models: their meshes in buffers of their own, uploaded when a frame shows a
    // model they lack (held, so that no other model takes a held one's address).
    struct UploadedModel {
        std::shared_ptr<const FixtureModel> model;
        std::array<Part, 3> parts;  // base, yoke, head
        std::array<std::vector<Instance>, 3> instances;
    };
    void upload_models(std::vector<std::shared_ptr<const FixtureModel>> models);
    std::vector<UploadedModel> models_;
    VertexArray model_vertex_array_;
    Buffer model_vertex_buffer_;
    Buffer model_index_buffer_;
};

}  // namespace previs::gl
