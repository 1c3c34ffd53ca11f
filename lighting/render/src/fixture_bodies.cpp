#include "previs/render/fixture_bodies.hpp"

#include <algorithm>
#include <cstddef>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "previs/core/fixture_model.hpp"
#include "previs/core/lens_glow.hpp"
#include "previs/core/mesh.hpp"
#include "previs/core/projector.hpp"
#include "previs/core/transform.hpp"
#include "previs/render/program.hpp"
#include "shader_locations.hpp"

namespace previs::gl {

namespace {

constexpr glm::vec3 kBodyAlbedo{0.18f};
// The glowing part of a lens disc or a head's front cap, as a share of its radius: body.frag's
// LENS_RADIUS.
constexpr float kLensShare = 0.8f;
// How much farther from the lens than half the body's diagonal a part may reach: the yoke's
// arms stand 3 cm off the head and are 4 cm thick, whatever the body's size.
constexpr float kYokeReach = 0.07f;

static_assert(sizeof(FixtureBodies::Instance) == 80 && offsetof(FixtureBodies::Instance, emission) == 64);

// The vertices of binding 0 and the instances of binding 1 (its buffer bound when it is made), so
// that each draw names its first instance itself.
void set_up_attributes(GLuint va, GLuint vertices, GLuint indices) {
    glVertexArrayVertexBuffer(va, 0, vertices, 0, sizeof(Vertex));
    glVertexArrayElementBuffer(va, indices);
    for (GLuint a : {0u, 1u}) {
        glEnableVertexArrayAttrib(va, a);
        glVertexArrayAttribBinding(va, a, 0);
    }
    glVertexArrayAttribFormat(va, 0, 3, GL_FLOAT, GL_FALSE, offsetof(Vertex, position));
    glVertexArrayAttribFormat(va, 1, 3, GL_FLOAT, GL_FALSE, offsetof(Vertex, normal));
    glVertexArrayBindingDivisor(va, 1, 1);
    for (GLuint column = 0; column < 4; ++column) {
        glEnableVertexArrayAttrib(va, 2 + column);
        glVertexArrayAttribBinding(va, 2 + column, 1);
        glVertexArrayAttribFormat(va, 2 + column, 4, GL_FLOAT, GL_FALSE, GLuint(column * sizeof(glm::vec4)));
    }
    glEnableVertexArrayAttrib(va, 6);
    glVertexArrayAttribBinding(va, 6, 1);
    glVertexArrayAttribFormat(va, 6, 4, GL_FLOAT, GL_FALSE, offsetof(FixtureBodies::Instance, emission));
}

}  // namespace

void FixtureBodies::upload_models(std::vector<std::shared_ptr<const FixtureModel>> models) {
    models_.clear();
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices;
    for (auto& model : models) {
        UploadedModel uploaded;
        const Mesh* meshes[3] = {&model->base, &model->yoke, &model->head};
        for (std::size_t k = 0; k < 3; ++k) {
            uploaded.parts[k] = {GLsizei(meshes[k]->indices.size()), indices.size(), GLint(vertices.size())};
            vertices.insert(vertices.end(), meshes[k]->vertices.begin(), meshes[k]->vertices.end());
            indices.insert(indices.end(), meshes[k]->indices.begin(), meshes[k]->indices.end());
        }
        uploaded.model = std::move(model);
        models_.push_back(std::move(uploaded));
    }
    model_vertex_array_ = create_vertex_array();
    model_vertex_buffer_ = create_buffer();
    model_index_buffer_ = create_buffer();
    if (vertices.empty()) return;
    glNamedBufferStorage(model_vertex_buffer_.id(), GLsizeiptr(vertices.size() * sizeof(Vertex)), vertices.data(), 0);
    glNamedBufferStorage(model_index_buffer_.id(), GLsizeiptr(indices.size() * sizeof(std::uint32_t)), indices.data(),
                         0);
    set_up_attributes(model_vertex_array_.id(), model_vertex_buffer_.id(), model_index_buffer_.id());
    if (instances_.id()) glVertexArrayVertexBuffer(model_vertex_array_.id(), 1, instances_.id(), 0, sizeof(Instance));
}

Result<FixtureBodies> FixtureBodies::create() {
    auto program = build_program({"body.vert", "body.frag"});
    if (!program) return std::unexpected(program.error());
    FixtureBodies bodies;
    bodies.program_ = std::move(*program);

    const Mesh box = make_box(glm::vec3(1.0f));  // centred unit cube
    std::vector<Vertex> vertices = box.vertices;
    std::vector<std::uint32_t> indices = box.indices;
    bodies.box_ = {GLsizei(box.indices.size()), 0, 0};
    for (std::size_t level = 0; level < kCircleSegments.size(); ++level) {
        const Mesh cylinder = make_cylinder(1.0f, 1.0f, kCircleSegments[level]);  // radius 1, z 0..1
        bodies.cylinders_[level] = {GLsizei(cylinder.indices.size()), indices.size(), GLint(vertices.size())};
        vertices.insert(vertices.end(), cylinder.vertices.begin(), cylinder.vertices.end());
        indices.insert(indices.end(), cylinder.indices.begin(), cylinder.indices.end());
    }

    bodies.vertex_array_ = create_vertex_array();
    bodies.vertex_buffer_ = create_buffer();
    bodies.index_buffer_ = create_buffer();
    glNamedBufferStorage(bodies.vertex_buffer_.id(), GLsizeiptr(vertices.size() * sizeof(Vertex)), vertices.data(), 0);
    glNamedBufferStorage(bodies.index_buffer_.id(), GLsizeiptr(indices.size() * sizeof(std::uint32_t)), indices.data(),
                         0);
    set_up_attributes(bodies.vertex_array_.id(), bodies.vertex_buffer_.id(), bodies.index_buffer_.id());
    return bodies;
}

void FixtureBodies::draw(std::span<const Spot> spots, const glm::mat4& view_projection, const glm::vec3& eye,
                         int viewport_height_px, float house_lux) {
    frame_.clear();  // the boxes, then the heads level by level, then the models part by part
    for (auto& level : heads_) level.clear();
    for (UploadedModel& m : models_)
        for (auto& part : m.instances) part.clear();
    // A model the buffers lack: every model of this frame uploaded anew.
    const auto uploaded = [&](const FixtureModel* model) {
        return std::ranges::find_if(models_, [&](const UploadedModel& m) { return m.model.get() == model; });
    };
    if (std::ranges::any_of(spots,
                            [&](const Spot& s) { return s.model && uploaded(s.model.model.get()) == models_.end(); })) {
        std::vector<std::shared_ptr<const FixtureModel>> models;
        for (const Spot& s : spots)
            if (s.model && std::ranges::find(models, s.model.model) == models.end()) models.push_back(s.model.model);
        upload_models(std::move(models));
    }
    for (const Spot& s : spots) {
        const glm::vec3 size = s.body_size;
        if (s.model) {
            if (!sphere_in_view(view_projection, s.pivot, glm::length(size) + kYokeReach)) continue;
            const ModelPose pose = model_pose(*s.model, s.pivot, s.mounting_deg, s.pan_deg, s.tilt_deg);
            auto& parts = uploaded(s.model.model.get())->instances;
            parts[0].push_back({pose.base, glm::vec4(0)});
            parts[1].push_back({pose.yoke, glm::vec4(0)});
            parts[2].push_back({pose.head, glm::vec4(0)});
            // The lens: a thin disc of the beam's radius just ahead of the model's lens, its
            // front cap glowing (body.frag), drawn with the simple heads.
            const float r = s.model->lens_radius, thickness = 0.005f;
            const glm::mat4 lens = pose.head * s.model->beam_in_head;
            const int segments =
                circle_segments(projected_radius_px(view_projection, float(viewport_height_px), s.position, r));
            const auto level = std::size_t(std::ranges::find(kCircleSegments, segments) - kCircleSegments.begin());
            heads_[level].push_back({glm::scale(glm::translate(lens, {0, 0, -thickness}), {r, r, thickness}),
                                     glm::vec4(lens_luminance(s, kLensShare * r, eye), 0.0f)});
            continue;
        }
        if (size.z <= 0.0f || !sphere_in_view(view_projection, s.position, 0.5f * glm::length(size) + kYokeReach))
            continue;
        // Frames in the GDTF convention, the lens at the pan/tilt pivot: the base sits behind
        // the head (towards +Z when hung), the yoke turns with pan, the head with pan and tilt.
        glm::mat4 base = glm::mat4(euler_rotation(s.mounting_deg));
        base[3] = glm::vec4(s.position, 1.0f);
        if (s.body_is_box) {
            frame_.push_back({glm::scale(base, size), glm::vec4(0)});
            continue;
        }
        const glm::mat4 yoke = glm::rotate(base, glm::radians(s.pan_deg), glm::vec3(0, 0, 1));
        const glm::mat4 head = head_transform(s);
        const float w = size.x, d = size.y, h = size.z;
        const float head_radius = 0.3f * std::min(w, d), head_length = 0.55f * h;
        frame_.push_back({glm::scale(glm::translate(base, {0, 0, 0.42f * h}), {w, d, 0.16f * h}), glm::vec4(0)});
        for (float side : {-1.0f, 1.0f})
            frame_.push_back({glm::scale(glm::translate(yoke, {side * (head_radius + 0.03f), 0, 0.17f * h}),
                                         {0.04f, 0.6f * d, 0.38f * h}),
                              glm::vec4(0)});
        // The head: a cylinder along the beam, the lens a disc on its front cap (body.frag).
        const int segments =
            circle_segments(projected_radius_px(view_projection, float(viewport_height_px), s.position, head_radius));
        const auto level = std::size_t(std::ranges::find(kCircleSegments, segments) - kCircleSegments.begin());
        heads_[level].push_back(
            {glm::scale(glm::translate(head, {0, 0, -0.5f * head_length}), {head_radius, head_radius, head_length}),
             glm::vec4(lens_luminance(s, kLensShare * head_radius, eye), 0.0f)});
    }
    const std::size_t box_count = frame_.size();
    for (const auto& level : heads_) frame_.insert(frame_.end(), level.begin(), level.end());
    for (const UploadedModel& m : models_)
        for (const auto& part : m.instances) frame_.insert(frame_.end(), part.begin(), part.end());
    if (frame_.empty()) return;
    // A rig standing still under a camera standing still is drawn from what is there already.
    if (frame_ != uploaded_) {
        if (frame_.size() > instance_capacity_) {
            instance_capacity_ = frame_.size();
            instances_ = create_buffer();
            glNamedBufferStorage(instances_.id(), GLsizeiptr(instance_capacity_ * sizeof(Instance)), nullptr,
                                 GL_DYNAMIC_STORAGE_BIT);
            glVertexArrayVertexBuffer(vertex_array_.id(), 1, instances_.id(), 0, sizeof(Instance));
            if (model_vertex_array_.id())
                glVertexArrayVertexBuffer(model_vertex_array_.id(), 1, instances_.id(), 0, sizeof(Instance));
        }
        glNamedBufferSubData(instances_.id(), 0, GLsizeiptr(frame_.size() * sizeof(Instance)), frame_.data());
        std::swap(uploaded_, frame_);
    }

    const GLuint p = program_.id();
    glUseProgram(p);
    glProgramUniformMatrix4fv(p, body_loc::view_projection, 1, GL_FALSE, glm::value_ptr(view_projection));
    glProgramUniform3fv(p, body_loc::albedo, 1, glm::value_ptr(kBodyAlbedo));
    glProgramUniform1f(p, body_loc::house_lux, house_lux);
    glBindVertexArray(vertex_array_.id());
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    // Every part is closed: its back faces need no rasterising.
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    std::size_t first = 0;
    const auto draw_part = [&](const Part& part, std::size_t count) {
        if (count == 0) return;
        glDrawElementsInstancedBaseVertexBaseInstance(GL_TRIANGLES, part.index_count, GL_UNSIGNED_INT,
                                                      reinterpret_cast<const void*>(part.first_index *
                                                                                    sizeof(std::uint32_t)),
                                                      GLsizei(count), part.base_vertex, GLuint(first));
        first += count;
    };
    draw_part(box_, box_count);
    for (std::size_t level = 0; level < heads_.size(); ++level) draw_part(cylinders_[level], heads_[level].size());
    if (!models_.empty()) {
        glBindVertexArray(model_vertex_array_.id());
        // A model's meshes need not be closed or wound one way (3DS files are often neither).
        glDisable(GL_CULL_FACE);
        for (const UploadedModel& m : models_)
            for (std::size_t k = 0; k < 3; ++k) draw_part(m.parts[k], m.instances[k].size());
    }
    glDisable(GL_CULL_FACE);
}

}  // namespace previs::gl
