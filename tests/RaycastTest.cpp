// Picking rays: the ray through the picture's centre follows the camera, and venue hits are the
// nearest surface, in world units, through object transforms.
#include <gtest/gtest.h>

#include "previs/core/raycast.hpp"

namespace previs {
namespace {

TEST(Raycast, CentreRayLooksAtTheTargetAndCornersSpanTheFieldOfView) {
    const Camera c{.name = "c", .position = {0, -10, 2}, .target = {0, 0, 2}, .fov_deg = 90};
    const Ray centre = camera_ray(c, 2.0f, {0, 0});
    EXPECT_NEAR(glm::distance(centre.direction, glm::vec3(0, 1, 0)), 0.0f, 1e-6);
    // fov 90: the top edge is 45 degrees up; aspect 2: the right edge is atan(2) to the side.
    const Ray top = camera_ray(c, 2.0f, {0, 1});
    EXPECT_NEAR(glm::distance(top.direction, glm::normalize(glm::vec3(0, 1, 1))), 0.0f, 1e-6);
    const Ray right = camera_ray(c, 2.0f, {1, 0});
    EXPECT_NEAR(glm::distance(right.direction, glm::normalize(glm::vec3(2, 1, 0))), 0.0f, 1e-6);
}

TEST(Raycast, HitsTheNearestSurfaceThroughTransforms) {
    Venue v;
    v.materials.push_back({});
    v.meshes.push_back(make_plane({10, 10}));
    v.meshes.push_back(make_box({1, 1, 1}));
    v.objects.push_back({.name = "floor", .mesh = 0});
    Transform box;
    box.position = {2, 0, 0.5f};
    box.scale = glm::vec3(2.0f);  // 2 m cube, top at z = 1.5
    v.objects.push_back({.name = "box", .mesh = 1, .model = box.matrix()});

    const Ray down_on_floor{{-2, 0, 5}, {0, 0, -1}};
    auto hit = raycast(v, down_on_floor);
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->object, 0u);
    EXPECT_NEAR(hit->distance, 5.0f, 1e-5);

    const Ray down_on_box{{2, 0, 5}, {0, 0, -1}};
    hit = raycast(v, down_on_box);
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->object, 1u);
    EXPECT_NEAR(hit->point.z, 1.5f, 1e-5);

    EXPECT_FALSE(raycast(v, Ray{{0, 0, 5}, {0, 0, 1}}));  // looking up: nothing
}

TEST(Raycast, Sphere) {
    const Ray r{{0, 0, 0}, {1, 0, 0}};
    EXPECT_NEAR(*ray_sphere(r, {5, 0, 0}, 1.0f), 4.0f, 1e-5);
    EXPECT_FALSE(ray_sphere(r, {5, 3, 0}, 1.0f));
    EXPECT_FALSE(ray_sphere(r, {-5, 0, 0}, 1.0f));
}

}  // namespace
}  // namespace previs
