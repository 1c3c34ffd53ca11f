// The fixture bodies' level of detail and view culling, from literal cameras and sizes.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "previs/core/body_detail.hpp"
#include "previs/core/units.hpp"

namespace previs {
namespace {

// A camera at the origin looking along -Z, 90 degrees high and wide, near 0.1 m, far 100 m.
glm::mat4 straight_ahead() {
    return glm::perspective(radians(90.0f), 1.0f, 0.1f, 100.0f) *
           glm::lookAt(glm::vec3(0.0f), glm::vec3(0, 0, -1), glm::vec3(0, 1, 0));
}

TEST(BodyDetail, CircleSegmentsStayWithinHalfAPixelOfTheCircle) {
    // r (1 - cos(pi / n)) <= 0.5 for the first n of 6, 8, 12, 16, 24, 32.
    EXPECT_EQ(circle_segments(0.0f), 6);
    EXPECT_EQ(circle_segments(3.0f), 6);    // 0.40 px
    EXPECT_EQ(circle_segments(4.0f), 8);    // a hexagon 0.54 px off, an octagon 0.30
    EXPECT_EQ(circle_segments(6.5f), 8);    // 0.49 px
    EXPECT_EQ(circle_segments(6.6f), 12);   // an octagon 0.502 px off
    EXPECT_EQ(circle_segments(20.0f), 16);  // 0.38 px
    EXPECT_EQ(circle_segments(30.0f), 24);  // 16 sides 0.58 px off, 24 sides 0.26
    EXPECT_EQ(circle_segments(100.0f), 32);
    EXPECT_EQ(circle_segments(1000.0f), 32);  // the finest there is
    EXPECT_EQ(circle_segments(INFINITY), 32);
}

TEST(BodyDetail, ProjectedRadiusFollowsDistanceAndFieldOfView) {
    // 90 degrees: the image's half height is the distance, 360 px of a 720 px viewport.
    EXPECT_NEAR(projected_radius_px(straight_ahead(), 720.0f, {0, 0, -10}, 1.0f), 36.0f, 1e-4f);
    EXPECT_NEAR(projected_radius_px(straight_ahead(), 720.0f, {3, -2, -10}, 1.0f), 36.0f,
                1e-4f);  // off axis, same depth
    EXPECT_NEAR(projected_radius_px(straight_ahead(), 720.0f, {0, 0, -20}, 1.0f), 18.0f, 1e-4f);
    // A tilted camera with 60 degrees: 1 / tan(30 deg) = 1.7321 of the half height per unit of
    // depth; 0.5 m at 20 m along its view is 15.588 px.
    const glm::vec3 eye{0, -15, 4.2f};
    const glm::vec3 forward = glm::normalize(glm::vec3(0, 15.5f, -2.6f));
    const glm::mat4 tilted = glm::perspective(radians(60.0f), 16.0f / 9.0f, 0.1f, 100.0f) *
                             glm::lookAt(eye, eye + forward, glm::vec3(0, 0, 1));
    EXPECT_NEAR(projected_radius_px(tilted, 720.0f, eye + 20.0f * forward, 0.5f), 15.588f, 1e-3f);
    // The camera inside the sphere, or the sphere reaching behind it: no finite size.
    EXPECT_EQ(projected_radius_px(straight_ahead(), 720.0f, {0, 0, -0.5f}, 1.0f), INFINITY);
    EXPECT_EQ(projected_radius_px(straight_ahead(), 720.0f, {0, 0, 5}, 1.0f), INFINITY);
}

TEST(BodyDetail, SphereInViewUnlessWhollyOutsideAPlane) {
    const glm::mat4 vp = straight_ahead();
    EXPECT_TRUE(sphere_in_view(vp, {0, 0, -10}, 0.1f));
    EXPECT_FALSE(sphere_in_view(vp, {0, 0, 10}, 1.0f));  // behind the camera
    // The right plane at x = -z: (10.5, 0, -10) lies 0.354 m outside it.
    EXPECT_FALSE(sphere_in_view(vp, {10.5f, 0, -10}, 0.3f));
    EXPECT_TRUE(sphere_in_view(vp, {10.5f, 0, -10}, 0.4f));
    EXPECT_FALSE(sphere_in_view(vp, {0, -10.5f, -10}, 0.3f));  // below
    EXPECT_TRUE(sphere_in_view(vp, {0, -10.5f, -10}, 0.4f));
    // Beyond the far plane, and before the near one.
    EXPECT_FALSE(sphere_in_view(vp, {0, 0, -101}, 0.5f));
    EXPECT_TRUE(sphere_in_view(vp, {0, 0, -101}, 2.0f));
    EXPECT_FALSE(sphere_in_view(vp, {0, 0, 0.5f}, 0.3f));
}

}  // namespace
}  // namespace previs
