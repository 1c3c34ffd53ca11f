// Projector math of previs::core against the independent reference in reference_projection.hpp.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <random>

#include "previs/core/camera.hpp"
#include "previs/core/projector.hpp"
#include "previs/core/units.hpp"
#include "reference_projection.hpp"

namespace previs {
namespace {

using test::reference_axes;
using test::reference_uv;

const Aabb kVenue{{-20, -20, -5}, {20, 20, 15}};

// The matrix as the shader receives it (float), applied in double so that the comparison
// measures the matrix, not float arithmetic.
glm::dvec2 matrix_uv(const Projector& p, glm::vec3 point) {
    const glm::dvec4 clip = glm::dmat4(p.view_projection) * glm::dvec4(glm::dvec3(point), 1.0);
    const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
    return glm::dvec2(ndc.x * 0.5 + 0.5, ndc.y * 0.5 + 0.5);
}

void expect_near(glm::dvec3 a, glm::dvec3 b, double tolerance) {
    EXPECT_NEAR(a.x, b.x, tolerance);
    EXPECT_NEAR(a.y, b.y, tolerance);
    EXPECT_NEAR(a.z, b.z, tolerance);
}

TEST(Projector, UvMatchesRayPlaneReferenceForRandomPoses) {
    std::mt19937 rng(1234);
    std::uniform_real_distribution<float> angle(-180.0f, 180.0f), unit(-1.0f, 1.0f), beam(5.0f, 120.0f),
        aspect_log(-0.7f, 0.7f), depth(0.5f, 15.0f);
    int checked = 0;
    for (int pose = 0; pose < 500; ++pose) {
        Spot s;
        s.position = {unit(rng) * 8, unit(rng) * 8, 2 + unit(rng) * 5};
        s.mounting_deg = {angle(rng), angle(rng) / 2, angle(rng)};
        s.pan_deg = angle(rng) * 1.5f;
        s.tilt_deg = angle(rng) * 0.75f;
        s.beam_angle_deg = beam(rng);
        const float aspect = std::exp(aspect_log(rng));
        const Projector p = make_projector(s, aspect, kVenue);
        const test::HeadAxes axes = reference_axes(s);
        const double half = std::tan(radians(s.beam_angle_deg) / 2.0);
        for (int k = 0; k < 20; ++k) {
            // A point inside the frustum, placed with the reference's own axes.
            const double d = depth(rng);
            const glm::vec3 point =
                glm::vec3(glm::dvec3(s.position) + d * axes.beam +
                          d * half * (double(unit(rng)) * aspect * axes.right + double(unit(rng)) * axes.up));
            const glm::dvec2 expected = reference_uv(s, aspect, glm::dvec3(point)).uv;
            const glm::dvec2 actual = matrix_uv(p, point);
            ASSERT_FALSE(std::isnan(actual.x) || std::isnan(actual.y)) << "pose " << pose;
            EXPECT_NEAR(actual.x, expected.x, 1e-5) << "pose " << pose;
            EXPECT_NEAR(actual.y, expected.y, 1e-5) << "pose " << pose;
            ++checked;
        }
    }
    EXPECT_EQ(checked, 10000);
}

struct AxisCase {
    const char* name;
    glm::vec3 mounting, beam;
    float pan, tilt;
};

class ProjectorAxis : public ::testing::TestWithParam<AxisCase> {};

TEST_P(ProjectorAxis, BeamAlongAxisHasNoNanAndMatchesReference) {
    const AxisCase c = GetParam();
    Spot s;
    s.position = {1, 2, 3};
    s.mounting_deg = c.mounting;
    s.pan_deg = c.pan;
    s.tilt_deg = c.tilt;
    s.beam_angle_deg = 30;
    const Projector p = make_projector(s, 1.5f, kVenue);
    expect_near(glm::dvec3(p.direction), glm::dvec3(c.beam), 1e-6);
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) EXPECT_FALSE(std::isnan(p.view_projection[i][j]));
    // Points across the frustum, placed with the reference's own axes.
    const test::HeadAxes a = reference_axes(s);
    for (double x : {-0.2, 0.0, 0.25})
        for (double y : {-0.2, 0.0, 0.15}) {
            const glm::dvec3 point = glm::dvec3(s.position) + 3.0 * a.beam + x * a.right + y * a.up;
            const glm::dvec2 expected = reference_uv(s, 1.5, point).uv;
            const glm::dvec2 actual = matrix_uv(p, glm::vec3(point));
            EXPECT_NEAR(actual.x, expected.x, 1e-5);
            EXPECT_NEAR(actual.y, expected.y, 1e-5);
        }
}

INSTANTIATE_TEST_SUITE_P(Axes, ProjectorAxis,
                         ::testing::Values(AxisCase{"down", {0, 0, 0}, {0, 0, -1}, 0, 0},
                                           AxisCase{"up", {180, 0, 0}, {0, 0, 1}, 0, 0},
                                           AxisCase{"plus_y", {0, 0, 0}, {0, 1, 0}, 0, 90},
                                           AxisCase{"minus_y", {0, 0, 0}, {0, -1, 0}, 180, 90},
                                           AxisCase{"minus_x", {0, 0, 0}, {-1, 0, 0}, 90, 90},
                                           AxisCase{"plus_x", {0, 0, 0}, {1, 0, 0}, -90, 90},
                                           AxisCase{"side_mounted_minus_x", {0, 90, 0}, {-1, 0, 0}, 0, 0}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(Projector, GoboUpFollowsTheHead) {
    Spot s;
    s.position = {0, 0, 6};
    s.tilt_deg = 40;
    for (float pan : {0.0f, 90.0f, 180.0f, -135.0f}) {
        s.pan_deg = pan;
        const Projector p = make_projector(s, 1.0f, kVenue);
        const test::HeadAxes a = reference_axes(s);
        expect_near(glm::dvec3(p.up), a.up, 1e-6);
        // A point off the axis towards the head's +Y lands in the gobo's upper half, towards
        // its +X in the right half: the picture is neither mirrored nor turned.
        const glm::dvec3 on_axis = glm::dvec3(s.position) + 4.0 * a.beam;
        const glm::dvec2 up_uv = matrix_uv(p, glm::vec3(on_axis + 0.3 * a.up));
        const glm::dvec2 right_uv = matrix_uv(p, glm::vec3(on_axis + 0.3 * a.right));
        EXPECT_NEAR(up_uv.x, 0.5, 1e-5);
        EXPECT_GT(up_uv.y, 0.6);
        EXPECT_GT(right_uv.x, 0.6);
        EXPECT_NEAR(right_uv.y, 0.5, 1e-5);
    }
    // Hung at pan = tilt = 0 the beam points down and the gobo's up is world +Y.
    s.pan_deg = s.tilt_deg = 0;
    const Projector p = make_projector(s, 1.0f, kVenue);
    expect_near(glm::dvec3(p.up), {0, 1, 0}, 1e-6);
    expect_near(glm::dvec3(p.direction), {0, 0, -1}, 1e-6);
}

TEST(Projector, PointsOutsideOrBehindFailTheFrustumTest) {
    Spot s;
    s.position = {0, 0, 3};
    s.beam_angle_deg = 20;
    s.field_angle_deg = 21;  // the sharpest profile: its frustum is 21.48 deg
    const Projector p = make_projector(s, 1.0f, kVenue);
    const auto inside = [&](glm::vec3 point) {
        const glm::vec4 c = p.view_projection * glm::vec4(point, 1.0f);
        const glm::vec3 ndc = glm::vec3(c) / c.w;
        return std::abs(ndc.x) <= 1 && std::abs(ndc.y) <= 1 && std::abs(ndc.z) <= 1;
    };
    EXPECT_TRUE(inside({0, 0, 0}));
    EXPECT_NEAR(frustum_angle_deg(s), 21.48f, 0.01f);
    EXPECT_TRUE(inside({0.4f, 0.4f, 0}));  // tan(10.74 deg) * 3 = 0.57
    EXPECT_FALSE(inside({0.7f, 0, 0}));    // beside the beam
    EXPECT_FALSE(inside({0, 0, 6}));       // behind the lens, where the mirror image would be
    EXPECT_FALSE(inside({0.4f, 0.4f, 6}));
}

// The shadow maps' depth: near / distance along the beam's own axis (the reference's), x and y
// as the projector's; in float, a millimetre still tells apart at any distance in a venue.
TEST(ReversedDepth, IsTheNearPlaneOverTheDistanceAlongTheBeam) {
    std::mt19937 rng(99);
    std::uniform_real_distribution<float> angle(-180.0f, 180.0f), unit(-1.0f, 1.0f);
    for (int pose = 0; pose < 100; ++pose) {
        Spot s;
        s.position = {unit(rng) * 8, unit(rng) * 8, 2 + unit(rng) * 5};
        s.pan_deg = angle(rng);
        s.tilt_deg = angle(rng) * 0.75f;
        s.beam_angle_deg = 30.0f;
        const Projector p = make_projector(s, 1.0f, kVenue);
        const glm::mat4 reversed = reversed_depth(p.view_projection, p.range.near);
        const test::HeadAxes axes = reference_axes(s);
        for (const double d : {1.0, 4.0, 12.0, 30.0}) {
            const glm::dvec3 point = glm::dvec3(s.position) + d * axes.beam + 0.2 * d * axes.right;
            const glm::dvec4 a = glm::dmat4(reversed) * glm::dvec4(point, 1.0);
            const glm::dvec4 b = glm::dmat4(p.view_projection) * glm::dvec4(point, 1.0);
            EXPECT_NEAR(a.z / a.w, p.range.near / d, 1e-6 * p.range.near / d) << "pose " << pose << ", " << d << " m";
            EXPECT_EQ(glm::dvec3(a.x, a.y, a.w), glm::dvec3(b.x, b.y, b.w));
            const auto depth = [&](double along) {  // in float, as the GPU computes it
                const glm::vec4 c = reversed * glm::vec4(glm::vec3(point + along * axes.beam), 1.0f);
                return double(c.z / c.w);
            };
            const double step = p.range.near / d - p.range.near / (d + 1e-3);
            EXPECT_NEAR(depth(0.0) - depth(1e-3), step, 0.01 * step) << "pose " << pose << ", " << d << " m";
        }
    }
}

TEST(ClipRange, CoversTheWholeBounds) {
    const Aabb bounds{{-6, -4, -1}, {6, 4, 8}};
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> unit(-1, 1);
    for (int i = 0; i < 200; ++i) {
        const glm::vec3 eye{unit(rng) * 10, unit(rng) * 10, 3 + unit(rng) * 6};
        const glm::vec3 forward = glm::normalize(glm::vec3(unit(rng), unit(rng), unit(rng)) + glm::vec3(0, 0, 1e-3f));
        const ClipRange r = clip_range(eye, forward, bounds);
        EXPECT_GT(r.near, 0.0f);
        EXPECT_LT(r.near, r.far);
        for (int c = 0; c < 8; ++c) {
            const glm::vec3 corner{(c & 1) ? 6.f : -6.f, (c & 2) ? 4.f : -4.f, (c & 4) ? 8.f : -1.f};
            EXPECT_LE(glm::dot(corner - eye, forward), r.far);
        }
    }
}

TEST(Camera, LookingStraightDownHasAFiniteView) {
    Camera c;
    c.position = {0, 0, 20};
    c.target = {0, 0, 0};
    const glm::mat4 v = camera_view(c);
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) EXPECT_TRUE(std::isfinite(v[i][j]));
    // World +Y (upstage) is up in the picture.
    const glm::vec4 upstage = v * glm::vec4(0, 1, 0, 1);
    EXPECT_GT(upstage.y, 0.5f);
}

}  // namespace
}  // namespace previs
