// The renderer's pictures against CPU computations of the same pictures (reference_projection.hpp):
// the uv and gobo views of a plane lit through an asymmetric gobo, and the frustum test.
#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <cmath>
#include <numbers>
#include <vector>
#include <functional>
#include <iostream>
#include <string_view>
#include <glm/gtc/matrix_transform.hpp>
#include <memory>
#include <optional>

#include "previs/core/exposure.hpp"
#include "previs/core/fixture_model.hpp"
#include "previs/core/show.hpp"
#include "previs/io/gdtf_file.hpp"
#include "previs/io/image_file.hpp"
#include "previs/render/context.hpp"
#include "previs/render/renderer.hpp"
#include "gl_test_suite.hpp"
#include "reference_projection.hpp"
#include "test_images.hpp"

namespace previs {
namespace {

using test::Scene;

constexpr glm::ivec2 kSize{200, 150};

// The suite shares one context and renderer (gl_test_suite.hpp).
class RendererGLTest : public test::GlTestSuite {
protected:
    static Image render(const Scene& show, gl::ViewMode view) {
        renderer_->load(show);
        gl::OffscreenTarget target(kSize);
        test::drawn(renderer_->render(show, show.spots, show.venue.cameras.front(), {.size = kSize, .view = view},
                                      target.framebuffer()));
        return renderer_->read_scene();
    }
};

// A GL error fails the test it happens in (GlTestSuite's TearDown, expect_no_gl_errors): one
// provoked on purpose is seen by the checks, with its message, and taken back here.
TEST_F(RendererGLTest, AGlErrorIsSeenByTheChecks) {
    (void)gl::take_debug_errors();
    glEnable(0x7fff);                  // not a capability: GL_INVALID_ENUM
    const GLenum flag = glGetError();  // cleared, as the debug output leaves it set
    const gl::DebugErrors errors = gl::take_debug_errors();
    EXPECT_EQ(flag, GLenum(GL_INVALID_ENUM));
    ASSERT_EQ(errors.count, 1u);
    ASSERT_EQ(errors.messages.size(), 1u);
    EXPECT_NE(errors.messages[0].find("glEnable"), std::string::npos) << errors.messages[0];
    EXPECT_EQ(gl::take_debug_errors().count, 0u);  // taken: TearDown sees none
}

// A bold letter F on black, 48 x 64 (not square, so the aspect ratio is exercised too).
Image letter_f() {
    Image img(48, 64, 3);
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const bool stem = x >= 8 && x < 18 && y >= 6 && y < 58;
            const bool top = x >= 8 && x < 42 && y >= 6 && y < 16;
            const bool middle = x >= 8 && x < 32 && y >= 27 && y < 36;
            for (int c = 0; c < 3; ++c) img.at(x, y, c) = (stem || top || middle) ? 1.0f : 0.0f;
        }
    return img;
}

Image open_white(int size) {
    Image img(size, size, 3);
    std::fill(img.pixels.begin(), img.pixels.end(), 1.0f);
    return img;
}

Scene plane_show(const Image& gobo) {
    Scene show;
    show.house_lux = 0.0f;
    show.venue.materials.push_back({.name = "white", .albedo = glm::vec3(1.0f)});
    show.venue.meshes.push_back(make_plane({12, 12}));
    show.venue.objects.push_back({.name = "floor", .mesh = 0, .material = 0});
    show.venue.cameras.push_back(
        {.name = "above", .position = {0.5f, -0.5f, 6.0f}, .target = {0.4f, 1.2f, 0}, .fov_deg = 45});
    show.gobos.push_back({"test", gobo});
    Spot s;
    s.name = "spot";
    s.body_size = glm::vec3(0.0f);  // the pictures are of the light, not the fixture
    s.position = {0.3f, -0.2f, 4.0f};
    s.pan_deg = 25.0f;
    s.tilt_deg = 18.0f;
    s.beam_angle_deg = 40.0f;
    show.spots.push_back(s);
    return show;
}

// The world point seen through pixel (x, y) of this suite's pictures on the plane z = `height`.
std::optional<glm::dvec3> pixel_on_plane(const Camera& camera, int x, int y, double height, const Aabb& bounds) {
    return test::pixel_on_plane(camera, kSize, x, y, height, bounds);
}

// Share of the pixels on the plane that fall within the spot's gobo (where a mirrored or turned
// picture could differ) whose rendered value is within `tolerance` of `expected`. Pixels whose uv
// is within `margin` of the gobo's edge are left out: where the gobo is much minified, its mip
// levels blend in the black border.
double matching_share(const Image& image, const Scene& show, double tolerance,
                      const std::function<glm::dvec3(glm::dvec3)>& expected, double margin = 0.0) {
    const float aspect = show.gobos[show.spots[0].gobo_index].image.aspect();
    int on_plane = 0, matching = 0;
    for (int y = 0; y < kSize.y; ++y)
        for (int x = 0; x < kSize.x; ++x) {
            const auto p = pixel_on_plane(show.venue.cameras.front(), x, y, 0.0, show.venue.bounds());
            if (!p || std::abs(p->x) > 6 || std::abs(p->y) > 6) continue;
            const test::ReferenceUv r = test::reference_uv(show.spots[0], aspect, *p);
            if (!r.in_front || glm::any(glm::lessThan(r.uv, glm::dvec2(margin))) ||
                glm::any(glm::greaterThan(r.uv, glm::dvec2(1.0 - margin))))
                continue;
            ++on_plane;
            const glm::dvec3 e = expected(*p);
            const glm::dvec3 a(image.at(x, y, 0), image.at(x, y, 1), image.at(x, y, 2));
            if (glm::all(glm::lessThanEqual(glm::abs(a - e), glm::dvec3(tolerance)))) ++matching;
        }
    EXPECT_GT(on_plane, kSize.x * kSize.y / 8);
    return double(matching) / std::max(on_plane, 1);
}

TEST_F(RendererGLTest, UvViewMatchesTheCpuReference) {
    const Image gobo = letter_f();
    const Scene show = plane_show(gobo);
    const Image uv = render(show, gl::ViewMode::uv);
    const double share = matching_share(uv, show, 2e-3, [&](glm::dvec3 p) {
        const glm::dvec2 e = test::reference_uv(show.spots[0], gobo.aspect(), p).uv;
        return glm::dvec3(e, 0.0);
    });
    EXPECT_GE(share, 0.99);
}

TEST_F(RendererGLTest, GoboViewMatchesTheCpuReferenceAndNotAMirroredOrTurnedOne) {
    const Image gobo = letter_f();
    const Scene show = plane_show(gobo);
    const Image picture = render(show, gl::ViewMode::gobo);
    const auto sample = [&](glm::dvec2 uv) { return test::sample_bilinear_border(gobo, uv); };
    const auto uv_of = [&](glm::dvec3 p) { return test::reference_uv(show.spots[0], gobo.aspect(), p).uv; };

    EXPECT_GE(matching_share(picture, show, 0.03, [&](glm::dvec3 p) { return sample(uv_of(p)); }), 0.99);

    // The same comparison must fail for a gobo mirrored left-right, upside down, or turned.
    const double mirrored = matching_share(picture, show, 0.03, [&](glm::dvec3 p) {
        const glm::dvec2 uv = uv_of(p);
        return sample({1.0 - uv.x, uv.y});
    });
    const double flipped = matching_share(picture, show, 0.03, [&](glm::dvec3 p) {
        const glm::dvec2 uv = uv_of(p);
        return sample({uv.x, 1.0 - uv.y});
    });
    const double turned = matching_share(picture, show, 0.03, [&](glm::dvec3 p) {
        const glm::dvec2 uv = uv_of(p);
        return sample({1.0 - uv.x, 1.0 - uv.y});  // 180 degrees
    });
    EXPECT_LT(mirrored, 0.95);
    EXPECT_LT(flipped, 0.95);
    EXPECT_LT(turned, 0.95);

    // And the F is really there: a good part of the gobo's footprint is open.
    EXPECT_GT(matching_share(picture, show, 0.5, [](glm::dvec3) { return glm::dvec3(1.0); }), 0.2);
}

// A large gobo beside a 1 x 20000 strip: every layer of the gobo array is at most 1024 a side
// (one 4096 x 4096 gobo made each layer that size; the strip made them taller than GL allows, and
// nothing was lit), each image resampled into it, the projector keeping the image's aspect.
TEST_F(RendererGLTest, LargeGobosAreResampledIntoBoundedLayers) {
    // R runs with u, G with v (image rows top to bottom), B is constant: the picture is (u, v, 0.25).
    Image ramp(1600, 1200, 3);
    for (int y = 0; y < ramp.height; ++y)
        for (int x = 0; x < ramp.width; ++x) {
            ramp.at(x, y, 0) = (float(x) + 0.5f) / float(ramp.width);
            ramp.at(x, y, 1) = 1.0f - (float(y) + 0.5f) / float(ramp.height);
            ramp.at(x, y, 2) = 0.25f;
        }
    Scene show = plane_show(ramp);
    show.gobos.push_back({"strip", open_white(1)});
    show.gobos.back().image = Image(1, 20000, 3);
    EXPECT_EQ(gl::gobo_layer_size(show.gobos), glm::ivec2(1024, 1024));

    const Image picture = render(show, gl::ViewMode::gobo);
    const auto expected = [&](glm::dvec3 p) {
        return glm::dvec3(test::reference_uv(show.spots[0], ramp.aspect(), p).uv, 0.25);
    };
    EXPECT_GE(matching_share(picture, show, 0.03, expected, 0.03), 0.99);
    // The ramp is not symmetric: read the other way round it must not match.
    EXPECT_LT(matching_share(
                  picture, show, 0.03,
                  [&](glm::dvec3 p) {
                      const glm::dvec3 e = expected(p);
                      return glm::dvec3(1.0 - e.x, e.y, e.z);
                  },
                  0.03),
              0.5);
}

// A spot 1 m above a floor, under a ceiling 1 m above it. The ceiling is behind the lens, where
// the projection repeats mirrored (the `gobo` view shows it); the `clip` and `lit` views must
// leave it dark, and the floor outside the beam too. One camera looks up at the ceiling from
// below the spot, one down at the floor from above it.
TEST_F(RendererGLTest, GeometryBehindTheSpotOrOutsideItsFrustumIsUnlit) {
    Scene show;
    show.house_lux = 0.0f;
    show.venue.materials.push_back({.name = "white", .albedo = glm::vec3(1.0f)});
    show.venue.meshes.push_back(make_plane({8, 8}));
    show.venue.objects.push_back({.name = "floor", .mesh = 0, .material = 0});
    Transform ceiling;
    ceiling.position = {0, 0, 2};
    ceiling.rotation_deg = {180, 0, 0};  // facing down
    show.venue.objects.push_back({.name = "ceiling", .mesh = 0, .material = 0, .model = ceiling.matrix()});
    show.gobos.push_back({"open", open_white(256)});
    Spot s;
    s.name = "spot";
    s.body_size = glm::vec3(0.0f);  // the pictures are of the light, not the fixture
    s.position = {0, 0, 1};
    s.beam_angle_deg = 50.0f;
    s.field_angle_deg = 52.5f;  // the sharpest profile
    show.spots.push_back(s);

    struct Counts {
        int mirrored = 0, outside = 0, inside = 0;
    };
    const auto check = [&](Camera camera, double plane_z) {
        show.venue.cameras = {camera};
        const Image gobo = render(show, gl::ViewMode::gobo);
        const Image clip = render(show, gl::ViewMode::clip);
        const Image lit = render(show, gl::ViewMode::lit);
        Counts n;
        for (int y = 0; y < kSize.y; ++y)
            for (int x = 0; x < kSize.x; ++x) {
                const auto p = pixel_on_plane(camera, x, y, plane_z, show.venue.bounds());
                if (!p || std::abs(p->x) > 3.9 || std::abs(p->y) > 3.9) continue;
                const test::ReferenceUv r = test::reference_uv(s, 1.0, *p);
                const double edge = std::max(std::abs(r.uv.x - 0.5), std::abs(r.uv.y - 0.5));
                if (!r.in_front && edge < 0.45 && gobo.at(x, y, 0) > 0.5f) ++n.mirrored;
                if (!r.in_front || edge > 0.52) {  // behind the lens, or clearly beside the beam
                    ++n.outside;
                    EXPECT_EQ(clip.at(x, y, 0), 0.0f) << x << "," << y;
                    EXPECT_EQ(lit.at(x, y, 0), 0.0f) << x << "," << y;
                } else if (edge < 0.3) {  // clearly inside, and inside the round cone
                    ++n.inside;
                    EXPECT_GT(clip.at(x, y, 0), 0.9f) << x << "," << y;
                    EXPECT_GT(lit.at(x, y, 0), 0.0f) << x << "," << y;
                }
            }
        return n;
    };
    const Counts up = check({.name = "up", .position = {0.6f, -0.6f, 0.2f}, .target = {0, 0, 2}, .fov_deg = 90}, 2.0);
    EXPECT_GT(up.outside, 10000);
    EXPECT_GT(up.mirrored, 500);  // so the clip view really had something to remove
    EXPECT_EQ(up.inside, 0);
    const Counts down =
        check({.name = "down", .position = {0.6f, -0.6f, 1.8f}, .target = {0, 0, 0}, .fov_deg = 90}, 0.0);
    EXPECT_GT(down.outside, 5000);
    EXPECT_GT(down.inside, 300);
}

// A fixture without a lens (a hazer) is drawn as one box of its body size; a moving head of the
// same size is a base, a yoke and a head. Both lie on their side (mounting 90 deg about X: the
// base towards -Y, the head towards +Y) 0.5 m over a white floor lit by house light, seen from
// straight above. Where the box covers the floor beside the head, the moving head leaves it bare.
TEST_F(RendererGLTest, ABoxBodyFillsItsBoxWhereAMovingHeadLeavesTheFloor) {
    Scene show;
    show.house_lux = 100.0f;
    show.venue.materials.push_back({.name = "white", .albedo = glm::vec3(1.0f)});
    show.venue.meshes.push_back(make_plane({8, 8}));
    show.venue.objects.push_back({.name = "floor", .mesh = 0, .material = 0});
    // A post out of view, so that the venue's bounds (and the camera's depth range) reach above
    // the bodies.
    show.venue.meshes.push_back(make_box({0.2f, 0.2f, 2.0f}));
    show.venue.objects.push_back(
        {.name = "post", .mesh = 1, .material = 0, .model = glm::translate(glm::mat4(1.0f), {3.5f, 3.5f, 1.0f})});
    show.venue.cameras.push_back({.name = "above", .position = {0, 0.001f, 8}, .target = {0, 0, 0}, .fov_deg = 30});
    show.gobos.push_back({"open", open_white(16)});
    Spot s;
    s.name = "hazer";
    s.position = {0, 0, 0.5f};
    s.mounting_deg = {90, 0, 0};
    s.body_size = {1.0f, 0.5f, 1.0f};
    s.candela = 0.0f;
    s.intensity = 0.0f;
    s.body_is_box = true;
    show.spots.push_back(s);
    // The mean of the floor pixels whose point lies in [x0, x1] x [y0, y1].
    const auto mean_over = [&](const Image& lit, float x0, float x1, float y0, float y1) {
        double sum = 0.0;
        int n = 0;
        for (int y = 0; y < kSize.y; ++y)
            for (int x = 0; x < kSize.x; ++x) {
                const auto p = pixel_on_plane(show.venue.cameras[0], x, y, 0.0, show.venue.bounds());
                if (!p || p->x < x0 || p->x > x1 || p->y < y0 || p->y > y1) continue;
                sum += lit.at(x, y, 0);
                ++n;
            }
        EXPECT_GT(n, 20);
        return sum / std::max(n, 1);
    };
    const Image box = render(show, gl::ViewMode::lit);
    show.spots[0].body_is_box = false;
    const Image head = render(show, gl::ViewMode::lit);
    const double floor = mean_over(box, 1.0f, 2.0f, -1.0f, 1.0f);  // beside both bodies
    ASSERT_GT(floor, 0.0);
    // Beside the head (x 0.25..0.45, y 0.1..0.4): the box's, the bare floor's for the moving head.
    EXPECT_LT(mean_over(box, 0.25f, 0.45f, 0.1f, 0.4f), 0.5 * floor);
    EXPECT_NEAR(mean_over(head, 0.25f, 0.45f, 0.1f, 0.4f), floor, 0.02 * floor);
    // The base plate (y -0.48..-0.36) is both bodies'; the floor past the box's end (y 0.6..0.9)
    // neither's.
    EXPECT_LT(mean_over(box, -0.4f, 0.4f, -0.48f, -0.36f), 0.5 * floor);
    EXPECT_LT(mean_over(head, -0.4f, 0.4f, -0.48f, -0.36f), 0.5 * floor);
    EXPECT_NEAR(mean_over(box, -0.4f, 0.4f, 0.6f, 0.9f), floor, 0.02 * floor);
}

// The lit view's brightness on the beam axis follows the inverse-square law: E = I / d^2, and a
// white floor of roughness 1 returns E (1 + 0.04) / pi (Lambert plus the flat 4 % lobe).
TEST_F(RendererGLTest, LitViewFollowsInverseSquareAndLambert) {
    Image gobo = open_white(16);
    Scene show = plane_show(gobo);
    show.spots[0].pan_deg = 0;
    show.spots[0].tilt_deg = 0;
    show.spots[0].position = {0, 0, 4};
    show.spots[0].candela = 1000.0f;
    show.venue.materials[0].roughness = 1.0f;
    show.venue.cameras[0] = {.name = "above", .position = {0, 0.001f, 9}, .target = {0, 0, 0}, .fov_deg = 60};
    const Image lit = render(show, gl::ViewMode::lit);
    // The centre pixel looks at (about) the origin, 4 m straight below the lens.
    const float centre = lit.at(kSize.x / 2, kSize.y / 2, 0);
    const float expected = 1000.0f / 16.0f * 1.04f / 3.14159265f;
    EXPECT_NEAR(centre, expected, expected * 0.03f);
}


// A hung head seen from straight below, 3.835 m under its front cap (a 10 degree camera: 223.5
// px/m there): the lens, 0.8 of the head's 0.09 m radius, glows in the beam's colour at 150 cd/m^2
// at full over the body's house light; the rest of the cap and the base show the house light
// alone (albedo 0.18, the faces looking down get half the 10 lux); beyond the base, the black
// ceiling. The head follows the spot's colour and tilt from frame to frame.
TEST_F(RendererGLTest, AHeadsLensGlowsAsADiscOnItsFrontCap) {
    Scene show;
    show.house_lux = 10.0f;
    show.venue.materials.push_back({.name = "black", .albedo = glm::vec3(0.0f)});
    show.venue.meshes.push_back(make_plane({12, 12}));
    show.venue.objects.push_back({.name = "floor", .mesh = 0, .material = 0});  // the venue holds the camera
    show.venue.objects.push_back(
        {.name = "ceiling", .mesh = 0, .material = 0, .model = glm::translate(glm::mat4(1.0f), {0, 0, 8})});
    show.venue.cameras.push_back({.name = "below", .position = {0, 0.001f, 1}, .target = {0, 0, 5}, .fov_deg = 10});
    show.gobos.push_back({"open", open_white(16)});
    Spot s;
    s.name = "head";
    s.position = {0, 0, 5};
    s.body_size = {0.4f, 0.3f, 0.6f};  // head radius 0.09 m, length 0.33 m: the front cap at z = 4.835
    s.color = {1.0f, 0.5f, 0.25f};
    s.intensity = 0.8f;
    show.spots.push_back(s);
    renderer_->load(show);
    gl::OffscreenTarget target(kSize);
    const auto frame = [&](const Spot& spot) {
        test::drawn(renderer_->render(show, std::vector<Spot>{spot}, show.venue.cameras[0], {.size = kSize},
                                      target.framebuffer()));
        return renderer_->read_scene();
    };
    const double body = 0.18 / std::numbers::pi * 5.0;
    const auto expect_pixel = [&](const Image& image, int rows_from_centre, glm::dvec3 expected) {
        const int x = kSize.x / 2, y = kSize.y / 2 + rows_from_centre;
        const glm::dvec3 p(image.at(x, y, 0), image.at(x, y, 1), image.at(x, y, 2));
        EXPECT_NEAR(glm::distance(p, expected), 0.0, 1e-4 * (1.0 + glm::length(expected))) << rows_from_centre;
    };

    // Pixel centres 0.5, 12.5, 18.5, 26.5 and 40.5 px from the axis: the lens reaches 16.1 px,
    // the cap 20.1, the base (0.15 m, farther up) 30.6.
    // On the beam's axis the lens (0.8 of the head's radius: 0.072 m) is its 16,000 cd over its
    // area: 982,446 cd/m^2, times the filter.
    const double lens = 16000.0 / (std::numbers::pi * 0.072 * 0.072);
    const Image lit = frame(s);
    for (int row : {0, 12}) expect_pixel(lit, row, lens * glm::dvec3(1.0, 0.5, 0.25) + body);
    for (int row : {18, 26}) expect_pixel(lit, row, glm::dvec3(body));
    expect_pixel(lit, 40, glm::dvec3(0.0));

    s.color = {0.0f, 1.0f, 0.0f};
    expect_pixel(frame(s), 0, lens * glm::dvec3(0, 1, 0) + body);
    s.tilt_deg = 90.0f;  // the lens faces sideways: from below, the head's side
    expect_pixel(frame(s), 0, glm::dvec3(body));
}

// A light meter on the lit view: one spot of 1000 cd 4 m above a white floor of roughness 1, and
// house light. The camera looks straight down at the beam's axis.
struct MeterScene {
    Show show;
    std::vector<Spot> spots;
    Camera camera{.name = "above", .position = {0, 0.001f, 9}, .target = {0, 0, 0}, .fov_deg = 60};
};

MeterScene meter_scene() {
    MeterScene m;
    m.show.house_lux = 10.0f;
    m.show.exposure_ev100 = 6.0f;
    m.show.venue.materials.push_back({.name = "white", .albedo = glm::vec3(1.0f), .roughness = 1.0f});
    m.show.venue.meshes.push_back(make_plane({12, 12}));
    m.show.venue.objects.push_back({.name = "floor", .mesh = 0, .material = 0});
    m.show.venue.cameras.push_back(m.camera);
    m.show.gobos.push_back({"open", open_white(16)});
    Spot s;
    s.name = "spot";
    s.body_size = glm::vec3(0.0f);
    s.position = {0, 0, 4};
    s.beam_angle_deg = 40.0f;
    s.candela = 1000.0f;
    m.spots.push_back(s);
    return m;
}

// ACES fit and the sRGB curve as tonemap.frag applies them, for one value.
double display_value(double exposed) {
    const double x = exposed;
    const double aces = std::clamp(x * (2.51 * x + 0.03) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
    return aces <= 0.0031308 ? 12.92 * aces : 1.055 * std::pow(aces, 1.0 / 2.4) - 0.055;
}

// Illuminance on the axis: I / d^2 from the spot plus the house light from above (10 lux x (0.75
// + 0.25 n.z)); luminance: that times albedo / pi, plus the flat 4 % lobe of the spot's light.
TEST_F(RendererGLTest, TheMeterReadsLuminanceAndIlluminance) {
    const MeterScene m = meter_scene();
    renderer_->load(m.show);
    gl::OffscreenTarget target(kSize);
    test::drawn(renderer_->render(m.show, m.spots, m.camera, {.size = kSize}, target.framebuffer()));
    const auto centre = renderer_->read_scene_pixel(kSize / 2);
    ASSERT_TRUE(centre);
    const double spot_lux = 1000.0 / 16.0, lux = spot_lux + 10.0;
    EXPECT_NEAR(centre->w, lux, lux * 0.01);
    const double cd_m2 = lux / std::numbers::pi + spot_lux * 0.04 / std::numbers::pi;
    EXPECT_NEAR(luminance(glm::vec3(*centre)), cd_m2, cd_m2 * 0.01);
    // Outside the beam (4.8 m from it) only the house light; beyond the floor nothing.
    const auto beside = renderer_->read_scene_pixel({30, kSize.y / 2});
    ASSERT_TRUE(beside);
    EXPECT_NEAR(beside->w, 10.0, 1e-4);
    EXPECT_NEAR(beside->x, 10.0 / std::numbers::pi, 1e-4);
    EXPECT_EQ(renderer_->read_scene_pixel({0, 0}), glm::vec4(0.0f));
    EXPECT_EQ(renderer_->read_scene_pixel({-1, 0}), std::nullopt);
    EXPECT_EQ(renderer_->read_scene_pixel({0, kSize.y}), std::nullopt);
}

// The output pass exposes the scene by the frame's EV when given (else the show's): the
// displayed centre is the tone curve of its luminance times exposure_from_ev100.
TEST_F(RendererGLTest, TheFramesExposureOverridesTheShows) {
    const MeterScene m = meter_scene();
    renderer_->load(m.show);
    gl::OffscreenTarget target(kSize);
    for (const std::optional<float> ev : {std::optional<float>{}, std::optional(4.0f), std::optional(7.5f)}) {
        test::drawn(
            renderer_->render(m.show, m.spots, m.camera, {.size = kSize, .exposure_ev100 = ev}, target.framebuffer()));
        const float scene = renderer_->read_scene_pixel(kSize / 2)->x;
        const Image shown = target.read();
        const double expected = display_value(scene * exposure_from_ev100(ev.value_or(m.show.exposure_ev100)));
        EXPECT_NEAR(shown.at(kSize.x / 2, kSize.y / 2, 0), expected, 1.0 / 255.0) << ev.value_or(-99);
    }
}

// CIELAB hue (degrees) of a displayed sRGB colour or of a linear Rec. 709 one, as the CIE defines
// it (D65 white): what the standard look keeps and the per-channel fit does not.
double lab_hue(glm::dvec3 linear) {
    const glm::dmat3 to_xyz(0.4124564, 0.2126729, 0.0193339, 0.3575761, 0.7151522, 0.1191920, 0.1804375, 0.0721750,
                            0.9503041);
    const glm::dvec3 xyz = to_xyz * linear / glm::dvec3(0.95047, 1.0, 1.08883);
    const auto f = [](double t) { return t > 216.0 / 24389.0 ? std::cbrt(t) : (24389.0 / 27.0 * t + 16.0) / 116.0; };
    const double a = 500.0 * (f(xyz.x) - f(xyz.y)), b = 200.0 * (f(xyz.y) - f(xyz.z));
    const double h = std::atan2(b, a) * 180.0 / std::numbers::pi;
    return h < 0.0 ? h + 360.0 : h;
}
double srgb_decode(double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); }
double hue_difference(double a, double b) {
    const double d = std::abs(a - b);
    return std::min(d, 360.0 - d);
}

// A saturated light on a white floor (no house light) exposed from a tenth of display white to ten
// times it (its luminance as a white light of the same level would have): the standard look keeps
// its CIELAB hue within 5 degrees; the per-channel ACES fit turns amber yellow and deep blue cyan.
TEST_F(RendererGLTest, TheStandardLookKeepsASaturatedLightsHue) {
    MeterScene m = meter_scene();
    m.show.house_lux = 0.0f;
    struct Light {
        const char* name;
        glm::dvec3 srgb;  // 0..255, as a designer picks it
    };
    const Light lights[] = {{"red", {255, 0, 0}},
                            {"amber", {255, 110, 0}},
                            {"green", {0, 255, 0}},
                            {"deep blue", {0, 40, 255}}};
    double worst_standard = 0.0, worst_aces_amber = 0.0, worst_aces_blue = 0.0;
    for (const Light& light : lights) {
        const glm::dvec3 filter(srgb_decode(light.srgb.x / 255), srgb_decode(light.srgb.y / 255),
                                srgb_decode(light.srgb.z / 255));
        m.spots[0].color = glm::vec3(filter);
        const double hue = lab_hue(filter);
        renderer_->load(m.show);
        gl::OffscreenTarget target(kSize);
        test::drawn(renderer_->render(m.show, m.spots, m.camera, {.size = kSize}, target.framebuffer()));
        // The level of white light the floor's centre would show: its luminance through this filter.
        const double white =
            luminance(glm::vec3(*renderer_->read_scene_pixel(kSize / 2))) / luminance(glm::vec3(filter));
        for (const double times_white : {0.1, 0.3, 1.0, 3.0, 10.0}) {
            const float ev = float(std::log2(white / (1.2 * times_white)));
            for (const gl::DisplayLook look : {gl::DisplayLook::standard, gl::DisplayLook::aces}) {
                test::drawn(renderer_->render(m.show, m.spots, m.camera,
                                              {.size = kSize, .exposure_ev100 = ev, .look = look},
                                              target.framebuffer()));
                const Image shown = target.read();
                glm::dvec3 linear(0.0);
                for (int c = 0; c < 3; ++c) linear[c] = srgb_decode(shown.at(kSize.x / 2, kSize.y / 2, c));
                const double off = hue_difference(lab_hue(linear), hue);
                if (look == gl::DisplayLook::standard) {
                    EXPECT_LE(off, 5.0) << light.name << " at " << times_white << "x display white";
                    worst_standard = std::max(worst_standard, off);
                } else if (std::string_view(light.name) == "amber") {
                    worst_aces_amber = std::max(worst_aces_amber, off);
                } else if (std::string_view(light.name) == "deep blue") {
                    worst_aces_blue = std::max(worst_aces_blue, off);
                }
            }
        }
    }
    // The old look fails the same measure, so the measure can tell them apart.
    EXPECT_GT(worst_aces_amber, 10.0);
    EXPECT_GT(worst_aces_blue, 10.0);
    std::cout << "hue shift: standard at most " << worst_standard << " deg, aces amber " << worst_aces_amber
              << " deg, deep blue " << worst_aces_blue << " deg\n";
}

// A gobo white left of the middle, opaque right of it: a straight edge through the beam's axis.
Image half_gobo() {
    Image half(64, 64, 3);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 32; ++x)
            for (int c = 0; c < 3; ++c) half.pixels[(std::size_t(y) * 64 + x) * 3 + c] = 1.0f;
    return half;
}

// The mean absolute difference of linear luminance between `small` and `large` box-filtered down
// by `scale` to its size.
double error_against_box_filtered(const Image& small, const Image& large, int scale) {
    const auto pixel_luminance = [](const Image& image, int x, int y) {
        return luminance(glm::vec3(image.at(x, y, 0), image.at(x, y, 1), image.at(x, y, 2)));
    };
    double error = 0.0;
    for (int y = 0; y < small.height; ++y)
        for (int x = 0; x < small.width; ++x) {
            double box = 0.0;
            for (int j = 0; j < scale; ++j)
                for (int i = 0; i < scale; ++i) box += pixel_luminance(large, x * scale + i, y * scale + j);
            error += std::abs(pixel_luminance(small, x, y) - box / (scale * scale));
        }
    return error / (small.width * small.height);
}

// Anti-aliasing: a small frame of a turned plate under house light and a gobo's straight edge
// across it, at one sample and at 8, against the same frame drawn at 4x the size and box-filtered
// down (linear luminance): 8 samples come within a quarter of one sample's mean error.
TEST_F(RendererGLTest, SamplesAntiAliasAsALargerFrameBoxFiltered) {
    MeterScene m = meter_scene();
    m.show.venue.meshes[0] = make_plane({5, 4});
    m.show.venue.objects[0].model = glm::rotate(glm::mat4(1.0f), glm::radians(20.0f), glm::vec3(0, 0, 1));
    m.show.gobos.push_back({"half", half_gobo()});
    m.spots[0].gobo_index = 1;
    m.spots[0].optics.gobo_rotation_deg = 35.0f;
    renderer_->load(m.show);
    const auto draw = [&](glm::ivec2 size, int samples) {
        gl::OffscreenTarget target(size);
        test::drawn(
            renderer_->render(m.show, m.spots, m.camera, {.size = size, .samples = samples}, target.framebuffer()));
        return renderer_->read_scene();
    };
    constexpr glm::ivec2 kSmall{64, 48};
    constexpr int kScale = 4;
    const Image large = draw(kSmall * kScale, 1);
    const auto mean_error = [&](const Image& small) { return error_against_box_filtered(small, large, kScale); };
    const double one = mean_error(draw(kSmall, 1)), eight = mean_error(draw(kSmall, 8));
    EXPECT_LE(eight, one / 4.0);
    std::cout << "mean error against 4x box-filtered: 1 sample " << one << " cd/m^2, 8 samples " << eight << "\n";

    // The later samples shade again only at the first one's edges (edge_mask.frag): as near the
    // larger frame as shading every pixel at every sample (an edge pixel that a later sample does not
    // draw is empty there, as at the first: missing that, 8 samples' error was 0.0149, not 0.0061).
    gl::OffscreenTarget target(kSmall);
    test::drawn(renderer_->render(m.show, m.spots, m.camera, {.size = kSmall, .samples = 8, .shade_every_sample = true},
                                  target.framebuffer()));
    const double every = mean_error(renderer_->read_scene());
    EXPECT_LE(eight, every * 1.05 + 1e-6);
    std::cout << "shading every pixel at every sample: " << every << " cd/m^2\n";
}

// The later samples shade again where the first one bends (edge_mask.frag), not where it only
// slopes: inside a beam whose light falls off smoothly across the whole view no pixel is marked,
// and a gobo's straight edge across it marks a band along the edge, a few pixels wide.
TEST_F(RendererGLTest, LaterSamplesShadeAgainAtEdgesNotAlongASmoothFalloff) {
    MeterScene m = meter_scene();
    m.camera = {.name = "close", .position = {0, 0.001f, 2}, .target = {0, 0, 0}, .fov_deg = 30};
    m.show.venue.cameras[0] = m.camera;
    m.show.gobos.push_back({"half", half_gobo()});
    m.spots[0].beam_angle_deg = 20.0f;
    m.spots[0].field_angle_deg = 40.0f;
    renderer_->load(m.show);
    constexpr glm::ivec2 kSmall{64, 48};
    gl::OffscreenTarget target(kSmall);
    const auto edge_share = [&](const std::vector<Spot>& spots) {
        auto stats = renderer_->render(m.show, spots, m.camera, {.size = kSmall, .profile = true, .samples = 8},
                                       target.framebuffer());
        EXPECT_TRUE(stats.has_value());
        return stats ? stats->edge_share : -1.0;
    };
    // The view, 1.4 m across the floor 4 m below the lens, spans 10 degrees either side of the
    // axis of a beam of 20 degrees (field 40): the light falls to under half at its sides, by up to
    // about 4 % a pixel, and bends by less than 0.4 % across one (a first difference marked most of it).
    const double smooth = edge_share(m.spots);
    EXPECT_LT(smooth, 0.02);  // a few pixels at the profile's pointed peak on the axis (first differences: all)
    // There the kept first sample, seen a fifth of a pixel off the centre, is moved back to it
    // (recentre.frag): 8 samples come as near the 4x frame box-filtered as one sample at the centre.
    const auto draw = [&](glm::ivec2 size, int samples) {
        gl::OffscreenTarget into(size);
        test::drawn(
            renderer_->render(m.show, m.spots, m.camera, {.size = size, .samples = samples}, into.framebuffer()));
        return renderer_->read_scene();
    };
    const Image large = draw(kSmall * 4, 1);
    const auto mean_error = [&](const Image& small) { return error_against_box_filtered(small, large, 4); };
    const double one = mean_error(draw(kSmall, 1)), eight = mean_error(draw(kSmall, 8));
    EXPECT_LE(eight, one * 1.5);  // kept as the first sample saw it: 0.044 cd/m^2 off, one sample 0.0009
    std::vector<Spot> cut = m.spots;
    cut[0].gobo_index = 1;
    cut[0].optics.gobo_rotation_deg = 35.0f;
    const double edge = edge_share(cut);
    EXPECT_GT(edge, 0.03);  // at least a pixel either side of a line about 60 pixels long
    EXPECT_LT(edge, 0.3);   // first differences: 0.55, the beam's whole lit half
    std::cout << "edge share: smooth falloff " << smooth << ", a gobo's edge across the view " << edge
              << "; along the falloff, mean error against 4x box-filtered: 1 sample " << one << " cd/m^2, 8 samples "
              << eight << "\n";
}

// Progressive anti-aliasing (the window's still picture): 4 samples one a frame end as the
// 4-sample frame, texel for texel; after 2 the picture is their mean (between the first sample's
// and the whole); a frame of one sample between them leaves the sum alone; a resize starts again.
TEST_F(RendererGLTest, ProgressiveSamplesEndAsTheWholeFrame) {
    MeterScene m = meter_scene();
    m.show.venue.objects[0].model = glm::rotate(glm::mat4(1.0f), glm::radians(20.0f), glm::vec3(0, 0, 1));
    renderer_->load(m.show);
    constexpr glm::ivec2 kSmall{64, 48};
    gl::OffscreenTarget target(kSmall), other(kSmall * 2);
    const auto draw = [&](gl::FrameSettings settings, gl::OffscreenTarget& into) {
        auto stats = renderer_->render(m.show, m.spots, m.camera, settings, into.framebuffer());
        EXPECT_TRUE(stats.has_value());
        return stats ? stats->samples_in_picture : 0;
    };
    EXPECT_EQ(draw({.size = kSmall, .samples = 4}, target), 4);
    const Image whole = renderer_->read_scene();
    EXPECT_EQ(draw({.size = kSmall, .samples = 4, .progressive_sample = 0}, target), 1);
    const Image first = renderer_->read_scene();
    EXPECT_EQ(draw({.size = kSmall}, target), 1);  // a plain frame in between
    EXPECT_EQ(draw({.size = kSmall, .samples = 4, .progressive_sample = 1}, target), 2);
    EXPECT_EQ(draw({.size = kSmall, .samples = 4, .progressive_sample = 2}, target), 3);
    EXPECT_EQ(draw({.size = kSmall, .samples = 4, .progressive_sample = 3}, target), 4);
    const Image last = renderer_->read_scene();
    ASSERT_EQ(last.pixels.size(), whole.pixels.size());
    EXPECT_EQ(last.pixels, whole.pixels);
    EXPECT_NE(first.pixels, whole.pixels);  // one sample is not the anti-aliased picture
    // A resize loses the sum: asked for sample 1, the renderer starts again at 0.
    EXPECT_EQ(draw({.size = kSmall * 2}, other), 1);
    EXPECT_EQ(draw({.size = kSmall, .samples = 4, .progressive_sample = 1}, target), 1);
    EXPECT_EQ(renderer_->read_scene().pixels, first.pixels);
}

// The display transform's names, as --look takes them.
TEST(DisplayLookTest, NamesRoundTrip) {
    EXPECT_EQ(gl::parse_display_look("standard"), gl::DisplayLook::standard);
    EXPECT_EQ(gl::parse_display_look("aces"), gl::DisplayLook::aces);
    EXPECT_EQ(gl::parse_display_look("agx"), std::nullopt);
    EXPECT_EQ(gl::display_look_name(gl::DisplayLook::aces), "aces");
}

// The sampled grid holds the scene's texels (luminance and illuminance) at the grid's pixel
// centres: a 200 x 150 frame on an 8 x 6 grid, texels (12 + 25 i, 12 + 25 j).
TEST_F(RendererGLTest, TheSampledGridIsTheScenesTexelsAtItsCentres) {
    MeterScene m = meter_scene();
    m.spots[0].position = {0.7f, -0.4f, 3.0f};  // off centre, so the grid is not symmetric
    renderer_->load(m.show);
    gl::OffscreenTarget target(kSize);
    test::drawn(renderer_->render(m.show, m.spots, m.camera, {.size = kSize}, target.framebuffer()));
    const Image grid = renderer_->sample_scene({8, 6});
    ASSERT_EQ(grid.width, 8);
    ASSERT_EQ(grid.height, 6);
    ASSERT_EQ(grid.channels, 4);
    float lo = 1e30f, hi = 0.0f;
    for (int j = 0; j < 6; ++j)
        for (int i = 0; i < 8; ++i) {
            const glm::vec4 texel = *renderer_->read_scene_pixel({12 + 25 * i, 12 + 25 * j});
            for (int c = 0; c < 4; ++c) EXPECT_EQ(grid.at(i, j, c), texel[c]) << i << "," << j << " " << c;
            lo = std::min(lo, texel.x);
            hi = std::max(hi, texel.x);
        }
    EXPECT_GT(hi, 2.0f * lo);  // the beam is on the grid
}


// A real GDTF's gobo (the Robe Viva's "G03 (Whirls)", an image with no symmetry) is projected as
// the CPU reference projects it, and not mirrored, flipped or turned: the wheel image's up is
// the head's +Y, as GDTF and previs both have it.
TEST_F(RendererGLTest, ARealGdtfGoboIsProjectedTheRightWayRound) {
    auto type = io::load_gdtf_type(std::filesystem::path(PREVIS_SOURCE_DIR) /
                                   "tests/data/exchange/Robe@Robin_Viva_CMY@libMVRgdtf-BugInChannelSetDmxJumps.gdtf");
    ASSERT_TRUE(type) << type.error().message;
    ASSERT_EQ(type->gobo_wheels.size(), 2u);
    const WheelSlot& whirls = type->gobo_wheels[1].slots[3];
    ASSERT_EQ(whirls.name, "G03 (Whirls)");
    const Gobo* image = type->find_gobo_image(whirls.gobo);
    ASSERT_NE(image, nullptr);
    // Filtered down to 64 x 64 (a box filter), so that the picture's texels are few: the
    // comparison is of the image's orientation, not of the mip levels GL picks.
    const Image& full = image->image;
    Image gobo(64, 64, 3);
    const int f = full.width / 64;
    ASSERT_EQ(full.width, 64 * f);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x)
            for (int c = 0; c < 3; ++c) {
                float sum = 0.0f;
                for (int dy = 0; dy < f; ++dy)
                    for (int dx = 0; dx < f; ++dx) sum += full.at(x * f + dx, y * f + dy, c);
                gobo.at(x, y, c) = sum / float(f * f);
            }
    const Scene show = plane_show(gobo);
    const Image picture = render(show, gl::ViewMode::gobo);
    const auto sample = [&](glm::dvec2 uv) { return test::sample_bilinear_border(gobo, uv); };
    const auto uv_of = [&](glm::dvec3 p) { return test::reference_uv(show.spots[0], gobo.aspect(), p).uv; };
    const auto share = [&](auto transform) {
        return matching_share(
            picture, show, 0.08, [&](glm::dvec3 p) { return sample(transform(uv_of(p))); }, 0.02);
    };
    EXPECT_GE(share([](glm::dvec2 uv) { return uv; }), 0.97);
    EXPECT_LT(share([](glm::dvec2 uv) { return glm::dvec2(1.0 - uv.x, uv.y); }), 0.85);
    EXPECT_LT(share([](glm::dvec2 uv) { return glm::dvec2(uv.x, 1.0 - uv.y); }), 0.85);
    EXPECT_LT(share([](glm::dvec2 uv) { return glm::dvec2(1.0 - uv.x, 1.0 - uv.y); }), 0.85);
}

// A GDTF's own model (the Robe Viva's base, yoke and head meshes) is drawn where its geometry puts
// it: seen from the side against a black wall, the body's pixels lie within the silhouette of
// its meshes' vertices posed on the CPU (an independent projection of every vertex), fill a good
// part of it, and follow the tilt.
TEST_F(RendererGLTest, AGdtfModelIsDrawnWhereItsGeometryPutsIt) {
    auto type = io::load_gdtf_type(std::filesystem::path(PREVIS_SOURCE_DIR) /
                                   "tests/data/exchange/Robe@Robin_Viva_CMY@libMVRgdtf-BugInChannelSetDmxJumps.gdtf");
    ASSERT_TRUE(type) << type.error().message;
    ASSERT_TRUE(type->model);
    Scene show;
    show.house_lux = 50.0f;
    show.venue.materials.push_back({.name = "black", .albedo = glm::vec3(0.0f)});
    show.venue.meshes.push_back(make_plane({12, 12}));
    show.venue.objects.push_back({.name = "floor", .mesh = 0, .material = 0});
    // A post out of view, so that the venue's bounds (and the camera's depth range) reach the body.
    show.venue.meshes.push_back(make_box({0.2f, 0.2f, 6.0f}));
    show.venue.objects.push_back(
        {.name = "post", .mesh = 1, .material = 0, .model = glm::translate(glm::mat4(1.0f), {-5.0f, 5.0f, 3.0f})});
    show.venue.cameras.push_back(
        {.name = "side", .position = {3.0f, 0.0f, 3.0f}, .target = {0, 0, 3.0f}, .fov_deg = 20});
    show.gobos.push_back({"open", open_white(16)});
    Spot s;
    s.name = "viva";
    s.model = type->model;
    s.pivot = {0, 0, 3.0f};
    s.body_size = type->body_size;
    s.candela = 0.0f;
    s.intensity = 0.0f;
    const glm::mat4 view_projection =
        camera_projection(show.venue.cameras[0], float(kSize.x) / float(kSize.y), show.venue.bounds()) *
        camera_view(show.venue.cameras[0]);
    for (float tilt : {0.0f, 90.0f}) {
        SCOPED_TRACE(tilt);
        s.tilt_deg = tilt;
        const ModelPose pose = model_pose(*s.model, s.pivot, s.mounting_deg, s.pan_deg, s.tilt_deg);
        s.position = glm::vec3(pose.head * glm::vec4(s.model->lens_in_head(), 1.0f));
        show.spots = {s};
        const Image lit = render(show, gl::ViewMode::lit);
        if (std::getenv("PREVIS_TEST_IMAGES")) {
            Image marked = lit;
            (void)io::save_image(test::test_images_dir() / ("gdtf_model_tilt_" + std::to_string(int(tilt)) + ".png"),
                                 marked);
        }
        // Every triangle rasterised on the CPU (pixel centres inside it), grown by a pixel: the
        // silhouette can only be within.
        std::vector<bool> inside(std::size_t(kSize.x * kSize.y), false);
        int projected = 0;
        const auto mark = [&](const Mesh& mesh, const glm::mat4& model) {
            std::vector<glm::vec2> px;
            for (const Vertex& v : mesh.vertices) {
                const glm::vec4 clip = view_projection * model * glm::vec4(v.position, 1.0f);
                const glm::vec2 ndc = glm::vec2(clip) / clip.w;
                px.push_back({(ndc.x * 0.5f + 0.5f) * float(kSize.x), (0.5f - 0.5f * ndc.y) * float(kSize.y)});
            }
            for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
                const glm::vec2 a = px[mesh.indices[t]], b = px[mesh.indices[t + 1]], c = px[mesh.indices[t + 2]];
                const auto edge = [](glm::vec2 p, glm::vec2 q, glm::vec2 r) {
                    return (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x);
                };
                const float area = edge(a, b, c);
                if (std::abs(area) < 1e-6f) continue;
                const int x0 = std::max(0, int(std::floor(std::min({a.x, b.x, c.x})))),
                          x1 = std::min(kSize.x - 1, int(std::ceil(std::max({a.x, b.x, c.x}))));
                const int y0 = std::max(0, int(std::floor(std::min({a.y, b.y, c.y})))),
                          y1 = std::min(kSize.y - 1, int(std::ceil(std::max({a.y, b.y, c.y}))));
                for (int y = y0; y <= y1; ++y)
                    for (int x = x0; x <= x1; ++x) {
                        const glm::vec2 p(float(x) + 0.5f, float(y) + 0.5f);
                        const float w0 = edge(b, c, p) / area, w1 = edge(c, a, p) / area, w2 = edge(a, b, p) / area;
                        if (w0 < -0.02f || w1 < -0.02f || w2 < -0.02f) continue;
                        for (int dy = -1; dy <= 1; ++dy)
                            for (int dx = -1; dx <= 1; ++dx)
                                if (x + dx >= 0 && x + dx < kSize.x && y + dy >= 0 && y + dy < kSize.y)
                                    inside[std::size_t((y + dy) * kSize.x + x + dx)] = true;
                    }
            }
            projected += int(mesh.vertices.size());
        };
        mark(s.model->base, pose.base);
        mark(s.model->yoke, pose.yoke);
        mark(s.model->head, pose.head);
        // The lens: a disc of the beam's radius, 5 mm thick, just ahead of the beam's geometry.
        const glm::mat4 lens = pose.head * s.model->beam_in_head;
        mark(make_cylinder(s.model->lens_radius, 0.005f), glm::translate(lens, {0, 0, -0.005f}));
        ASSERT_GT(projected, 100);
        int body = 0, outside = 0, hull = 0;
        int top = kSize.y, bottom = -1;
        for (int y = 0; y < kSize.y; ++y)
            for (int x = 0; x < kSize.x; ++x) {
                const bool lit_px = lit.at(x, y, 0) > 0.05f;
                body += lit_px;
                if (lit_px && !inside[std::size_t(y * kSize.x + x)]) ++outside;
                if (lit_px) top = std::min(top, y), bottom = std::max(bottom, y);
                hull += inside[std::size_t(y * kSize.x + x)];
            }
        EXPECT_GT(body, 400);
        EXPECT_EQ(outside, 0);
        EXPECT_GT(double(body), 0.7 * double(hull));
        // Tilted 90 degrees the head lies along the view's depth or across it, never as tall as hung.
        if (tilt == 0.0f) {
            EXPECT_GT(bottom - top, kSize.y / 4);
        }
    }
}

}  // namespace
}  // namespace previs
