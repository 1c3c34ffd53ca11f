// The renderer's pictures of whole rigs against CPU computations of the same pictures
// (reference_projection.hpp): lit views of several spots (and of 64, through the tile culling),
// shadows (of thin occluders far off too) and their caching, and the optics: gobo rotation,
// prism, iris, second gobo wheel; and rigs larger than the old 1,024 spots: thousands of dark
// ones change no pixel, 2,048 lit ones all arrive, shadow maps go to the first lit spots only.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <glm/gtc/matrix_transform.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "previs/core/show.hpp"
#include "previs/render/context.hpp"
#include "previs/render/renderer.hpp"
#include "previs/render/shadow_maps.hpp"
#include "previs/render/spot_buffer.hpp"
#include "gl_test_suite.hpp"
#include "test_pictures.hpp"
#include "reference_projection.hpp"

namespace previs {
namespace {

using test::Scene;
using test::Share;
using test::filled;
using test::pixel;

constexpr glm::ivec2 kSize{256, 192};

// The suite shares one context and renderer (gl_test_suite.hpp).
class RigRenderGLTest : public test::GlTestSuite {
protected:
    // Loads the show and draws it from its first camera.
    static Image render(const Scene& show, gl::ViewMode view, bool shadows = true, glm::ivec2 size = kSize) {
        renderer_->load(show);
        gl::OffscreenTarget target(size);
        gl::FrameSettings settings{.size = size, .view = view, .debug_spot = 0, .shadows = shadows};
        settings.bodies = false;  // the fixtures' own bodies would hide parts of the floor
        test::drawn(renderer_->render(show, show.spots, show.venue.cameras.front(), settings, target.framebuffer()));
        return renderer_->read_scene();
    }
};

// ---------------------------------------------------------------------------------------------
// Gobo images, made here.

// A bold letter F (no symmetry at all: any mirror or turn changes it), stem on the left, bar on
// top of the image.
Image letter_f(int w, int h) {
    return filled(w, h, [](double u, double v) {
        const double x = u * 48, y = v * 64;
        const bool stem = x >= 8 && x < 18 && y >= 6 && y < 58;
        const bool top = x >= 8 && x < 42 && y >= 6 && y < 16;
        const bool middle = x >= 8 && x < 32 && y >= 27 && y < 36;
        return glm::vec3((stem || top || middle) ? 1.0f : 0.0f);
    });
}

// Round dots of colour `c` on a 4 x 3 grid (not the same turned by 90 degrees).
Image dot_pattern(int w, int h, glm::vec3 c) {
    return filled(w, h, [c, w, h](double u, double v) {
        const double cu = (std::floor(u * 4) + 0.5) / 4, cv = (std::floor(v * 3) + 0.5) / 3;
        const double du = (u - cu) * w, dv = (v - cv) * h;  // texels
        const double r = 0.35 * std::min(w / 4.0, h / 3.0);
        return du * du + dv * dv < r * r ? c : glm::vec3(0.0f);
    });
}

Image centred_dot(int size, double radius_texels) {
    return filled(size, size, [=](double u, double v) {
        const double du = (u - 0.5) * size, dv = (v - 0.5) * size;
        return glm::vec3(du * du + dv * dv < radius_texels * radius_texels ? 1.0f : 0.0f);
    });
}

Image open_white(int size) {
    return filled(size, size, [](double, double) { return glm::vec3(1.0f); });
}

// ---------------------------------------------------------------------------------------------
// Shows and pixels.

constexpr double kFloorHalf = 6.0;

// A white floor of 12 x 12 m (roughness as given), seen by `camera`; no house light.
Scene floor_show(const Camera& camera, float roughness = 1.0f) {
    Scene show;
    show.house_lux = 0.0f;
    show.venue.materials.push_back({.name = "white", .albedo = glm::vec3(1.0f), .roughness = roughness});
    show.venue.meshes.push_back(make_plane({2 * kFloorHalf, 2 * kFloorHalf}));
    show.venue.objects.push_back({.name = "floor", .mesh = 0, .material = 0});
    show.venue.cameras.push_back(camera);
    return show;
}

Camera above(glm::vec3 target, float height, float fov_deg) {
    return {.name = "above", .position = target + glm::vec3(0, 0.001f, height), .target = target, .fov_deg = fov_deg};
}


// The floor point under pixel (x, y), if the pixel sees the floor (ignoring what stands on it).
std::optional<glm::dvec3> floor_point(const Scene& show, glm::ivec2 size, int x, int y) {
    const auto p = test::pixel_on_plane(show.venue.cameras.front(), size, x, y, 0.0, show.venue.bounds());
    if (!p || std::abs(p->x) > kFloorHalf - 0.05 || std::abs(p->y) > kFloorHalf - 0.05) return std::nullopt;
    return p;
}

// The lit view against `expected` (cd/m^2 per floor point): a pixel matches when every channel
// lies within 3 % of the expected value plus `floor` (the filtering's rounding where the
// picture is dark). Pixels where both are below `floor` are left out (nothing to compare).
Share lit_share(const Image& picture, const Scene& show, glm::ivec2 size, double floor,
                const std::function<glm::dvec3(glm::dvec3)>& expected) {
    Share s;
    for (int y = 0; y < size.y; ++y)
        for (int x = 0; x < size.x; ++x) {
            const auto p = floor_point(show, size, x, y);
            if (!p) continue;
            const glm::dvec3 e = expected(*p), a = pixel(picture, x, y);
            const double peak = std::max({e.x, e.y, e.z, a.x, a.y, a.z});
            if (peak <= floor) continue;
            ++s.considered;
            if (glm::all(glm::lessThanEqual(glm::abs(a - e), 0.03 * e + floor))) ++s.matching;
        }
    return s;
}

// A debug view (uv, gobo, clip) of spot 0 against `expected` (a function of the spot's gobo
// uv), over the floor pixels that fall within the gobo (uv in [0, 1]), each channel within
// `tolerance`.
Share view_share(const Image& picture, const Scene& show, glm::ivec2 size, double tolerance,
                 const std::function<glm::dvec3(glm::dvec2)>& expected) {
    const Spot& spot = show.spots[0];
    const float aspect = show.gobos[spot.gobo_index].image.aspect();
    Share s;
    for (int y = 0; y < size.y; ++y)
        for (int x = 0; x < size.x; ++x) {
            const auto p = floor_point(show, size, x, y);
            if (!p) continue;
            const test::ReferenceUv r = test::reference_uv(spot, aspect, *p);
            if (!r.in_front || glm::any(glm::lessThan(r.uv, glm::dvec2(0))) ||
                glm::any(glm::greaterThan(r.uv, glm::dvec2(1))))
                continue;
            ++s.considered;
            if (glm::all(glm::lessThanEqual(glm::abs(pixel(picture, x, y) - expected(r.uv)), glm::dvec3(tolerance))))
                ++s.matching;
        }
    return s;
}

double max_value(const Image& image) {
    return image.pixels.empty() ? 0.0 : *std::max_element(image.pixels.begin(), image.pixels.end());
}

// ---------------------------------------------------------------------------------------------
// 1. The lit view: every spot's light through its gobo, summed, as scene.frag computes it.

glm::dvec3 expected_luminance(const Scene& show, glm::dvec3 p) {
    const Material& m = show.venue.materials[0];
    glm::dvec3 sum(0.0);
    for (const Spot& s : show.spots)
        sum += test::reference_luminance(s, show.gobos[s.gobo_index].image, p, {0, 0, 1},
                                         glm::dvec3(show.venue.cameras.front().position), glm::dvec3(m.albedo),
                                         m.roughness);
    return sum;
}

// Two spots, an F and a dot pattern (non-square gobos of one size), different colours, tilted
// so that distance, N.L and the cone all vary, overlapping in the middle; a glossy floor so
// that the specular lobe counts. Magnified gobos (a pixel covers less than a texel), so the
// GPU samples level 0 as the bilinear reference does.
TEST_F(RigRenderGLTest, TwoSpotsWithTheirGobosAndColoursMatchTheCpuLighting) {
    Scene show = floor_show(above({0, 0, 0}, 5.5f, 45.0f), 0.6f);
    show.gobos.push_back({"f", letter_f(48, 64)});
    show.gobos.push_back({"dots", dot_pattern(48, 64, glm::vec3(1.0f))});
    Spot a;
    a.name = "a";
    a.position = {-0.5f, -0.2f, 4.0f};
    a.pan_deg = 20.0f;
    a.tilt_deg = -6.0f;
    a.beam_angle_deg = 40.0f;
    a.color = {1.0f, 0.35f, 0.1f};
    a.gobo_index = 0;
    Spot b;
    b.name = "b";
    b.position = {0.6f, 0.2f, 4.2f};
    b.pan_deg = -35.0f;
    b.tilt_deg = 5.0f;
    b.beam_angle_deg = 36.0f;
    b.color = {0.15f, 0.55f, 1.0f};
    b.intensity = 0.8f;
    b.candela = 30000.0f;
    b.gobo_index = 1;
    show.spots = {a, b};

    const Image lit = render(show, gl::ViewMode::lit);
    double peak = 0.0;
    int both = 0;
    for (int y = 0; y < kSize.y; ++y)
        for (int x = 0; x < kSize.x; ++x)
            if (const auto p = floor_point(show, kSize, x, y)) {
                const glm::dvec3 e = expected_luminance(show, *p);
                peak = std::max({peak, e.x, e.y, e.z});
                if (test::reference_luminance(a, show.gobos[0].image, *p, {0, 0, 1}, {0, 0, 5.5}, {1, 1, 1}, 1).x > 1 &&
                    test::reference_luminance(b, show.gobos[1].image, *p, {0, 0, 1}, {0, 0, 5.5}, {1, 1, 1}, 1).z > 1)
                    ++both;
            }
    ASSERT_GT(peak, 10.0);
    EXPECT_GT(both, 100);  // the beams overlap: the sum is exercised
    const Share s = lit_share(lit, show, kSize, 2e-3 * peak, [&](glm::dvec3 p) { return expected_luminance(show, p); });
    EXPECT_GT(s.considered, kSize.x * kSize.y / 8);
    EXPECT_GE(s.value(), 0.99) << s.matching << " of " << s.considered;
}

// 64 small spots of different colours all over the floor (two mask words a tile): the tile
// culling must keep every spot wherever its light falls.
TEST_F(RigRenderGLTest, SixtyFourSpotsAllArriveThroughTheTileCulling) {
    constexpr glm::ivec2 size{320, 240};
    Scene show = floor_show(above({0, 0, 0}, 9.0f, 50.0f));
    show.gobos.push_back({"open", open_white(4)});  // 4 texels: magnified everywhere
    for (int i = 0; i < 64; ++i) {
        Spot s;
        s.name = "spot" + std::to_string(i);
        s.position = {-3.5f + float(i % 8), -3.5f + float(i / 8), 3.6f + 0.1f * float(i % 5)};
        s.pan_deg = 37.0f * float(i);
        s.tilt_deg = 4.0f * float(i % 3);
        s.beam_angle_deg = 11.0f + float(i % 4);
        const float hue = float(i) / 64.0f * 6.0f;
        s.color =
            glm::clamp(glm::vec3(std::abs(hue - 3.0f) - 1.0f, 2.0f - std::abs(hue - 2.0f), 2.0f - std::abs(hue - 4.0f)),
                       0.05f, 1.0f);
        s.candela = 5000.0f + 100.0f * float(i);
        show.spots.push_back(s);
    }
    const Image lit = render(show, gl::ViewMode::lit, true, size);

    double peak = 0.0;
    std::vector<int> lit_pixels(64, 0);  // pixels where spot i is the brightest (each is seen)
    for (int y = 0; y < size.y; ++y)
        for (int x = 0; x < size.x; ++x)
            if (const auto p = floor_point(show, size, x, y)) {
                const glm::dvec3 e = expected_luminance(show, *p);
                peak = std::max({peak, e.x, e.y, e.z});
                for (int i = 0; i < 64; ++i) {
                    Spot white = show.spots[i];
                    white.color = glm::vec3(1.0f);
                    if (test::reference_luminance(white, show.gobos[0].image, *p, {0, 0, 1}, {0, 0, 9}, {1, 1, 1}, 1)
                            .x > 10)
                        ++lit_pixels[i];
                }
            }
    for (int i = 0; i < 64; ++i) EXPECT_GT(lit_pixels[i], 50) << "spot " << i << " is not in the picture";
    const Share s = lit_share(lit, show, size, 2e-3 * peak, [&](glm::dvec3 p) { return expected_luminance(show, p); });
    EXPECT_GT(s.considered, size.x * size.y / 5);
    EXPECT_GE(s.value(), 0.99) << s.matching << " of " << s.considered;
    // A spot culled from one tile would leave a block of pixels short of light: stricter than
    // the share above, no pixel may lack a tenth of its light.
    int short_of_light = 0;
    for (int y = 0; y < size.y; ++y)
        for (int x = 0; x < size.x; ++x)
            if (const auto p = floor_point(show, size, x, y)) {
                const glm::dvec3 e = expected_luminance(show, *p), a = pixel(lit, x, y);
                short_of_light += glm::any(glm::lessThan(a, 0.9 * e - 2e-3 * peak));
            }
    EXPECT_EQ(short_of_light, 0);
}

// ---------------------------------------------------------------------------------------------
// 2. Shadows.

constexpr glm::dvec3 kBoxCentre{0.5, 0.1, 2.0};
constexpr double kBoxHalf = 0.3;

// A spot straight down from 4 m, a 0.6 m box at 2 m between it and the floor (off the axis,
// so that its shadow and the part of the floor it hides from the camera lie apart).
Scene shadow_show() {
    Scene show =
        floor_show({.name = "above", .position = {3.0f, 1.0f, 9.0f}, .target = {0.5f, 0.0f, 0.0f}, .fov_deg = 45});
    show.venue.meshes.push_back(make_box(glm::vec3(2 * kBoxHalf)));
    show.venue.objects.push_back(
        {.name = "box", .mesh = 1, .material = 0, .model = glm::translate(glm::mat4(1.0f), glm::vec3(kBoxCentre))});
    show.gobos.push_back({"open", open_white(8)});
    Spot s;
    s.name = "down";
    s.position = {0.0f, 0.0f, 4.0f};
    s.beam_angle_deg = 70.0f;
    show.spots.push_back(s);
    return show;
}

// What the reference says of each pixel of shadow_show's lit view, for the spots in show.spots
// (the box spot among them): its floor's luminance without the box's shadow, and its kind: 0 not
// compared (off the floor, hidden by the box, dim, or within 2 pixels of an outline or of the
// picture's edge), 1 lit, 2 in the box's shadow.
struct BoxShadowReference {
    std::vector<int> kind;
    std::vector<double> expected;
};

BoxShadowReference box_shadow_reference(const Scene& show, const Spot& box_spot) {
    const glm::dvec3 lo = kBoxCentre - kBoxHalf, hi = kBoxCentre + kBoxHalf;
    const glm::dvec3 eye(show.venue.cameras[0].position), lens(box_spot.position);
    BoxShadowReference r{std::vector<int>(std::size_t(kSize.x) * kSize.y, 0),
                         std::vector<double>(std::size_t(kSize.x) * kSize.y, 0.0)};
    double peak = 0.0;
    for (int y = 0; y < kSize.y; ++y)
        for (int x = 0; x < kSize.x; ++x) {
            const auto p = floor_point(show, kSize, x, y);
            if (!p) continue;
            const std::size_t i = std::size_t(y) * kSize.x + x;
            r.expected[i] = expected_luminance(show, *p).x;
            peak = std::max(peak, r.expected[i]);
            if (test::segment_hits_box(*p, eye, lo, hi)) continue;
            r.kind[i] = test::segment_hits_box(*p, lens, lo, hi) ? 2 : 1;
        }
    for (std::size_t i = 0; i < r.kind.size(); ++i)
        if (r.expected[i] < 0.2 * peak) r.kind[i] = 0;
    std::vector<int> kind(r.kind.size(), 0);
    for (int y = 2; y < kSize.y - 2; ++y)
        for (int x = 2; x < kSize.x - 2; ++x) {
            const std::size_t i = std::size_t(y) * kSize.x + x;
            bool edge = false;
            for (int dy = -2; dy <= 2; ++dy)
                for (int dx = -2; dx <= 2; ++dx) edge |= r.kind[std::size_t(y + dy) * kSize.x + x + dx] != r.kind[i];
            if (!edge) kind[i] = r.kind[i];
        }
    r.kind = std::move(kind);
    return r;
}

struct BoxShadowPicture {
    int lit = 0, shadowed = 0;  // pixels compared, by the reference's verdict
    Share accuracy;             // lit ones within 3 % of the reference, shadowed ones under 5 %
};

BoxShadowPicture compare_box_shadow(const Image& picture, const BoxShadowReference& reference) {
    BoxShadowPicture r;
    for (std::size_t i = 0; i < reference.kind.size(); ++i) {
        if (reference.kind[i] == 0) continue;
        const double value = picture.at(int(i) % kSize.x, int(i) / kSize.x, 0), e = reference.expected[i];
        ++r.accuracy.considered;
        if (reference.kind[i] == 2) {
            ++r.shadowed;
            r.accuracy.matching += value < 0.05 * e;
        } else {
            ++r.lit;
            r.accuracy.matching += std::abs(value - e) <= 0.03 * e;
        }
    }
    return r;
}

TEST_F(RigRenderGLTest, ABoxShadowsTheFloorWhereTheRayToTheLensHitsIt) {
    const Scene show = shadow_show();
    const BoxShadowReference reference = box_shadow_reference(show, show.spots[0]);
    const BoxShadowPicture with = compare_box_shadow(render(show, gl::ViewMode::lit, true), reference);
    EXPECT_GT(with.shadowed, 500);
    EXPECT_GT(with.lit, 5000);
    EXPECT_GE(with.accuracy.value(), 0.99) << with.accuracy.matching << " of " << with.accuracy.considered;
    // Without shadows, the floor under the box is lit.
    const Image off = render(show, gl::ViewMode::lit, false);
    Share without;
    for (std::size_t i = 0; i < reference.kind.size(); ++i)
        if (reference.kind[i] == 2) {
            ++without.considered;
            without.matching += std::abs(off.at(int(i) % kSize.x, int(i) / kSize.x, 0) - reference.expected[i]) <=
                                0.03 * reference.expected[i];
        }
    EXPECT_GE(without.value(), 0.99) << without.matching << " of " << without.considered;
}

// Thin occluders standing on the floor 4, 8 and 12 m from the spot: the floor just past their
// foot is as dark as the rays to the lens say at every distance (a shadow bias that grows with
// the distance lights a strip there), and the lit floor beside them, which the beam grazes,
// shows no acne.

constexpr double kSpotHeight = 4.0;

// A spot 4 m up at the origin, aimed past the foot of a box of `size` (width along x, thickness
// along y, height) standing on the floor with its lit face at y = `distance`; a camera on the
// far side looks down at the foot.
Scene occluder_show(double distance, glm::dvec3 size) {
    const auto d = float(distance);
    Scene show = floor_show(
        {.name = "past", .position = {0.25f, d + 1.0f, 1.0f}, .target = {0.0f, d + 0.3f, 0.0f}, .fov_deg = 45});
    show.venue.meshes[0] = make_plane({16.0f, d + 10.0f});  // from behind the spot to past the box
    show.venue.objects[0].model = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, d / 2.0f + 2.0f, 0.0f));
    show.venue.meshes.push_back(make_box(glm::vec3(size)));
    const glm::vec3 centre(0.0f, d + float(size.y) / 2.0f, float(size.z) / 2.0f);
    show.venue.objects.push_back(
        {.name = "occluder", .mesh = 1, .material = 0, .model = glm::translate(glm::mat4(1.0f), centre)});
    show.gobos.push_back({"open", open_white(8)});
    Spot s;
    s.name = "behind";
    s.position = {0.0f, 0.0f, float(kSpotHeight)};
    s.tilt_deg = float(glm::degrees(std::atan2(distance + 0.3, kSpotHeight)));  // towards +Y
    s.beam_angle_deg = 30.0f;
    show.spots.push_back(s);
    return show;
}

struct OccluderPicture {
    int lit = 0, shadowed = 0;  // floor pixels compared, by the reference's verdict
    int wrong = 0;              // lit where the reference shadows, or dark where it lights
    double leak = 0.0;          // metres past the foot of the farthest floor lit in the shadow
    Share lit_accuracy;         // lit pixels clear of the outlines within 3 % of the reference
};

// `picture`, the lit view of occluder_show, against the reference: a floor pixel is shadowed
// where the ray from it to the lens passes through the box, and counts as lit in the picture
// above half the unshadowed luminance. Only the pixels next to an outline (of the shadow, the
// box or the beam's bright part) are left out of the masks; brightness is compared 2 pixels clear.
OccluderPicture compare_occluder(const Image& picture, const Scene& show, double distance, glm::dvec3 size) {
    const glm::dvec3 lo(-size.x / 2, distance, 0.0), hi(size.x / 2, distance + size.y, size.z);
    const Camera& camera = show.venue.cameras[0];
    const glm::dvec3 eye(camera.position), lens(show.spots[0].position);
    std::vector<int> kind(std::size_t(kSize.x) * kSize.y, 0);  // 0 not compared, 1 lit, 2 shadowed
    std::vector<double> expected(kind.size(), 0.0);
    std::vector<double> past_foot(kind.size(), 0.0);
    double peak = 0.0;
    for (int y = 0; y < kSize.y; ++y)
        for (int x = 0; x < kSize.x; ++x) {
            const auto p = test::pixel_on_plane(camera, kSize, x, y, 0.0, show.venue.bounds());
            if (!p || test::segment_hits_box(*p, eye, lo, hi)) continue;
            const std::size_t i = std::size_t(y) * kSize.x + x;
            expected[i] = expected_luminance(show, *p).x;
            past_foot[i] = p->y - hi.y;
            peak = std::max(peak, expected[i]);
            kind[i] = test::segment_hits_box(*p, lens, lo, hi) ? 2 : 1;
        }
    for (std::size_t i = 0; i < kind.size(); ++i)
        if (expected[i] < 0.2 * peak) kind[i] = 0;
    const auto near_outline = [&](int x, int y, int r) {
        const int k = kind[std::size_t(y) * kSize.x + x];
        for (int dy = -r; dy <= r; ++dy)
            for (int dx = -r; dx <= r; ++dx) {
                const int nx = std::clamp(x + dx, 0, kSize.x - 1), ny = std::clamp(y + dy, 0, kSize.y - 1);
                if (kind[std::size_t(ny) * kSize.x + nx] != k) return true;
            }
        return false;
    };

    OccluderPicture r;
    for (int y = 0; y < kSize.y; ++y)
        for (int x = 0; x < kSize.x; ++x) {
            const std::size_t i = std::size_t(y) * kSize.x + x;
            if (kind[i] == 0) continue;
            if (near_outline(x, y, 1)) continue;
            const double value = picture.at(x, y, 0), e = expected[i];
            const bool lit = value > 0.5 * e;
            ++(kind[i] == 1 ? r.lit : r.shadowed);
            r.wrong += lit != (kind[i] == 1);
            if (kind[i] == 2 && lit) r.leak = std::max(r.leak, past_foot[i]);
            if (kind[i] == 1 && !near_outline(x, y, 2)) {
                ++r.lit_accuracy.considered;
                r.lit_accuracy.matching += std::abs(value - e) <= 0.03 * e;
            }
        }
    return r;
}

// A wall 2 cm thick and higher than the lens: all the floor past it is in its shadow.
TEST_F(RigRenderGLTest, AThinWallShadowsAllTheFloorPastItsFootAtAnyDistance) {
    const glm::dvec3 wall(16.0, 0.02, 5.0);
    for (const double distance : {4.0, 8.0, 12.0}) {
        SCOPED_TRACE(testing::Message() << "wall " << distance << " m from the spot");
        const Scene show = occluder_show(distance, wall);
        const OccluderPicture r = compare_occluder(render(show, gl::ViewMode::lit), show, distance, wall);
        EXPECT_GT(r.shadowed, 20000);
        EXPECT_EQ(r.lit, 0);
        EXPECT_EQ(r.wrong, 0) << "lit up to " << r.leak << " m past the foot";
    }
}

// A flat 2 cm thick, 0.6 m wide and 1.5 m high: its shadow runs out of the picture, the floor
// beside it is lit right up to it.
TEST_F(RigRenderGLTest, AThinFlatShadowsTheFloorPastItsFootAndLightsBesideItAtAnyDistance) {
    const glm::dvec3 flat(0.6, 0.02, 1.5);
    for (const double distance : {4.0, 8.0, 12.0}) {
        SCOPED_TRACE(testing::Message() << "flat " << distance << " m from the spot");
        const Scene show = occluder_show(distance, flat);
        const OccluderPicture r = compare_occluder(render(show, gl::ViewMode::lit), show, distance, flat);
        EXPECT_GT(r.shadowed, 5000);
        EXPECT_GT(r.lit, 5000);
        EXPECT_EQ(r.wrong, 0) << "lit up to " << r.leak << " m past the foot";
        EXPECT_GE(r.lit_accuracy.value(), 0.99) << r.lit_accuracy.matching << " of " << r.lit_accuracy.considered;
    }
}

// The junction of a thin wall and the floor seen from close by, behind the wall: the floor past its
// foot is in its shadow right up to it. (A slope bias on the floor's own depths in the map pushed
// the grazed floor in front of the wall behind the floor past it, lighting a strip there up to a
// shadow texel wide, about 1 mm a metre from the lens.) No floor pixel past the foot may show more
// than 2 % of the open beam's light there.
TEST_F(RigRenderGLTest, TheFloorIsShadowedRightUpToTheFootOfAWall) {
    const glm::dvec3 wall(16.0, 0.005, 5.0);  // a 5 mm flat
    for (const double distance : {2.0, 4.0, 8.0, 12.0}) {
        SCOPED_TRACE(testing::Message() << "wall " << distance << " m from the spot");
        Scene show = occluder_show(distance, wall);
        const auto foot = float(distance + wall.y);
        show.venue.cameras[0] = {.name = "foot",
                                 .position = {0.1f, foot + 0.3f, 0.25f},
                                 .target = {0.0f, foot + 0.02f, 0.0f},
                                 .fov_deg = 20};
        const Image picture = render(show, gl::ViewMode::lit);
        const Camera& camera = show.venue.cameras[0];
        const glm::dvec3 lo(-wall.x / 2, distance, 0.0), hi(wall.x / 2, foot, wall.z);
        int floor = 0;
        double worst = 0.0, worst_past = 0.0;  // the brightest share of the open beam, and where
        for (int y = 0; y < kSize.y; ++y)
            for (int x = 0; x < kSize.x; ++x) {
                const auto p = test::pixel_on_plane(camera, kSize, x, y, 0.0, show.venue.bounds());
                if (!p || p->y <= hi.y || test::segment_hits_box(*p, glm::dvec3(camera.position), lo, hi)) continue;
                const double open = expected_luminance(show, *p).x;
                if (open <= 0.0) continue;
                ++floor;
                const double share = picture.at(x, y, 0) / open;
                if (share > worst) worst = share, worst_past = p->y - hi.y;
            }
        EXPECT_GT(floor, kSize.x * kSize.y / 4);
        EXPECT_LE(worst, 0.02) << "at " << worst_past * 1000.0 << " mm past the foot";
    }
}

// ---------------------------------------------------------------------------------------------
// 3. Shadow caching: a layer is redrawn only when its projector changes or the venue is loaded.

TEST_F(RigRenderGLTest, ShadowLayersAreRedrawnOnlyWhenTheirProjectorChanges) {
    Scene show = shadow_show();
    Spot second = show.spots[0];
    second.position = {-1.5f, 0.5f, 4.0f};
    second.tilt_deg = 15.0f;
    Spot third = show.spots[0];
    third.position = {1.5f, -0.5f, 3.5f};
    third.pan_deg = 90.0f;
    third.tilt_deg = -10.0f;
    show.spots.push_back(second);
    show.spots.push_back(third);
    const Camera& camera = show.venue.cameras[0];
    const gl::FrameSettings settings{.size = kSize, .view = gl::ViewMode::lit, .debug_spot = 0, .shadows = true};
    // Fixture bodies stay on (the default): they move with pan and tilt but cast no shadows, so
    // they must not invalidate any layer either.
    gl::OffscreenTarget target(kSize);
    const auto frame = [&](const std::vector<Spot>& spots) {
        return test::drawn(renderer_->render(show, spots, camera, settings, target.framebuffer()))
            .shadow_layers_rendered;
    };

    renderer_->load(show);
    std::vector<Spot> spots = show.spots;
    EXPECT_EQ(frame(spots), 3);
    EXPECT_EQ(frame(spots), 0);
    spots[1].pan_deg += 10.0f;
    EXPECT_EQ(frame(spots), 1);
    EXPECT_EQ(frame(spots), 0);
    spots[2].color = {1.0f, 0.0f, 0.0f};  // neither colour nor dimmer moves a projector
    spots[2].intensity = 0.5f;
    EXPECT_EQ(frame(spots), 0);
    renderer_->load(show);
    EXPECT_EQ(frame(spots), 3);
    EXPECT_EQ(frame(spots), 0);
}

// While the window's view moves, a moving spot's map is drawn into a corner of its layer, a share
// of its side (FrameSettings::shadow_share): the box's shadow is still where the reference puts
// it, also where the layer held the spot's whole map from another pose before (texels the coarse
// map's reads must not reach). A frame at a larger share draws the map again, a smaller one keeps
// it, and at 1 the picture is the one a whole map gives from the start, byte for byte.
TEST_F(RigRenderGLTest, AMovingSpotsCoarseShadowMapShadowsWhereTheReferenceDoes) {
    Scene show = shadow_show();
    Spot& spot = show.spots[0];
    const Spot home = spot;
    gl::OffscreenTarget target(kSize);
    gl::FrameSettings settings{
        .size = kSize, .view = gl::ViewMode::lit, .debug_spot = 0, .shadows = true, .bodies = false};
    const auto frame = [&](float share) {
        settings.shadow_share = share;
        return test::drawn(renderer_->render(show, show.spots, show.venue.cameras[0], settings, target.framebuffer()))
            .shadow_layers_rendered;
    };

    renderer_->load(show);
    spot.pan_deg = 40.0f;  // the whole map from elsewhere first
    spot.tilt_deg = 25.0f;
    EXPECT_EQ(frame(1.0f), 1);
    spot.pan_deg = home.pan_deg;
    spot.tilt_deg = home.tilt_deg;
    EXPECT_EQ(frame(0.25f), 1);
    const Image coarse = renderer_->read_scene();
    const BoxShadowPicture r = compare_box_shadow(coarse, box_shadow_reference(show, spot));
    EXPECT_GT(r.shadowed, 500);
    EXPECT_GT(r.lit, 5000);
    EXPECT_GE(r.accuracy.value(), 0.98) << r.accuracy.matching << " of " << r.accuracy.considered;

    EXPECT_EQ(frame(0.25f), 0);  // unmoved: kept
    EXPECT_EQ(frame(0.5f), 1);   // finer asked for: drawn again
    EXPECT_EQ(frame(0.25f), 0);  // a finer map than asked for is kept
    // Refined whole between frames (the window, waiting to settle), within the texels given.
    const auto side = std::size_t(gl::ShadowMaps::size_for(1));
    EXPECT_EQ(renderer_->refine_shadows(show.spots, settings, side * side - 1), 1);
    EXPECT_EQ(renderer_->refine_shadows(show.spots, settings, side * side), 0);
    EXPECT_EQ(frame(1.0f), 0);
    const Image whole = renderer_->read_scene();
    EXPECT_NE(whole.pixels, coarse.pixels);  // the coarse map's edge is its own
    renderer_->load(show);
    EXPECT_EQ(frame(1.0f), 1);
    EXPECT_EQ(renderer_->read_scene().pixels, whole.pixels);
}

// A dark spot (dimmer, luminous intensity or colour 0) gets no layer drawn until it lights; then
// its layer is drawn unless it still holds the spot's projector from before it went dark.
TEST_F(RigRenderGLTest, DarkSpotsGetTheirShadowLayersDrawnOnlyOnceTheyLight) {
    const Scene show = shadow_show();
    const Spot lit = show.spots[0];
    std::vector<Spot> spots(3, lit);
    spots[1].position = {-1.5f, 0.5f, 4.0f};
    spots[2].position = {1.5f, -0.5f, 3.5f};
    spots[0].intensity = 0.0f;
    spots[1].candela = 0.0f;
    spots[2].color = glm::vec3(0.0f);
    gl::OffscreenTarget target(kSize);
    const gl::FrameSettings settings{.size = kSize, .view = gl::ViewMode::lit, .debug_spot = 0, .shadows = true};
    const auto frame = [&] {
        return test::drawn(renderer_->render(show, spots, show.venue.cameras[0], settings, target.framebuffer()))
            .shadow_layers_rendered;
    };

    renderer_->load(show);
    EXPECT_EQ(frame(), 0);  // a blackout draws no shadows
    spots[1].candela = lit.candela;
    EXPECT_EQ(frame(), 1);  // the spot that lit
    EXPECT_EQ(frame(), 0);
    spots[0].intensity = 0.5f;
    spots[2].color = {0.0f, 0.2f, 0.0f};
    EXPECT_EQ(frame(), 2);
    EXPECT_EQ(frame(), 0);
    spots[0].intensity = 0.0f;  // dark, then moved in the dark: drawn when it lights again
    EXPECT_EQ(frame(), 0);
    spots[0].tilt_deg = 20.0f;
    EXPECT_EQ(frame(), 0);
    spots[0].intensity = 1.0f;
    EXPECT_EQ(frame(), 1);
    spots[2].color = glm::vec3(0.0f);  // dark and lit again where it was: its layer still holds it
    EXPECT_EQ(frame(), 0);
    spots[2].color = glm::vec3(1.0f);
    EXPECT_EQ(frame(), 0);
}

// The box's shadow is where the reference puts it after its spot went dark, moved in the dark
// and lit again (a layer left from before would put it where the spot was). A second spot, dark
// throughout, comes first: it must take nothing from the picture nor from the culling of the
// spot after it.
TEST_F(RigRenderGLTest, ASpotThatLightsAfterMovingInTheDarkShadowsWhereTheReferenceDoes) {
    Scene show = shadow_show();
    Spot dark = show.spots[0];
    dark.position = {-1.0f, 0.5f, 4.0f};
    dark.intensity = 0.0f;
    show.spots.insert(show.spots.begin(), dark);
    Spot& spot = show.spots[1];
    const Spot home = spot;
    gl::OffscreenTarget target(kSize);
    const gl::FrameSettings settings{
        .size = kSize, .view = gl::ViewMode::lit, .debug_spot = 0, .shadows = true, .bodies = false};
    const auto frame = [&] {
        return test::drawn(renderer_->render(show, show.spots, show.venue.cameras[0], settings, target.framebuffer()))
            .shadow_layers_rendered;
    };

    renderer_->load(show);
    spot.pan_deg = 40.0f;  // the box's shadow elsewhere
    spot.tilt_deg = 25.0f;
    EXPECT_EQ(frame(), 1);
    spot.intensity = 0.0f;
    EXPECT_EQ(frame(), 0);
    EXPECT_EQ(max_value(renderer_->read_scene()), 0.0);  // no house light: a blackout is black
    spot.pan_deg = home.pan_deg;
    spot.tilt_deg = home.tilt_deg;
    EXPECT_EQ(frame(), 0);
    EXPECT_EQ(max_value(renderer_->read_scene()), 0.0);
    spot.intensity = home.intensity;
    EXPECT_EQ(frame(), 1);
    const BoxShadowPicture r = compare_box_shadow(renderer_->read_scene(), box_shadow_reference(show, spot));
    EXPECT_GT(r.shadowed, 500);
    EXPECT_GT(r.lit, 5000);
    EXPECT_GE(r.accuracy.value(), 0.99) << r.accuracy.matching << " of " << r.accuracy.considered;
}

// ---------------------------------------------------------------------------------------------
// 4. Gobo rotation.

// A hung spot at pan = tilt = 0 looks straight down with the gobo's up along world +Y and its
// right along world +X. Seen from the lens looking down (the camera above looks the same way,
// with the same up and right), the picture is not mirrored: a turn counter-clockwise as seen
// from the lens is counter-clockwise on the floor seen from above (from +X towards +Y).
Scene rotation_show(const Image& gobo) {
    Scene show = floor_show(above({0.3f, -0.2f, 0}, 7.0f, 45.0f));
    show.gobos.push_back({"gobo", gobo});
    Spot s;
    s.name = "spot";
    s.position = {0.3f, -0.2f, 4.0f};
    s.beam_angle_deg = 40.0f;
    show.spots.push_back(s);
    return show;
}

TEST_F(RigRenderGLTest, GoboRotationTurnsThePictureCounterClockwiseAsSeenFromTheLens) {
    const Image gobo = letter_f(32, 32);  // 32 texels over 2.9 m: magnified
    Scene show = rotation_show(gobo);
    show.spots[0].optics.gobo_rotation_deg = 90.0f;
    const Image picture = render(show, gl::ViewMode::gobo);
    const auto turned = [&](double deg) {
        return [&gobo, deg](glm::dvec2 uv) {
            return test::sample_bilinear_border(gobo, test::reference_turned_uv(uv, deg));
        };
    };
    const Share s = view_share(picture, show, kSize, 0.03, turned(90));
    EXPECT_GT(s.considered, kSize.x * kSize.y / 8);
    EXPECT_GE(s.value(), 0.99) << s.matching << " of " << s.considered;
    EXPECT_LT(view_share(picture, show, kSize, 0.03, turned(0)).value(), 0.90);
    EXPECT_LT(view_share(picture, show, kSize, 0.03, turned(180)).value(), 0.90);
    EXPECT_LT(view_share(picture, show, kSize, 0.03, turned(-90)).value(), 0.90);

    // And in world terms, independent of uv: the unturned F (stem left = -X, bar on top = +Y)
    // has its weight at (-X, +Y) of the axis; turned from +X towards +Y by 90 degrees, at
    // (-X, -Y).
    glm::dvec2 weight(0.0);
    double total = 0.0;
    for (int y = 0; y < kSize.y; ++y)
        for (int x = 0; x < kSize.x; ++x)
            if (const auto p = floor_point(show, kSize, x, y)) {
                const glm::dvec2 r = glm::dvec2(*p) - glm::dvec2(0.3, -0.2);
                if (glm::length(r) > 1.5) continue;  // the gobo's square is 2.9 m wide
                weight += double(picture.at(x, y, 0)) * r;
                total += picture.at(x, y, 0);
            }
    ASSERT_GT(total, 100.0);
    weight /= total;
    EXPECT_LT(weight.x, -0.05);
    EXPECT_LT(weight.y, -0.05);
}

// A gobo image that is not square turns rigidly, as a real gobo does: u spans its width, v its
// height, and the turn keeps lengths.
TEST_F(RigRenderGLTest, ANonSquareGoboTurnsRigidly) {
    const Image gobo = letter_f(24, 32);
    Scene show = rotation_show(gobo);
    show.spots[0].optics.gobo_rotation_deg = 30.0f;
    const Image picture = render(show, gl::ViewMode::gobo);
    const Share s = view_share(picture, show, kSize, 0.03, [&](glm::dvec2 uv) {
        return test::sample_bilinear_border(gobo, test::reference_turned_uv(uv, 30.0, gobo.aspect()));
    });
    EXPECT_GE(s.value(), 0.99) << s.matching << " of " << s.considered;
}

// A moving head's aperture is round: a gobo image twice as wide as high fills the projector's
// frustum (the profile's cutoff high, twice as wide), but the lit view keeps only the round cone
// of the cutoff, as the reference's profile does. The debug views show the whole frustum.
TEST_F(RigRenderGLTest, AWideGoboIsCutToTheRoundCutoffOfItsProfile) {
    Scene show = floor_show(above({0, 0, 0}, 7.0f, 60.0f));
    show.gobos.push_back({"wide", filled(16, 8, [](double, double) { return glm::vec3(1.0f); })});
    Spot s;
    s.name = "down";
    s.position = {0.0f, 0.0f, 4.0f};
    s.beam_angle_deg = 40.0f;
    s.field_angle_deg = 42.0f;  // the sharpest profile: cut off at 21.5 deg from the axis
    show.spots.push_back(s);
    const Image lit = render(show, gl::ViewMode::lit);
    const Image clip = render(show, gl::ViewMode::clip);
    const double cutoff = test::ReferenceProfile(s).frustum_half();
    EXPECT_NEAR(glm::degrees(cutoff), 21.48, 0.01);

    double peak = 0.0;
    int outside_cone = 0, dark = 0, clipped_open = 0;  // in the frustum, off the cone
    for (int y = 0; y < kSize.y; ++y)
        for (int x = 0; x < kSize.x; ++x)
            if (const auto p = floor_point(show, kSize, x, y)) {
                peak = std::max(peak, expected_luminance(show, *p).x);
                const glm::dvec2 uv = test::reference_uv(s, 2.0, *p).uv;
                const glm::dvec3 to_point = glm::normalize(*p - glm::dvec3(s.position));
                // Clear of the border by a texel (the bilinear lookup blends it in).
                const bool in_frustum =
                    glm::all(glm::greaterThan(uv, glm::dvec2(0.07))) && glm::all(glm::lessThan(uv, glm::dvec2(0.93)));
                if (!in_frustum || -to_point.z > std::cos(cutoff + glm::radians(0.5))) continue;
                ++outside_cone;
                dark += lit.at(x, y, 0) == 0.0f;
                clipped_open += clip.at(x, y, 0) > 0.99f;
            }
    EXPECT_GT(outside_cone, 2000);
    EXPECT_EQ(dark, outside_cone);
    EXPECT_EQ(clipped_open, outside_cone);
    const Share share =
        lit_share(lit, show, kSize, 2e-3 * peak, [&](glm::dvec3 p) { return expected_luminance(show, p); });
    EXPECT_GT(share.considered, 2000);
    EXPECT_GE(share.value(), 0.99) << share.matching << " of " << share.considered;
}

// ---------------------------------------------------------------------------------------------
// 5. Prism.

struct Blob {
    int pixels = 0;
    glm::dvec2 uv{0.0};  // weighted centre, in the spot's gobo uv (without the prism's spread)
};

// The 4-connected bright parts of the picture on the floor (brighter than `threshold`).
std::vector<Blob> bright_blobs(const Image& picture, const Scene& show, glm::ivec2 size, double threshold) {
    const Spot& spot = show.spots[0];
    std::vector<int> label(std::size_t(size.x) * size.y, -1);
    const auto bright = [&](int x, int y) {
        return x >= 0 && y >= 0 && x < size.x && y < size.y && picture.at(x, y, 0) > threshold &&
               floor_point(show, size, x, y).has_value();
    };
    std::vector<Blob> blobs;
    for (int y = 0; y < size.y; ++y)
        for (int x = 0; x < size.x; ++x) {
            if (label[std::size_t(y) * size.x + x] >= 0 || !bright(x, y)) continue;
            Blob b;
            double weight = 0.0;
            std::vector<glm::ivec2> stack{{x, y}};
            label[std::size_t(y) * size.x + x] = int(blobs.size());
            while (!stack.empty()) {
                const glm::ivec2 q = stack.back();
                stack.pop_back();
                const double w = picture.at(q.x, q.y, 0);
                const glm::dvec3 p = *floor_point(show, size, q.x, q.y);
                b.uv += w * test::reference_uv(spot, 1.0, p).uv;
                weight += w;
                ++b.pixels;
                for (const glm::ivec2 d : {glm::ivec2(1, 0), glm::ivec2(-1, 0), glm::ivec2(0, 1), glm::ivec2(0, -1)}) {
                    const glm::ivec2 n = q + d;
                    if (!bright(n.x, n.y) || label[std::size_t(n.y) * size.x + n.x] >= 0) continue;
                    label[std::size_t(n.y) * size.x + n.x] = int(blobs.size());
                    stack.push_back(n);
                }
            }
            b.uv /= weight;
            blobs.push_back(b);
        }
    return blobs;
}

TEST_F(RigRenderGLTest, APrismMakesOneCopyOfTheGoboPerFacetWhereTheReferencePutsThem) {
    Scene show = floor_show(above({0.4f, 0.2f, 0}, 6.0f, 50.0f));
    show.gobos.push_back({"dot", centred_dot(64, 3.0)});
    Spot s;
    s.name = "spot";
    s.position = {0.4f, 0.2f, 4.0f};
    s.pan_deg = 30.0f;
    s.tilt_deg = 8.0f;
    s.beam_angle_deg = 30.0f;
    show.spots.push_back(s);

    struct Case {
        int facets;
        bool linear;
        float rotation_deg;
    };
    for (const Case c : {Case{0, false, 0.0f}, Case{3, false, 20.0f}, Case{4, true, 30.0f}}) {
        SCOPED_TRACE(testing::Message() << c.facets << " facets" << (c.linear ? ", linear" : ""));
        show.spots[0].optics.prism_facets = c.facets;
        show.spots[0].optics.prism_linear = c.linear;
        show.spots[0].optics.prism_rotation_deg = c.rotation_deg;
        const Image clip = render(show, gl::ViewMode::clip);
        const std::vector<Blob> blobs = bright_blobs(clip, show, kSize, 0.4 * max_value(clip));
        const std::vector<glm::dvec2> centres =
            test::reference_prism_centres(c.facets, c.linear, c.rotation_deg, gl::kPrismOffset);
        EXPECT_EQ(blobs.size(), std::max<std::size_t>(1, std::size_t(c.facets)));
        for (const glm::dvec2 centre : centres) {
            double nearest = 1e9;
            for (const Blob& b : blobs) nearest = std::min(nearest, glm::distance(b.uv, centre));
            EXPECT_LT(nearest, 0.005) << "no copy at uv " << centre.x << ", " << centre.y;
        }
        for (const Blob& b : blobs) EXPECT_GT(b.pixels, 20);
    }
}

// ---------------------------------------------------------------------------------------------
// 6. Iris.

TEST_F(RigRenderGLTest, TheIrisClosesTheBeamToItsRadiusInGoboWidths) {
    Scene show = rotation_show(open_white(16));
    const auto radius_of = [](glm::dvec2 uv) { return glm::length(uv - 0.5); };

    show.spots[0].optics.iris = 0.5f;  // radius 0.25 gobo widths
    const Image half = render(show, gl::ViewMode::gobo);
    int inside = 0, beyond = 0, lit_beyond = 0, dark_inside = 0;
    for (int y = 0; y < kSize.y; ++y)
        for (int x = 0; x < kSize.x; ++x) {
            const auto p = floor_point(show, kSize, x, y);
            if (!p) continue;
            const test::ReferenceUv r = test::reference_uv(show.spots[0], 1.0, *p);
            if (!r.in_front) continue;
            const double d = radius_of(r.uv), v = half.at(x, y, 0);
            if (d < 0.24) {
                ++inside;
                dark_inside += v < 0.95;
            }
            if (v > 0.5) {  // lit: within the radius
                EXPECT_LE(d, 0.25 + 0.006) << x << "," << y;
            }
            if (d > 0.27) {
                ++beyond;
                lit_beyond += v > 0.01;
            }
        }
    EXPECT_GT(inside, 1000);
    EXPECT_GT(beyond, 1000);
    EXPECT_EQ(dark_inside, 0);
    EXPECT_EQ(lit_beyond, 0);

    show.spots[0].optics.iris = 1.0f;  // open: out to the gobo's edge, corners included
    const Image open = render(show, gl::ViewMode::gobo);
    int square = 0, dark_square = 0, corners = 0;
    for (int y = 0; y < kSize.y; ++y)
        for (int x = 0; x < kSize.x; ++x) {
            const auto p = floor_point(show, kSize, x, y);
            if (!p) continue;
            const glm::dvec2 uv = test::reference_uv(show.spots[0], 1.0, *p).uv;
            if (std::max(std::abs(uv.x - 0.5), std::abs(uv.y - 0.5)) > 0.46) continue;
            ++square;
            dark_square += open.at(x, y, 0) < 0.95;
            corners += radius_of(uv) > 0.5;
        }
    EXPECT_GT(square, 3000);
    EXPECT_GT(corners, 300);
    EXPECT_EQ(dark_square, 0);
}

// ---------------------------------------------------------------------------------------------
// 7. The second gobo wheel: its gobo stacked on the first, so the light is their product.

TEST_F(RigRenderGLTest, ASecondGoboMultipliesTheFirst) {
    const Image f = letter_f(32, 32);
    const Image dots = dot_pattern(32, 32, {1.0f, 0.6f, 0.2f});
    Scene show = rotation_show(f);
    show.gobos.push_back({"dots", dots});
    show.spots[0].pan_deg = 15.0f;
    show.spots[0].tilt_deg = 10.0f;
    show.spots[0].optics.gobo2 = 1;
    const Image picture = render(show, gl::ViewMode::gobo);
    const Share s = view_share(picture, show, kSize, 0.03, [&](glm::dvec2 uv) {
        return test::sample_bilinear_border(f, uv) * test::sample_bilinear_border(dots, uv);
    });
    EXPECT_GT(s.considered, kSize.x * kSize.y / 8);
    EXPECT_GE(s.value(), 0.99) << s.matching << " of " << s.considered;
    // Neither gobo alone gives this picture.
    EXPECT_LT(view_share(picture, show, kSize, 0.03, [&](glm::dvec2 uv) { return test::sample_bilinear_border(f, uv); })
                  .value(),
              0.90);
    EXPECT_LT(view_share(picture, show, kSize, 0.03,
                         [&](glm::dvec2 uv) { return test::sample_bilinear_border(dots, uv); })
                  .value(),
              0.90);
}

// ---------------------------------------------------------------------------------------------
// 8. Large rigs: the buffers follow the spot count (once 1,024 at most, past which the culling's
// upload overran), the shadow maps the first kMaxShadowMaps lit spots.

// 3,000 dark LED PARs (dimmer 0), half of them before the box's spot in rig order, all hung
// behind and above the camera: the lit view (shadows and bodies on) and the haze are the same,
// value for value, as without them.
TEST_F(RigRenderGLTest, ThousandsOfDarkSpotsOutOfViewChangeNoPixel) {
    const Scene show = shadow_show();
    Scene crowded = show;
    Spot par;
    par.name = "par";
    par.beam_angle_deg = 25.0f;
    par.intensity = 0.0f;
    par.body_size = {0.3f, 0.3f, 0.3f};
    crowded.spots.clear();
    for (int i = 0; i < 3000; ++i) {
        par.position = {-10.0f + 0.25f * float(i % 80), 12.0f + 0.25f * float(i / 80), 25.0f};
        crowded.spots.push_back(par);
        if (i == 1499) crowded.spots.push_back(show.spots[0]);
    }
    ASSERT_EQ(crowded.spots.size(), 3001u);
    gl::OffscreenTarget target(kSize);
    const auto picture = [&](const Scene& scene, const gl::FrameSettings& settings) {
        renderer_->load(scene);
        test::drawn(renderer_->render(scene, scene.spots, scene.venue.cameras[0], settings, target.framebuffer()));
        return renderer_->read_scene();
    };
    const gl::FrameSettings lit{.size = kSize, .view = gl::ViewMode::lit, .shadows = true};
    const Image alone = picture(show, lit);
    EXPECT_GT(max_value(alone), 0.0);
    EXPECT_EQ(picture(crowded, lit).pixels, alone.pixels);
    const gl::FrameSettings air{.size = kSize, .view = gl::ViewMode::haze, .atmosphere = {.haze_percent = 30.0f}};
    const Image air_alone = picture(show, air);
    EXPECT_GT(max_value(air_alone), 0.0);
    EXPECT_EQ(picture(crowded, air).pixels, air_alone.pixels);
}

// 2,048 narrow spots in a 64 x 32 grid, each its own patch of floor: every one arrives through the
// tile culling (64 mask words a tile, two summary words), as the reference sums them; with
// shadows, maps are drawn for the first 1,024 only, and on a bare floor the rest light it alike.
TEST_F(RigRenderGLTest, TwoThousandLitSpotsAllArrive) {
    constexpr glm::ivec2 size{320, 160};
    Scene show = floor_show(above({0, 0, 0}, 5.5f, 55.0f));
    show.gobos.push_back({"open", open_white(4)});
    const glm::vec2 step{0.16f, 0.16f};  // 10.24 x 5.12 m
    for (int i = 0; i < 2048; ++i) {
        Spot s;
        s.name = "spot" + std::to_string(i);
        s.position = {(float(i % 64) - 31.5f) * step.x, (float(i / 64) - 15.5f) * step.y, 3.0f};
        s.beam_angle_deg = 2.2f;  // in a 2.6 deg field, cut off at 2.81 deg: 0.147 m across on the floor
        s.field_angle_deg = 2.6f;
        s.color = {0.3f + 0.7f * float(i % 3 == 0), 0.3f + 0.7f * float(i % 3 == 1), 0.3f + 0.7f * float(i % 3 == 2)};
        s.candela = 20000.0f + 10.0f * float(i);
        show.spots.push_back(s);
    }
    // Each floor point is lit by the spot above it at most: the reference sums only the spots
    // within a grid step of it.
    const auto expected = [&](glm::dvec3 p) {
        const int column = int(std::lround(p.x / step.x + 31.5)), row = int(std::lround(p.y / step.y + 15.5));
        if (column < 0 || column >= 64 || row < 0 || row >= 32) return glm::dvec3(0.0);
        const Spot& s = show.spots[std::size_t(row * 64 + column)];
        return test::reference_luminance(s, show.gobos[0].image, p, {0, 0, 1},
                                         glm::dvec3(show.venue.cameras.front().position), glm::dvec3(1.0), 1.0);
    };
    gl::OffscreenTarget target(size);
    renderer_->load(show);
    gl::FrameSettings settings{.size = size, .view = gl::ViewMode::lit, .shadows = false, .bodies = false};
    test::drawn(renderer_->render(show, show.spots, show.venue.cameras[0], settings, target.framebuffer()));
    const Image unshadowed = renderer_->read_scene();
    double peak = 0.0;
    for (float v : unshadowed.pixels) peak = std::max(peak, double(v));
    ASSERT_GT(peak, 0.0);
    const Share s = lit_share(unshadowed, show, size, 2e-3 * peak, expected);
    EXPECT_GT(s.considered, 2048 * 4);
    EXPECT_GE(s.value(), 0.99) << s.matching << " of " << s.considered;
    std::vector<int> seen(2048, 0);  // pixels where spot i's light is
    for (int y = 0; y < size.y; ++y)
        for (int x = 0; x < size.x; ++x)
            if (const auto p = floor_point(show, size, x, y); p) {
                const glm::dvec3 v = pixel(unshadowed, x, y);
                if (std::max({v.x, v.y, v.z}) <= 0.1 * peak) continue;
                const int column = int(std::lround(p->x / step.x + 31.5)), row = int(std::lround(p->y / step.y + 15.5));
                if (column >= 0 && column < 64 && row >= 0 && row < 32) ++seen[std::size_t(row * 64 + column)];
            }
    EXPECT_EQ(std::count(seen.begin(), seen.end(), 0), 0) << "spots whose light is not in the picture";

    settings.shadows = true;
    const gl::FrameStats stats =
        test::drawn(renderer_->render(show, show.spots, show.venue.cameras[0], settings, target.framebuffer()));
    EXPECT_EQ(stats.shadow_layers_rendered, int(gl::kMaxShadowMaps));
    const Share shadowed = lit_share(renderer_->read_scene(), show, size, 2e-3 * peak, expected);
    EXPECT_GE(shadowed.value(), 0.99) << shadowed.matching << " of " << shadowed.considered;
}

// Shadow maps go to the first lit spots in rig order (FrameSettings::max_shadow_maps, here 1): a
// lit spot before the box's takes the map and the box's spot lights the floor through the box;
// a dark one takes none.
TEST_F(RigRenderGLTest, ShadowMapsGoToTheFirstLitSpots) {
    Scene show = shadow_show();
    Spot other = show.spots[0];
    other.name = "other";
    other.position = {-4.0f, -4.0f, 4.0f};
    other.tilt_deg = 180.0f;  // straight up: it lights no floor, but it lights
    show.spots.insert(show.spots.begin(), other);
    const BoxShadowReference reference = box_shadow_reference(show, show.spots[1]);
    gl::OffscreenTarget target(kSize);
    const auto frame = [&](const std::vector<Spot>& spots, std::size_t maps) {
        renderer_->load(show);
        const gl::FrameSettings settings{
            .size = kSize, .view = gl::ViewMode::lit, .shadows = true, .max_shadow_maps = maps, .bodies = false};
        return test::drawn(renderer_->render(show, spots, show.venue.cameras[0], settings, target.framebuffer()))
            .shadow_layers_rendered;
    };
    // Under the box, pixels lit as if it were not there.
    const auto lit_through = [&](const Image& picture) {
        Share s;
        for (std::size_t i = 0; i < reference.kind.size(); ++i)
            if (reference.kind[i] == 2) {
                ++s.considered;
                s.matching += std::abs(picture.at(int(i) % kSize.x, int(i) / kSize.x, 0) - reference.expected[i]) <=
                              0.03 * reference.expected[i];
            }
        return s;
    };

    EXPECT_EQ(frame(show.spots, 2), 2);
    const BoxShadowPicture both = compare_box_shadow(renderer_->read_scene(), reference);
    EXPECT_GT(both.shadowed, 500);
    EXPECT_GE(both.accuracy.value(), 0.99) << both.accuracy.matching << " of " << both.accuracy.considered;

    EXPECT_EQ(frame(show.spots, 1), 1);
    const Share through = lit_through(renderer_->read_scene());
    EXPECT_GT(through.considered, 500);
    EXPECT_GE(through.value(), 0.99) << through.matching << " of " << through.considered;

    std::vector<Spot> first_dark = show.spots;
    first_dark[0].intensity = 0.0f;
    EXPECT_EQ(frame(first_dark, 1), 1);
    const BoxShadowPicture dark_first = compare_box_shadow(renderer_->read_scene(), reference);
    EXPECT_GE(dark_first.accuracy.value(), 0.99)
        << dark_first.accuracy.matching << " of " << dark_first.accuracy.considered;
}

// The renderer's own guard: past kMaxLights spots it draws nothing and says so in one line.
TEST_F(RigRenderGLTest, MoreSpotsThanTheLightLimitAreRefused) {
    Scene show = shadow_show();
    const std::vector<Spot> spots(16385, show.spots[0]);
    renderer_->load(show);
    gl::OffscreenTarget target(kSize);
    const auto refused = renderer_->render(show, spots, show.venue.cameras[0], {.size = kSize}, target.framebuffer());
    ASSERT_FALSE(refused);
    EXPECT_EQ(refused.error().message, "16385 spots, more than the 16384 the renderer draws");
}

// The tile masks of a frame must fit one storage block (GL_MAX_SHADER_STORAGE_BLOCK_SIZE; 128 MiB
// on llvmpipe: 16,384 spots at 2048 x 2048): a frame past it is refused, the last frame's picture
// left as it was.
TEST_F(RigRenderGLTest, TileMasksLargerThanAStorageBlockAreRefused) {
    GLint64 limit = 0;
    glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &limit);
    ASSERT_GT(limit, 0);
    // 16,384 spots: 512 mask words and 16 summary words for each 8 x 8 part of a 16 x 16 tile (the
    // surfaces' masks), 4 x 2,112 bytes a tile.
    const auto tiles = std::int64_t(std::ceil(std::sqrt(double(limit / 8448 + 1))));
    const glm::ivec2 huge(int(tiles) * 16);
    Scene show = shadow_show();
    renderer_->load(show);
    gl::OffscreenTarget target(kSize);
    test::drawn(renderer_->render(show, show.spots, show.venue.cameras[0], {.size = kSize}, target.framebuffer()));
    const Image before = renderer_->read_scene();
    const std::vector<Spot> spots(16384, show.spots[0]);
    const auto refused = renderer_->render(show, spots, show.venue.cameras[0], {.size = huge}, target.framebuffer());
    ASSERT_FALSE(refused);
    const std::string side = std::to_string(huge.x);
    EXPECT_EQ(refused.error().message, "the tile masks of 16384 spots at " + side + "x" + side + " take " +
                                           std::to_string(tiles * tiles * 8448) + " bytes, more than this GL's " +
                                           std::to_string(limit) + " for a storage block");
    EXPECT_EQ(renderer_->read_scene().pixels, before.pixels);
}

}  // namespace
}  // namespace previs
