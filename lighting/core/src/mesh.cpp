#include "previs/core/mesh.hpp"

#include <cmath>

#include "previs/core/units.hpp"

namespace previs {

Aabb Mesh::bounds() const {
    Aabb b;
    for (const Vertex& v : vertices) b.extend(v.position);
    return b;
}

Aabb transformed_bounds(const Aabb& local, const glm::mat4& model) {
    Aabb b;
    if (local.empty()) return b;
    for (int i = 0; i < 8; ++i) {
        glm::vec3 c{(i & 1) ? local.max.x : local.min.x, (i & 2) ? local.max.y : local.min.y,
                    (i & 4) ? local.max.z : local.min.z};
        b.extend(glm::vec3(model * glm::vec4(c, 1.0f)));
    }
    return b;
}

namespace {

// Appends a quad a-b-c-d (counter-clockwise seen from the side `normal` points to).
void add_quad(Mesh& m, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d, glm::vec3 normal) {
    const auto base = static_cast<std::uint32_t>(m.vertices.size());
    for (const glm::vec3& p : {a, b, c, d}) m.vertices.push_back({p, normal});
    for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) m.indices.push_back(base + i);
}

}  // namespace

Mesh make_box(const glm::vec3& size) {
    const glm::vec3 h = 0.5f * size;
    Mesh m;
    // Each face: its normal axis n and two tangents (u, v) with u x v = n.
    const glm::vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (int axis = 0; axis < 3; ++axis) {
        for (float sign : {1.0f, -1.0f}) {
            const glm::vec3 n = sign * axes[axis];
            const glm::vec3 u = axes[(axis + 1) % 3] * sign;
            const glm::vec3 v = axes[(axis + 2) % 3];
            const glm::vec3 c = n * h;
            const glm::vec3 du = u * h, dv = v * h;
            add_quad(m, c - du - dv, c + du - dv, c + du + dv, c - du + dv, n);
        }
    }
    return m;
}

Mesh make_plane(const glm::vec2& size) {
    const glm::vec2 h = 0.5f * size;
    Mesh m;
    add_quad(m, {-h.x, -h.y, 0}, {h.x, -h.y, 0}, {h.x, h.y, 0}, {-h.x, h.y, 0}, {0, 0, 1});
    return m;
}

Mesh make_cylinder(float radius, float height, int segments) {
    Mesh m;
    const auto n = static_cast<std::uint32_t>(segments);
    const glm::vec3 up{0, 0, height};
    const auto rim = [&](std::uint32_t i) {
        const float a = 2.0f * kPi * float(i) / float(segments);
        return glm::vec3(std::cos(a), std::sin(a), 0.0f);
    };
    // Each vertex once, shared by the triangles around it (a vertex shader runs once per
    // vertex): the side smooth-shaded, a bottom and a top one per radial normal.
    for (std::uint32_t i = 0; i < n; ++i) {
        m.vertices.push_back({radius * rim(i), rim(i)});
        m.vertices.push_back({radius * rim(i) + up, rim(i)});
    }
    for (std::uint32_t i = 0; i < n; ++i) {
        const std::uint32_t a = 2 * i, b = 2 * ((i + 1) % n);
        for (std::uint32_t k : {a, b, b + 1, a, b + 1, a + 1}) m.indices.push_back(k);
    }
    // Caps as fans around their centres, flat-shaded.
    for (const float z : {1.0f, -1.0f}) {
        const auto centre = static_cast<std::uint32_t>(m.vertices.size());
        const glm::vec3 at = z > 0.0f ? up : glm::vec3(0.0f);
        m.vertices.push_back({at, {0, 0, z}});
        for (std::uint32_t i = 0; i < n; ++i) m.vertices.push_back({radius * rim(i) + at, {0, 0, z}});
        for (std::uint32_t i = 0; i < n; ++i) {
            const std::uint32_t a = centre + 1 + i, b = centre + 1 + (i + 1) % n;
            for (std::uint32_t k : {centre, z > 0.0f ? a : b, z > 0.0f ? b : a}) m.indices.push_back(k);
        }
    }
    return m;
}

Mesh make_sphere(float radius, int segments, int rings) {
    Mesh m;
    for (int r = 0; r <= rings; ++r) {
        const float theta = kPi * float(r) / float(rings);  // from +Z down to -Z
        for (int s = 0; s <= segments; ++s) {
            const float phi = 2.0f * kPi * float(s) / float(segments);
            const glm::vec3 n{std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
            m.vertices.push_back({radius * n, n});
        }
    }
    const auto row = static_cast<std::uint32_t>(segments + 1);
    for (std::uint32_t r = 0; r < std::uint32_t(rings); ++r) {
        for (std::uint32_t s = 0; s < std::uint32_t(segments); ++s) {
            const std::uint32_t a = r * row + s, b = a + row;
            // Counter-clockwise seen from outside: a, b, b+1 and a, b+1, a+1; at the poles one
            // of the two collapses to a line and is left out.
            if (r + 1 < std::uint32_t(rings))
                for (std::uint32_t k : {a, b, b + 1}) m.indices.push_back(k);
            if (r > 0)
                for (std::uint32_t k : {a, b + 1, a + 1}) m.indices.push_back(k);
        }
    }
    return m;
}

}  // namespace previs
