// The venue primitives: closed, counter-clockwise seen from outside, normals outward.
#include <gtest/gtest.h>

#include "previs/core/mesh.hpp"
#include "previs/core/transform.hpp"

namespace previs {
namespace {

// Every triangle's winding normal agrees with its vertex normals and points away from `centre`.
void expect_outward(const Mesh& m, glm::vec3 centre) {
    ASSERT_EQ(m.indices.size() % 3, 0u);
    ASSERT_FALSE(m.indices.empty());
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
        const Vertex& a = m.vertices[m.indices[t]];
        const Vertex& b = m.vertices[m.indices[t + 1]];
        const Vertex& c = m.vertices[m.indices[t + 2]];
        const glm::vec3 winding = glm::cross(b.position - a.position, c.position - a.position);
        if (glm::length(winding) < 1e-9f) continue;  // the sphere's poles
        const glm::vec3 centroid = (a.position + b.position + c.position) / 3.0f;
        EXPECT_GT(glm::dot(winding, centroid - centre), 0.0f) << "triangle " << t / 3;
        for (const Vertex* v : {&a, &b, &c}) EXPECT_GT(glm::dot(winding, v->normal), 0.0f) << "triangle " << t / 3;
    }
}

TEST(Mesh, BoxIsCentredWithOutwardFaces) {
    const Mesh m = make_box({2, 4, 6});
    EXPECT_EQ(m.indices.size(), 36u);
    EXPECT_EQ(m.bounds().min, glm::vec3(-1, -2, -3));
    EXPECT_EQ(m.bounds().max, glm::vec3(1, 2, 3));
    expect_outward(m, {0, 0, 0});
}

TEST(Mesh, CylinderStandsOnTheOrigin) {
    const Mesh m = make_cylinder(0.5f, 3.0f, 24);
    EXPECT_NEAR(m.bounds().min.z, 0.0f, 1e-6);
    EXPECT_NEAR(m.bounds().max.z, 3.0f, 1e-6);
    EXPECT_NEAR(m.bounds().max.x, 0.5f, 1e-6);
    expect_outward(m, {0, 0, 1.5f});
    // Every vertex once: two rings for the side, a ring and a centre for each cap.
    EXPECT_EQ(m.vertices.size(), 4u * 24u + 2u);
    EXPECT_EQ(m.indices.size(), 3u * 4u * 24u);
}

TEST(Mesh, SphereAndPlane) {
    const Mesh s = make_sphere(2.0f, 16, 8);
    EXPECT_NEAR(s.bounds().max.z, 2.0f, 1e-6);
    expect_outward(s, {0, 0, 0});
    const Mesh p = make_plane({4, 2});
    EXPECT_EQ(p.bounds().max, glm::vec3(2, 1, 0));
    expect_outward(p, {0, 0, -1});
}

TEST(Transform, RotatesXThenYThenZ) {
    Transform t;
    t.rotation_deg = {90, 0, 90};
    t.position = {1, 2, 3};
    // X by 90 takes +Y to +Z; then Z by 90 leaves it. +X: X leaves it, Z takes it to +Y.
    const glm::mat4 m = t.matrix();
    const glm::vec3 y = glm::vec3(m * glm::vec4(0, 1, 0, 0));
    const glm::vec3 x = glm::vec3(m * glm::vec4(1, 0, 0, 0));
    EXPECT_NEAR(glm::distance(y, glm::vec3(0, 0, 1)), 0.0f, 1e-6);
    EXPECT_NEAR(glm::distance(x, glm::vec3(0, 1, 0)), 0.0f, 1e-6);
    EXPECT_EQ(glm::vec3(m[3]), glm::vec3(1, 2, 3));
}

}  // namespace
}  // namespace previs
