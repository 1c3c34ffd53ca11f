#include "previs/render/fixture_bodies.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <vector>

#include "previs/core/mesh.hpp"
#include "previs/core/projector.hpp"
#include "previs/core/transform.hpp"
#include "shader_locations.hpp"

namespace previs::gl {

namespace {

constexpr glm::vec3 kBodyAlbedo{0.18f};
constexpr float kBodyRoughness = 0.5f;
// Luminance of a lens at full, cd/m^2: bright enough to read as a light source on screen.
constexpr float kLensLuminance = 150.0f;

// Must match `struct Instance` in shaders/scene.vert (std430).
struct BodyInstance {
    glm::mat4 model;
    glm::vec4 emission;
};
static_assert(sizeof(BodyInstance) == 80 && offsetof(BodyInstance, emission) == 64);

}  // namespace

FixtureBodies::FixtureBodies() {
    const Mesh box = make_box(glm::vec3(1.0f));               // centred unit cube
    // Few segments: a CPU rasteriser pays per triangle, and hundreds of heads are drawn.
    const Mesh cylinder = make_cylinder(1.0f, 1.0f, 10);      // radius 1, z 0..1
    std::vector<Vertex> vertices = box.vertices;
    vertices.insert(vertices.end(), cylinder.vertices.begin(), cylinder.vertices.end());
    std::vector<std::uint32_t> indices = box.indices;
    indices.insert(indices.end(), cylinder.indices.begin(), cylinder.indices.end());
    box_ = {GLsizei(box.indices.size()), 0, 0};
    cylinder_ = {GLsizei(cylinder.indices.size()), box.indices.size(), GLint(box.vertices.size())};

    vertex_array_ = create_vertex_array();
    vertex_buffer_ = create_buffer();
    index_buffer_ = create_buffer();
    glNamedBufferStorage(vertex_buffer_.id(), GLsizeiptr(vertices.size() * sizeof(Vertex)), vertices.data(), 0);
    glNamedBufferStorage(index_buffer_.id(), GLsizeiptr(indices.size() * sizeof(std::uint32_t)), indices.data(), 0);
    const GLuint va = vertex_array_.id();
    glVertexArrayVertexBuffer(va, 0, vertex_buffer_.id(), 0, sizeof(Vertex));
    glVertexArrayElementBuffer(va, index_buffer_.id());
    for (GLuint a : {0u, 1u}) {
        glEnableVertexArrayAttrib(va, a);
        glVertexArrayAttribBinding(va, a, 0);
    }
    glVertexArrayAttribFormat(va, 0, 3, GL_FLOAT, GL_FALSE, offsetof(Vertex, position));
    glVertexArrayAttribFormat(va, 1, 3, GL_FLOAT, GL_FALSE, offsetof(Vertex, normal));
}

void FixtureBodies::update(std::span<const Spot> spots) {
    std::vector<BodyInstance> boxes, cylinders;
    for (const Spot& s : spots) {
        const glm::vec3 size = s.body_size;
        if (size.z <= 0.0f) continue;
        // Frames in the GDTF convention, the lens at the pan/tilt pivot: the base sits behind
        // the head (towards +Z when hung), the yoke turns with pan, the head with pan and tilt.
        glm::mat4 base = glm::mat4(euler_rotation(s.mounting_deg));
        base[3] = glm::vec4(s.position, 1.0f);
        if (s.body_is_box) {
            boxes.push_back({glm::scale(base, size), glm::vec4(0)});
            continue;
        }
        const glm::mat4 yoke = glm::rotate(base, glm::radians(s.pan_deg), glm::vec3(0, 0, 1));
        const glm::mat4 head = head_transform(s);
        const float w = size.x, d = size.y, h = size.z;
        const float head_radius = 0.3f * std::min(w, d), head_length = 0.55f * h;
        boxes.push_back({glm::scale(glm::translate(base, {0, 0, 0.42f * h}), {w, d, 0.16f * h}), glm::vec4(0)});
        for (float side : {-1.0f, 1.0f})
            boxes.push_back({glm::scale(glm::translate(yoke, {side * (head_radius + 0.03f), 0, 0.17f * h}),
                                        {0.04f, 0.6f * d, 0.38f * h}),
                             glm::vec4(0)});
        // The head: a cylinder along the beam; the lens a thin disc at its front.
        cylinders.push_back({glm::scale(glm::translate(head, {0, 0, -0.5f * head_length}),
                                        {head_radius, head_radius, head_length}),
                             glm::vec4(0)});
        cylinders.push_back({glm::scale(glm::translate(head, {0, 0, -0.5f * head_length - 0.005f}),
                                        {0.8f * head_radius, 0.8f * head_radius, 0.01f}),
                             glm::vec4(s.color * (s.intensity * kLensLuminance), 0.0f)});
    }
    boxes_ = GLsizei(boxes.size());
    cylinders_ = GLsizei(cylinders.size());
    boxes.insert(boxes.end(), cylinders.begin(), cylinders.end());
    if (boxes.empty()) return;
    if (boxes.size() > instance_capacity_) {
        instance_capacity_ = boxes.size();
        instances_ = create_buffer();
        glNamedBufferStorage(instances_.id(), GLsizeiptr(instance_capacity_ * sizeof(BodyInstance)), nullptr,
                             GL_DYNAMIC_STORAGE_BIT);
    }
    glNamedBufferSubData(instances_.id(), 0, GLsizeiptr(boxes.size() * sizeof(BodyInstance)), boxes.data());
}

void FixtureBodies::draw(GLuint program, bool with_materials) const {
    if (boxes_ + cylinders_ == 0) return;
    glBindVertexArray(vertex_array_.id());
    glProgramUniform1i(program, scene_loc::instanced, 1);
    // Every part is closed: its back faces need no rasterising.
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    if (with_materials) {
        glProgramUniform3fv(program, scene_loc::albedo, 1, glm::value_ptr(kBodyAlbedo));
        glProgramUniform1f(program, scene_loc::roughness, kBodyRoughness);
    }
    const auto instances = [&](GLsizei first, GLsizei count) {
        glBindBufferRange(GL_SHADER_STORAGE_BUFFER, kInstancesBinding, instances_.id(),
                          GLintptr(first * sizeof(BodyInstance)), GLsizeiptr(count * sizeof(BodyInstance)));
    };
    instances(0, boxes_);
    glDrawElementsInstancedBaseVertex(GL_TRIANGLES, box_.index_count, GL_UNSIGNED_INT,
                                      reinterpret_cast<const void*>(box_.first_index * sizeof(std::uint32_t)), boxes_,
                                      box_.base_vertex);
    instances(boxes_, cylinders_);
    glDrawElementsInstancedBaseVertex(GL_TRIANGLES, cylinder_.index_count, GL_UNSIGNED_INT,
                                      reinterpret_cast<const void*>(cylinder_.first_index * sizeof(std::uint32_t)),
                                      cylinders_, cylinder_.base_vertex);
    glProgramUniform1i(program, scene_loc::instanced, 0);
    glDisable(GL_CULL_FACE);
}

}  // namespace previs::gl
