#include "previs/render/venue_geometry.hpp"

#include <glm/gtc/type_ptr.hpp>

#include "shader_locations.hpp"

namespace previs::gl {

void VenueGeometry::upload(const Venue& venue) {
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices;
    mesh_draws_.clear();
    for (const Mesh& mesh : venue.meshes) {
        mesh_draws_.push_back({GLsizei(mesh.indices.size()), indices.size(), GLint(vertices.size())});
        vertices.insert(vertices.end(), mesh.vertices.begin(), mesh.vertices.end());
        indices.insert(indices.end(), mesh.indices.begin(), mesh.indices.end());
    }
    objects_.clear();
    for (const VenueObject& o : venue.objects) {
        const Material& m = venue.materials[o.material];
        objects_.push_back({o.model, glm::transpose(glm::inverse(glm::mat3(o.model))), m.albedo, m.roughness, o.mesh});
    }
    bounds_ = venue.bounds();

    vertex_array_ = create_vertex_array();
    vertex_buffer_ = create_buffer();
    index_buffer_ = create_buffer();
    glNamedBufferStorage(vertex_buffer_.id(), GLsizeiptr(vertices.size() * sizeof(Vertex)), vertices.data(), 0);
    glNamedBufferStorage(index_buffer_.id(), GLsizeiptr(indices.size() * sizeof(std::uint32_t)), indices.data(), 0);
    const GLuint va = vertex_array_.id();
    glVertexArrayVertexBuffer(va, 0, vertex_buffer_.id(), 0, sizeof(Vertex));
    glVertexArrayElementBuffer(va, index_buffer_.id());
    glEnableVertexArrayAttrib(va, 0);
    glEnableVertexArrayAttrib(va, 1);
    glVertexArrayAttribFormat(va, 0, 3, GL_FLOAT, GL_FALSE, offsetof(Vertex, position));
    glVertexArrayAttribFormat(va, 1, 3, GL_FLOAT, GL_FALSE, offsetof(Vertex, normal));
    glVertexArrayAttribBinding(va, 0, 0);
    glVertexArrayAttribBinding(va, 1, 0);
}

void VenueGeometry::draw(GLuint program, bool with_materials) const {
    glBindVertexArray(vertex_array_.id());
    for (const Object& o : objects_) {
        glProgramUniformMatrix4fv(program, scene_loc::model, 1, GL_FALSE, glm::value_ptr(o.model));
        glProgramUniformMatrix3fv(program, scene_loc::normal_matrix, 1, GL_FALSE, glm::value_ptr(o.normal_matrix));
        if (with_materials) {
            glProgramUniform3fv(program, scene_loc::albedo, 1, glm::value_ptr(o.albedo));
            glProgramUniform1f(program, scene_loc::roughness, o.roughness);
        }
        const Draw& d = mesh_draws_[o.mesh];
        glDrawElementsBaseVertex(GL_TRIANGLES, d.index_count, GL_UNSIGNED_INT,
                                 reinterpret_cast<const void*>(d.first_index * sizeof(std::uint32_t)), d.base_vertex);
    }
}

}  // namespace previs::gl
