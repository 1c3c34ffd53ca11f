// The venue's meshes on the GPU: one vertex and one index buffer for all of them, and the
// placed objects with their materials. Drawn by the depth prepass, the shadow maps and the scene.
#pragma once

#include <cstddef>
#include <vector>

#include "previs/core/show.hpp"
#include "previs/render/gl_object.hpp"

namespace previs::gl {

class VenueGeometry {
public:
    void upload(const Venue& venue);
    // Draws every object with `program` bound. Sets the model and normal matrix at the
    // locations scene.vert declares, and, if `with_materials`, albedo and roughness.
    void draw(GLuint program, bool with_materials) const;
    const Aabb& bounds() const { return bounds_; }

private:
    struct Draw {
        GLsizei index_count;
        std::size_t first_index;
        GLint base_vertex;
    };
    struct Object {
        glm::mat4 model;
        glm::mat3 normal_matrix;
        glm::vec3 albedo;
        float roughness;
        std::size_t mesh;
    };
    VertexArray vertex_array_;
    Buffer vertex_buffer_;
    Buffer index_buffer_;
    std::vector<Draw> mesh_draws_;
    std::vector<Object> objects_;
    Aabb bounds_;
};

}  // namespace previs::gl
