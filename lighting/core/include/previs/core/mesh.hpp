// Triangle meshes in object space, and the primitives venues are built from. Counter-clockwise
// front faces, outward normals, metres.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "previs/core/bounds.hpp"

namespace previs {

struct Vertex {
    glm::vec3 position;
    glm::vec3 normal;

    bool operator==(const Vertex&) const = default;
};

struct Mesh {
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices;

    Aabb bounds() const;

    bool operator==(const Mesh&) const = default;
};

Mesh make_box(const glm::vec3& size);                               // centred on the origin
Mesh make_plane(const glm::vec2& size);                             // in z = 0, facing +Z
Mesh make_cylinder(float radius, float height, int segments = 48);  // base at z = 0, axis +Z
Mesh make_sphere(float radius, int segments = 48, int rings = 24);  // centred on the origin

Aabb transformed_bounds(const Aabb& local, const glm::mat4& model);

}  // namespace previs
