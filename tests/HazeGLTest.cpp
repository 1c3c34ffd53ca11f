// The haze's pictures (the haze view: the light the air scatters towards the camera, alone)
// against an independent CPU integral of single scattering (reference_air.hpp), for small
// scenes: a beam with a barred gobo crossing the view, a board half in a beam and the shadow
// shaft under it, a beam seen along its axis from in front and from behind (the phase
// function), two overlapping coloured beams. And the lit picture: the surfaces behind the haze
// attenuated by it, clear air exactly as without haze, the same still twice.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iostream>
#include <numbers>
#include <glm/gtc/matrix_transform.hpp>
#include <optional>
#include <vector>

#include "gl_test_suite.hpp"
#include "test_images.hpp"
#include "test_pictures.hpp"
#include "previs/core/camera.hpp"
#include "previs/core/show.hpp"
#include "previs/io/image_file.hpp"
#include "previs/render/renderer.hpp"
#include "reference_air.hpp"

namespace previs {
namespace {

using test::Scene;
using test::Share;
using test::filled;
using test::pixel;

constexpr glm::ivec2 kSize{320, 192};
constexpr double kHalf = 15.0;  // the floor and the back wall reach this far either side
constexpr double kWallY = 6.0;  // the back wall's plane
constexpr double kWallTop = 12.0;

class HazeGLTest : public test::GlTestSuite {
protected:
    // The air at full resolution unless asked (the integral, not the upsample, is checked).
    static Image render(const Scene& show, const Atmosphere& air, gl::ViewMode view = gl::ViewMode::haze,
                        int air_scale = 1, int samples = 1, std::uint32_t noise_seed = 0, bool air_masks = true) {
        renderer_->load(show);
        gl::OffscreenTarget target(kSize);
        gl::FrameSettings settings{.size = kSize, .view = view, .shadows = true, .bodies = false};
        settings.atmosphere = air;
        settings.air_scale = air_scale;
        settings.samples = samples;
        settings.noise_seed = noise_seed;
        settings.air_masks = air_masks;
        test::drawn(renderer_->render(show, show.spots, show.venue.cameras.front(), settings, target.framebuffer()));
        return renderer_->read_scene();
    }
};

// Two opaque bars up the gobo, between three open ones: the beam in sheets, seen edge on.
Image bars(int size) {
    return filled(size, size, [](double u, double) { return glm::vec3(int(u * 5) % 2 == 0 ? 1.0f : 0.0f); });
}

Image open_white(int size) {
    return filled(size, size, [](double, double) { return glm::vec3(1.0f); });
}

// A dark room: a floor and a back wall (dark grey, no house light), a camera in front looking
// in horizontally at the height of the beams.
Scene dark_room() {
    Scene show;
    show.house_lux = 0.0f;
    show.venue.materials.push_back({.name = "grey", .albedo = glm::vec3(0.2f), .roughness = 1.0f});
    show.venue.meshes.push_back(make_plane({float(2 * kHalf), float(2 * kHalf)}));
    show.venue.objects.push_back({.name = "floor", .mesh = 0, .material = 0});
    show.venue.meshes.push_back(make_plane({float(2 * kHalf), float(kWallTop)}));
    glm::mat4 wall = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, float(kWallY), float(kWallTop / 2)));
    wall = glm::rotate(wall, glm::radians(90.0f), glm::vec3(1, 0, 0));  // facing -Y
    show.venue.objects.push_back({.name = "wall", .mesh = 1, .material = 0});
    show.venue.objects.back().model = wall;
    show.venue.cameras.push_back(
        {.name = "front", .position = {0.0f, -4.5f, 2.6f}, .target = {0.0f, 0.0f, 2.6f}, .fov_deg = 60.0f});
    return show;
}

// Adds a box of the venue (it shadows and hides) and returns it for the reference.
test::ReferenceBox add_box(Scene& show, glm::vec3 centre, glm::vec3 size) {
    show.venue.meshes.push_back(make_box(size));
    show.venue.objects.push_back({.name = "box", .mesh = show.venue.meshes.size() - 1, .material = 0});
    show.venue.objects.back().model = glm::translate(glm::mat4(1.0f), centre);
    return {glm::dvec3(centre - size * 0.5f), glm::dvec3(centre + size * 0.5f)};
}

Spot hung_spot(const char* name, glm::vec3 position, float beam_deg, std::size_t gobo) {
    Spot s;
    s.name = name;
    s.position = position;
    s.beam_angle_deg = beam_deg;
    s.gobo_index = gobo;
    s.candela = 40000.0f;
    s.field_angle_deg = beam_deg * 1.3f;
    return s;
}

struct Ray {
    glm::dvec3 origin, dir;
};

// The view ray through point (x, y) of the picture (pixels, from the top left corner).
Ray pixel_ray(const Scene& show, double x, double y) {
    const Camera& camera = show.venue.cameras.front();
    const float aspect = float(kSize.x) / float(kSize.y);
    const glm::dmat4 inverse =
        glm::inverse(glm::dmat4(camera_projection(camera, aspect, show.venue.bounds()) * camera_view(camera)));
    const glm::dvec2 ndc{x / kSize.x * 2.0 - 1.0, 1.0 - y / kSize.y * 2.0};
    const glm::dvec4 b = inverse * glm::dvec4(ndc, 1.0, 1.0);
    const glm::dvec3 eye(camera.position);
    return {eye, glm::normalize(glm::dvec3(b) / b.w - eye)};
}

// Where the ray meets the floor, the wall (where the room has one) or a box first; nullopt if it
// meets none of them.
std::optional<double> ray_end(const Ray& r, const std::vector<test::ReferenceBox>& boxes, bool wall) {
    std::optional<double> best;
    const auto keep = [&](double t) {
        if (t > 0.0 && (!best || t < *best)) best = t;
    };
    if (r.dir.z < 0.0) {
        const double t = -r.origin.z / r.dir.z;
        const glm::dvec3 p = r.origin + t * r.dir;
        if (std::abs(p.x) <= kHalf && std::abs(p.y) <= kHalf) keep(t);
    }
    if (wall && r.dir.y > 0.0) {
        const double t = (kWallY - r.origin.y) / r.dir.y;
        const glm::dvec3 p = r.origin + t * r.dir;
        if (std::abs(p.x) <= kHalf && p.z >= 0.0 && p.z <= kWallTop) keep(t);
    }
    for (const test::ReferenceBox& b : boxes) {
        double t0 = 0.0, t1 = 1e30;
        for (int i = 0; i < 3; ++i) {
            if (std::abs(r.dir[i]) < 1e-12) {
                if (r.origin[i] < b.lo[i] || r.origin[i] > b.hi[i]) t0 = 2e30;
                continue;
            }
            double u = (b.lo[i] - r.origin[i]) / r.dir[i], v = (b.hi[i] - r.origin[i]) / r.dir[i];
            if (u > v) std::swap(u, v);
            t0 = std::max(t0, u);
            t1 = std::min(t1, v);
        }
        if (t0 <= t1) keep(t0);
    }
    return best;
}

// The CPU reference of the haze view, per pixel: the mean of 2 x 2 rays over the pixel, as a
// picture's pixel is its area's light (nullopt where a ray meets nothing).
std::vector<std::optional<glm::dvec3>> reference_view(const Scene& show, const Atmosphere& air,
                                                      const std::vector<test::ReferenceBox>& boxes, bool wall = true) {
    std::vector<test::AirSpot> spots;
    for (const Spot& s : show.spots) spots.push_back({s, &show.gobos[s.gobo_index].image});
    std::vector<std::optional<glm::dvec3>> out(std::size_t(kSize.x) * kSize.y);
    for (int y = 0; y < kSize.y; ++y)
        for (int x = 0; x < kSize.x; ++x) {
            glm::dvec3 sum(0.0);
            bool all_end = true;
            for (int k = 0; k < 4; ++k) {
                const Ray r = pixel_ray(show, x + 0.25 + 0.5 * (k & 1), y + 0.25 + 0.5 * (k >> 1));
                const auto t = ray_end(r, boxes, wall);
                all_end = all_end && t.has_value();
                if (t) sum += test::reference_in_scattering(spots, air, boxes, r.origin, r.dir, *t);
            }
            if (all_end) out[std::size_t(y) * kSize.x + x] = sum / 4.0;
        }
    return out;
}

// A pixel matches when every channel lies within 4 % of the reference plus 1 % of the
// reference's brightest value. Left out: pixels where both are below that floor (nothing to
// compare), and edges the pixel cannot resolve, where the reference's 3 x 3 neighbourhood spans
// more than a factor of two (a beam's rim, a gobo bar's edge, the lens's own point): there the
// renderer's mip filter and the reference's 2 x 2 rays are two different filters of one picture.
Share air_share(const Image& picture, const std::vector<std::optional<glm::dvec3>>& expected) {
    double peak = 0.0;
    for (const auto& e : expected)
        if (e) peak = std::max({peak, e->x, e->y, e->z});
    const double floor = 0.01 * peak;
    const auto brightness = [&](int x, int y) {
        const auto& e = expected[std::size_t(std::clamp(y, 0, kSize.y - 1)) * kSize.x + std::clamp(x, 0, kSize.x - 1)];
        return e ? std::max({e->x, e->y, e->z}) : 0.0;
    };
    Share s;
    for (int y = 0; y < kSize.y; ++y)
        for (int x = 0; x < kSize.x; ++x) {
            const auto& e = expected[std::size_t(y) * kSize.x + x];
            if (!e) continue;
            const glm::dvec3 a = pixel(picture, x, y);
            if (std::max({e->x, e->y, e->z, a.x, a.y, a.z}) <= floor) continue;
            double lo = 1e30, hi = 0.0;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    lo = std::min(lo, brightness(x + dx, y + dy));
                    hi = std::max(hi, brightness(x + dx, y + dy));
                }
            if (hi > 2.0 * lo + floor) {
                ++s.edges;
                continue;
            }
            ++s.considered;
            if (glm::all(glm::lessThanEqual(glm::abs(a - *e), 0.04 * *e + floor))) ++s.matching;
        }
    return s;
}

// The picture, the reference and where they differ (red: beyond the tolerance) side by side,
// for a look, when a test fails (or always, with PREVIS_TEST_IMAGES set to a folder), in
// test::test_images_dir() (the build's tests/test-images unless PREVIS_TEST_IMAGES says). Shown
// with a square-root curve up to the reference's 99th percentile: the lens glow would hide the
// rest.
void write_for_a_look(const char* name, const Image& picture, const std::vector<std::optional<glm::dvec3>>& expected,
                      bool failed) {
    if (!failed && !std::getenv("PREVIS_TEST_IMAGES")) return;
    std::vector<double> values;
    double peak = 0.0;
    for (const auto& e : expected)
        if (e) {
            values.push_back(std::max({e->x, e->y, e->z}));
            peak = std::max(peak, values.back());
        }
    std::sort(values.begin(), values.end());
    const double white = std::max(values.empty() ? 0.0 : values[values.size() * 99 / 100], 1e-9);
    const auto shown = [&](double v) { return float(std::sqrt(std::clamp(v / white, 0.0, 1.0))); };
    Image both(3 * kSize.x, kSize.y, 3);
    for (int y = 0; y < kSize.y; ++y)
        for (int x = 0; x < kSize.x; ++x) {
            const auto& e = expected[std::size_t(y) * kSize.x + x];
            const glm::dvec3 a = pixel(picture, x, y), r = e ? *e : glm::dvec3(0.0);
            const bool off = e && glm::any(glm::greaterThan(glm::abs(a - r), 0.04 * r + 0.01 * peak)) &&
                             glm::any(glm::greaterThan(a, glm::dvec3(0.01 * peak)));
            for (int c = 0; c < 3; ++c) {
                both.at(x, y, c) = shown(a[c]);
                both.at(kSize.x + x, y, c) = shown(r[c]);
                both.at(2 * kSize.x + x, y, c) = off ? (c == 0 ? 1.0f : 0.0f) : 0.3f * shown(r[c]);
            }
        }
    const std::filesystem::path file = test::test_images_dir() / (std::string(name) + ".png");
    if (auto saved = io::save_image(file, both); !saved) ADD_FAILURE() << saved.error().message;
    else std::printf("wrote %s (rendered | reference | beyond the tolerance)\n", file.c_str());
}

Atmosphere haze(float percent) { return {.haze_percent = percent, .anisotropy = 0.7f}; }

TEST_F(HazeGLTest, ABarredBeamAcrossTheViewMatchesTheCpuIntegral) {
    Scene show = dark_room();
    show.gobos.push_back({"bars", bars(64)});
    show.spots.push_back(hung_spot("down", {0.0f, 0.0f, 5.0f}, 30.0f, 0));
    const Atmosphere air = haze(50.0f);
    const Image picture = render(show, air);
    const auto expected = reference_view(show, air, {});
    const Share s = air_share(picture, expected);
    write_for_a_look("haze_barred_beam", picture, expected, s.value() < 0.97);
    EXPECT_GT(s.considered, 1500);
    EXPECT_GE(s.value(), 0.97) << s.matching << " of " << s.considered << " (" << s.edges << " edge pixels left out)";
}

// The pixel (x right, y down) where the camera sees world point p.
glm::ivec2 screen_of(const Scene& show, glm::vec3 p) {
    const Camera& camera = show.venue.cameras.front();
    const glm::vec4 clip = camera_projection(camera, float(kSize.x) / float(kSize.y), show.venue.bounds()) *
                           camera_view(camera) * glm::vec4(p, 1.0f);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    return {int((ndc.x * 0.5f + 0.5f) * kSize.x), int((0.5f - ndc.y * 0.5f) * kSize.y)};
}

double luminance_at(const Image& image, glm::ivec2 p) {
    return 0.2126 * image.at(p.x, p.y, 0) + 0.7152 * image.at(p.x, p.y, 1) + 0.0722 * image.at(p.x, p.y, 2);
}

double total(const Image& image) {
    double sum = 0.0;
    for (float v : image.pixels) sum += v;
    return sum;
}

// A board hangs under the lens over half the beam: the air under it is in its shadow, a dark
// shaft beside the lit half, as the reference's shadow rays say.
TEST_F(HazeGLTest, ABoardHalfInTheBeamCastsADarkShaftThatMatchesTheCpuIntegral) {
    Scene show = dark_room();
    show.gobos.push_back({"open", open_white(64)});
    show.spots.push_back(hung_spot("down", {0.0f, 0.0f, 5.0f}, 30.0f, 0));
    const test::ReferenceBox board = add_box(show, {0.8f, 0.0f, 3.5f}, {1.6f, 3.0f, 0.05f});
    const Atmosphere air = haze(50.0f);
    const Image picture = render(show, air);
    const auto expected = reference_view(show, air, {board});
    const Share s = air_share(picture, expected);
    write_for_a_look("haze_board_shaft", picture, expected, s.value() < 0.97);
    EXPECT_GT(s.considered, 1000);
    EXPECT_GE(s.value(), 0.97) << s.matching << " of " << s.considered << " (" << s.edges << " edge pixels left out)";
    const double shaft = luminance_at(picture, screen_of(show, {0.25f, 0.0f, 1.5f}));
    const double lit = luminance_at(picture, screen_of(show, {-0.25f, 0.0f, 1.5f}));
    EXPECT_GT(lit, 0.0);
    EXPECT_LT(shaft, 0.05 * lit) << "shaft " << shaft << ", lit half " << lit;
}

// A rig with no venue around it (an MVR of a lighting plot: the floor plane previs lays under
// it and the fixtures 5 m above, seen from above the rig, so that every ray in the beam ends on
// the floor): the air fills the box of the floor and the lenses, so the beam
// shows in haze from the lens down, as the reference says, not only in the floor's last few
// centimetres (the venue's flat box alone put the beam's near plane at 4.95 m).
TEST_F(HazeGLTest, ARigWithoutAVenueShowsItsBeamInHazeFromTheLensDown) {
    Scene show;
    show.house_lux = 0.0f;
    show.venue.materials.push_back({.name = "grey", .albedo = glm::vec3(0.2f), .roughness = 1.0f});
    show.venue.meshes.push_back(make_plane({float(2 * kHalf), float(2 * kHalf)}));
    show.venue.objects.push_back({.name = "floor", .mesh = 0, .material = 0});
    show.venue.cameras.push_back(
        {.name = "above", .position = {0.0f, -7.0f, 6.5f}, .target = {0.0f, 0.0f, 1.5f}, .fov_deg = 60.0f});
    show.gobos.push_back({"open", open_white(64)});
    show.spots.push_back(hung_spot("down", {0.0f, 0.0f, 5.0f}, 30.0f, 0));
    const Atmosphere air = haze(50.0f);
    const Image picture = render(show, air);
    const auto expected = reference_view(show, air, {}, false);
    const Share s = air_share(picture, expected);
    write_for_a_look("haze_rig_without_venue", picture, expected, s.value() < 0.97);
    EXPECT_GT(s.considered, 1000);
    EXPECT_GE(s.value(), 0.97) << s.matching << " of " << s.considered << " (" << s.edges << " edge pixels left out)";
    // Halfway down and near the lens, the beam's air as bright as the reference's there.
    for (const float z : {2.5f, 4.0f}) {
        const glm::ivec2 p = screen_of(show, {0.0f, 0.0f, z});
        const auto& e = expected[std::size_t(p.y) * kSize.x + p.x];
        const double reference = e ? 0.2126 * e->x + 0.7152 * e->y + 0.0722 * e->z : 0.0;
        SCOPED_TRACE(z);
        EXPECT_GT(reference, 0.0);
        EXPECT_NEAR(luminance_at(picture, p), reference, 0.04 * reference);
    }
}

// Haze scatters forward (g = 0.7): a beam coming towards the camera is far brighter than the
// same beam going away from it, and both match the reference.
TEST_F(HazeGLTest, ABeamTowardsTheCameraIsBrighterThanOneGoingAwayAsThePhaseFunctionSays) {
    const Atmosphere air = haze(50.0f);
    double sums[2] = {0.0, 0.0};
    for (int towards = 0; towards < 2; ++towards) {
        Scene show = dark_room();
        show.gobos.push_back({"open", open_white(64)});
        // Tilted 80 degrees out of straight down, along -Y (towards the camera) or +Y.
        Spot s = hung_spot("level", {0.0f, towards ? 4.0f : -1.0f, 3.0f}, 10.0f, 0);
        s.tilt_deg = towards ? -80.0f : 80.0f;
        show.spots.push_back(s);
        const Image picture = render(show, air);
        const auto expected = reference_view(show, air, {});
        const Share share = air_share(picture, expected);
        write_for_a_look(towards ? "haze_towards" : "haze_away", picture, expected, share.value() < 0.97);
        EXPECT_GT(share.considered, 200) << (towards ? "towards" : "away");
        EXPECT_GE(share.value(), 0.97) << (towards ? "towards: " : "away: ") << share.matching << " of "
                                       << share.considered;
        sums[towards] = total(picture);
    }
    EXPECT_GT(sums[1], 5.0 * sums[0]) << "towards " << sums[1] << ", away " << sums[0];
}

// The air's masks are per 8 x 8 part of cull.comp's 16 x 16 tiles: a narrow beam straight down,
// which the view sees through one column of parts only (the left parts of one column of tiles),
// is lit there as the CPU integral says, with nothing lost to a part whose mask missed it and
// nothing drawn in the parts beside it.
TEST_F(HazeGLTest, ANarrowBeamSeenThroughOnePartOfItsTilesMatchesTheCpuIntegral) {
    Scene show = dark_room();
    show.gobos.push_back({"open", open_white(64)});
    Spot narrow = hung_spot("narrow", {0.98f, 0.0f, 5.0f}, 1.6f, 0);
    narrow.field_angle_deg = 2.0f;
    show.spots.push_back(narrow);
    const Atmosphere air = haze(50.0f);
    const Image picture = render(show, air);
    const auto expected = reference_view(show, air, {});

    // The scene is as meant: the reference's beam lies in the columns of one part, the left one
    // of its tiles, from near the top of the picture to the floor.
    double peak = 0.0;
    for (const auto& e : expected)
        if (e) peak = std::max({peak, e->x, e->y, e->z});
    int left = kSize.x, right = -1, top = kSize.y, bottom = -1;
    for (int y = 0; y < kSize.y; ++y)
        for (int x = 0; x < kSize.x; ++x) {
            const auto& e = expected[std::size_t(y) * kSize.x + x];
            if (!e) continue;
            if (std::max({e->x, e->y, e->z}) < 0.01 * peak) continue;
            left = std::min(left, x), right = std::max(right, x), top = std::min(top, y), bottom = std::max(bottom, y);
        }
    ASSERT_GT(peak, 0.0);
    EXPECT_EQ(left / 8, right / 8) << "the beam spans columns " << left << " to " << right;
    EXPECT_EQ(left / 8 % 2, 0) << "the beam's part is the right one of its tile: columns " << left << " to " << right;
    EXPECT_GT(bottom - top, 100) << "rows " << top << " to " << bottom;

    const Share s = air_share(picture, expected);
    write_for_a_look("haze_narrow_beam_one_part", picture, expected, s.value() < 0.97);
    EXPECT_GT(s.considered, 150);
    EXPECT_GE(s.value(), 0.97) << s.matching << " of " << s.considered << " (" << s.edges << " edge pixels left out)";
    // Each tile's row of the beam (16 rows) holds the reference's light, summed across the beam
    // (a pixel's own value is the two filters' where the beam is a few pixels wide). From the
    // fourth tile row below the beam's top: within about a metre of the lens this narrow beam's air
    // falls 10 to 25 % short of the reference with the masks or without them (not what this test
    // is about).
    for (int row = (top / 16 + 4) * 16; row + 16 <= bottom; row += 16) {
        double rendered = 0.0, reference = 0.0;
        for (int y = row; y < row + 16; ++y)
            for (int x = left - 4; x <= right + 4; ++x) {
                const auto& e = expected[std::size_t(y) * kSize.x + x];
                rendered += luminance_at(picture, {x, y});
                reference += e ? 0.2126 * e->x + 0.7152 * e->y + 0.0722 * e->z : 0.0;
            }
        SCOPED_TRACE(row);
        EXPECT_GT(reference, 0.0);
        EXPECT_NEAR(rendered, reference, 0.05 * reference);
    }
    // And exactly what the air pass draws walking every spot for every pixel.
    EXPECT_EQ(picture.pixels, render(show, air, gl::ViewMode::haze, 1, 1, 0, false).pixels);
}

// A fan of narrow beams in every direction, some seen end on, some across the view, a board in
// front of a few: the air drawn through the parts' masks is byte for byte the air drawn walking
// every spot for every pixel (a part's mask holds every spot whose cone its rays cross before
// the surface they meet), at full and at half resolution.
TEST_F(HazeGLTest, TheAirsMasksLoseNoBeamOfAFanOfNarrowOnes) {
    Scene show = dark_room();
    show.gobos.push_back({"bars", bars(64)});
    for (int i = 0; i < 40; ++i) {
        Spot s = hung_spot("fan", {-3.0f + 0.15f * float(i), float(i % 5) - 1.0f, 4.0f + 0.05f * float(i % 7)},
                           2.0f + float(i % 4), 0);
        s.pan_deg = float(i * 37 % 360);
        s.tilt_deg = float(i * 23 % 110) - 20.0f;
        show.spots.push_back(s);
    }
    add_box(show, {0.5f, -2.0f, 2.4f}, {1.2f, 0.1f, 0.8f});
    const Atmosphere air = haze(50.0f);
    for (const int scale : {1, 2}) {
        const Image masked = render(show, air, gl::ViewMode::haze, scale);
        const Image every_spot = render(show, air, gl::ViewMode::haze, scale, 1, 0, false);
        SCOPED_TRACE(scale);
        EXPECT_GT(total(masked), 0.0);
        EXPECT_EQ(masked.pixels, every_spot.pixels);
    }
}

// A red and a blue beam crossing: their light adds in the air where they overlap.
TEST_F(HazeGLTest, TwoOverlappingColouredBeamsAddAsTheCpuIntegralSays) {
    Scene show = dark_room();
    show.gobos.push_back({"open", open_white(64)});
    Spot red = hung_spot("red", {-0.8f, 0.0f, 5.0f}, 24.0f, 0);
    red.pan_deg = -90.0f;  // tilting then leans the beam towards +X
    red.tilt_deg = 12.0f;
    red.color = {1.0f, 0.1f, 0.05f};
    Spot blue = hung_spot("blue", {0.8f, 0.0f, 5.0f}, 24.0f, 0);
    blue.pan_deg = 90.0f;
    blue.tilt_deg = 12.0f;
    blue.color = {0.05f, 0.2f, 1.0f};
    show.spots = {red, blue};
    const Atmosphere air = haze(40.0f);
    const Image picture = render(show, air);
    const auto expected = reference_view(show, air, {});
    const Share s = air_share(picture, expected);
    write_for_a_look("haze_two_colours", picture, expected, s.value() < 0.97);
    EXPECT_GT(s.considered, 1500);
    EXPECT_GE(s.value(), 0.97) << s.matching << " of " << s.considered << " (" << s.edges << " edge pixels left out)";
}

// What every command draws: the air at half resolution, brought up by the depth-aware upsample,
// against the same air at full resolution, with the board's silhouette in front of the beam and
// the sheets of a barred gobo: away from unresolved edges nine pixels in ten agree (what the half
// resolution loses is sheets of light narrower than about four pixels, near the lens), and the
// silhouette's two sides keep their own air (no halo round the board).
TEST_F(HazeGLTest, TheHalfResolutionAirAgreesWithTheFullAwayFromEdges) {
    Scene show = dark_room();
    show.gobos.push_back({"bars", bars(64)});
    // A sharp 28 deg beam: its cutoff at 30 deg passes beside the board's lower edge.
    show.spots.push_back(hung_spot("down", {0.0f, 0.0f, 5.0f}, 28.0f, 0));
    show.spots.back().field_angle_deg = 29.4f;
    add_box(show, {0.8f, -1.0f, 2.0f}, {1.6f, 0.1f, 0.8f});  // upright, between the camera and the beam
    const Atmosphere air = haze(50.0f);
    const Image full = render(show, air, gl::ViewMode::haze, 1);
    const Image half = render(show, air, gl::ViewMode::haze, 2);
    std::vector<std::optional<glm::dvec3>> expected(std::size_t(kSize.x) * kSize.y);
    for (int y = 0; y < kSize.y; ++y)
        for (int x = 0; x < kSize.x; ++x) expected[std::size_t(y) * kSize.x + x] = pixel(full, x, y);
    const Share s = air_share(half, expected);
    // Just left and right of the board's lower edge: the board itself (nothing in front of it but
    // 1 m of air) and the beam below it.
    for (const glm::vec3 p : {glm::vec3(0.3f, -1.06f, 1.75f), glm::vec3(0.3f, -1.0f, 1.5f)}) {
        const glm::ivec2 at = screen_of(show, p);
        EXPECT_NEAR(luminance_at(half, at), luminance_at(full, at), 0.05 * luminance_at(full, at) + 1e-3)
            << "at " << at.x << ", " << at.y;
    }
    write_for_a_look("haze_half_resolution", half, expected, s.value() < 0.88);
    EXPECT_GT(s.considered, 1000);
    EXPECT_GE(s.value(), 0.88) << s.matching << " of " << s.considered << " (" << s.edges << " edge pixels left out)";
}

// A frame of several samples puts each air pixel's light where its rays went: a beam in front of
// the back wall, at 8 samples, has its air's centre across the view on the beam's axis. A single
// sample's rays go through an air pixel's lower left full pixel wherever its depths are even (as
// here), which sets its air half a full pixel off to the right, and the 4x frame's an eighth.
TEST_F(HazeGLTest, TheAirOfSeveralSamplesIsCentredOnTheBeam) {
    Scene show = dark_room();
    show.gobos.push_back({"open", open_white(16)});
    show.spots.push_back(hung_spot("down", {0.0f, 0.0f, 5.0f}, 12.0f, 0));
    const Atmosphere air = haze(30.0f);
    renderer_->load(show);
    const auto draw = [&](glm::ivec2 size, int samples) {
        gl::OffscreenTarget target(size);
        gl::FrameSettings settings{.size = size, .view = gl::ViewMode::haze, .shadows = true, .bodies = false};
        settings.atmosphere = air;
        settings.samples = samples;
        test::drawn(renderer_->render(show, show.spots, show.venue.cameras.front(), settings, target.framebuffer()));
        return renderer_->read_scene();
    };
    constexpr int kScale = 4;
    const Image large = draw(kSize * kScale, 1);
    // The luminance-weighted mean x of the rows between 1.5 m under the lens and 1 m above the
    // floor, in the small frame's pixels (a large frame's pixel x is (x + 0.5) / 4 of them).
    const int top = screen_of(show, {0.0f, 0.0f, 3.5f}).y, bottom = screen_of(show, {0.0f, 0.0f, 1.0f}).y;
    const auto centre_x = [&](const Image& image, int scale) {
        double sum = 0.0, weighted = 0.0;
        for (int y = top * scale; y < bottom * scale; ++y)
            for (int x = 0; x < image.width; ++x) {
                const double l = luminance_at(image, {x, y});
                sum += l;
                weighted += l * (double(x) + 0.5) / scale;
            }
        return weighted / sum;
    };
    // The beam's axis, x = 0, where the camera looks: the frame's middle.
    const Camera& camera = show.venue.cameras.front();
    const glm::vec4 clip = camera_projection(camera, float(kSize.x) / float(kSize.y), show.venue.bounds()) *
                           camera_view(camera) * glm::vec4(0.0f, 0.0f, 2.5f, 1.0f);
    const double axis = (clip.x / clip.w * 0.5 + 0.5) * kSize.x;
    const double eight = centre_x(draw(kSize, 8), 1), larger = centre_x(large, kScale);
    const double single = centre_x(draw(kSize, 1), 1);
    EXPECT_NEAR(eight, axis, 0.05);
    EXPECT_NEAR(larger - axis, 0.125, 0.05);  // its own rays' half pixel, a quarter of ours
    EXPECT_NEAR(single - axis, 0.5, 0.05);    // the measure tells the shift apart
    std::cout << "air centre off the beam's axis: 8 samples " << eight - axis << " px, 4x frame " << larger - axis
              << ", 1 sample " << single - axis << "\n";
}

// A frame of 8 samples draws the air in 2 of them, each with the steps of three single frames and
// its light counted four times, and only attenuates the surfaces in the others: it holds the light
// of the frame that draws the air at every sample (its weight missing, it would hold a quarter of
// the air; the surfaces left unattenuated, more), and comes as near as that frame to a 4x frame
// box-filtered down (its air the mean of 4 samples) in the lit picture of a barred beam in haze.
// (Nearer than one sample, but not by a quarter here: the gobo's sheets seen edge on are
// prefiltered over a pixel's footprint, which differs at 4x the size, a difference no sampling
// removes.)
TEST_F(HazeGLTest, TheAirOfTwoSamplesHoldsTheWholeLightAndAntiAliases) {
    Scene show = dark_room();
    show.gobos.push_back({"bars", bars(64)});
    show.spots.push_back(hung_spot("down", {0.0f, 0.0f, 5.0f}, 30.0f, 0));
    const Atmosphere air = haze(30.0f);
    renderer_->load(show);
    const auto draw = [&](glm::ivec2 size, gl::ViewMode view, int samples, bool air_every_sample) {
        gl::OffscreenTarget target(size);
        gl::FrameSettings settings{.size = size, .view = view, .shadows = true, .bodies = false};
        settings.atmosphere = air;
        settings.samples = samples;
        settings.air_every_sample = air_every_sample;
        test::drawn(renderer_->render(show, show.spots, show.venue.cameras.front(), settings, target.framebuffer()));
        return renderer_->read_scene();
    };
    const auto total = [](const Image& image) {
        double sum = 0.0;
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x) sum += luminance_at(image, {x, y});
        return sum;
    };
    const double air_ratio =
        total(draw(kSize, gl::ViewMode::haze, 8, false)) / total(draw(kSize, gl::ViewMode::haze, 8, true));
    const Image half = draw(kSize, gl::ViewMode::lit, 8, false), every = draw(kSize, gl::ViewMode::lit, 8, true);
    const double lit_ratio = total(half) / total(every);
    EXPECT_NEAR(air_ratio, 1.0, 0.01);
    EXPECT_NEAR(lit_ratio, 1.0, 0.01);

    constexpr int kScale = 4;
    const Image reference = resample(draw(kSize * kScale, gl::ViewMode::lit, 4, true), kSize.x, kSize.y);
    const auto mean_error = [&](const Image& image) {
        double error = 0.0;
        for (int y = 0; y < kSize.y; ++y)
            for (int x = 0; x < kSize.x; ++x)
                error += std::abs(luminance_at(image, {x, y}) - luminance_at(reference, {x, y}));
        return error / (kSize.x * kSize.y);
    };
    const double one = mean_error(draw(kSize, gl::ViewMode::lit, 1, false));
    const double eight = mean_error(half), eight_every = mean_error(every);
    EXPECT_LT(eight, one);
    EXPECT_LE(eight, eight_every * 1.05);
    std::cout << "8 samples, the air in 2 against at all 8: air " << air_ratio << "x, lit picture " << lit_ratio
              << "x; mean error against 4x box-filtered: 1 sample " << one << " cd/m^2, 8 samples " << eight
              << " (ratio " << eight / one << "), the air at every sample " << eight_every << "\n";
}

// Between the first sample's edges the later samples of an anti-aliased frame keep its surfaces
// (edge_mask.frag), added once for all of them with the frame's mean and seen through the air from
// the last sample's depths: in heavy haze the lit picture of a room under house light and a barred
// beam comes within half a per cent of shading every pixel at every sample (0.11 %; the kept
// surfaces left unattenuated, 65 % over), and its haze view, the air alone, is the same (with the
// kept surfaces in it, four times over).
TEST_F(HazeGLTest, TheKeptSurfacesOfLaterSamplesAreSeenThroughTheAir) {
    Scene show = dark_room();
    show.house_lux = 50.0f;  // every surface lit, so that most of the picture is kept
    show.gobos.push_back({"bars", bars(64)});
    show.spots.push_back(hung_spot("down", {0.0f, 0.0f, 5.0f}, 30.0f, 0));
    const Atmosphere air = haze(80.0f);
    renderer_->load(show);
    double edges = 0.0;
    const auto draw = [&](gl::ViewMode view, bool shade_every_sample) {
        gl::OffscreenTarget target(kSize);
        gl::FrameSettings settings{.size = kSize, .view = view, .shadows = true, .profile = true, .bodies = false};
        settings.atmosphere = air;
        settings.samples = 8;
        settings.shade_every_sample = shade_every_sample;
        auto stats = renderer_->render(show, show.spots, show.venue.cameras.front(), settings, target.framebuffer());
        EXPECT_TRUE(stats.has_value());
        if (stats && !shade_every_sample) edges = stats->edge_share;
        return renderer_->read_scene();
    };
    // The mean absolute difference of luminance over the mean luminance of `every`.
    const auto difference = [](const Image& kept, const Image& every) {
        double off = 0.0, total = 0.0;
        for (int y = 0; y < kSize.y; ++y)
            for (int x = 0; x < kSize.x; ++x) {
                off += std::abs(luminance_at(kept, {x, y}) - luminance_at(every, {x, y}));
                total += luminance_at(every, {x, y});
            }
        return off / total;
    };
    const double lit = difference(draw(gl::ViewMode::lit, false), draw(gl::ViewMode::lit, true));
    EXPECT_LT(edges, 0.3);  // most pixels kept: the test looks at them
    EXPECT_LT(lit, 0.005);
    const double air_alone = difference(draw(gl::ViewMode::haze, false), draw(gl::ViewMode::haze, true));
    EXPECT_LT(air_alone, 1e-5);
    std::cout << "8 samples keeping the first one's surfaces between its edges (" << 100.0 * edges
              << " % of pixels shaded again) against shading every pixel at every sample: lit picture " << 100.0 * lit
              << " % off, the air alone " << 100.0 * air_alone << " %\n";
}

// In the lit view the surfaces behind the haze lose its share: the light on the way to the
// floor and from the floor to the eye, exp(-extinction (d_light + d_eye)), and the air adds its
// own light on top.
TEST_F(HazeGLTest, SurfacesBehindTheHazeAreAttenuatedOnBothLegs) {
    Scene show = dark_room();
    show.gobos.push_back({"open", open_white(64)});
    show.spots.push_back(hung_spot("down", {0.0f, 0.0f, 5.0f}, 30.0f, 0));
    const Atmosphere air = haze(80.0f);
    const Image clear = render(show, {}, gl::ViewMode::lit);
    const Image hazy = render(show, air, gl::ViewMode::lit);
    const Image air_only = render(show, air, gl::ViewMode::haze);
    int considered = 0, matching = 0;
    for (int y = 0; y < kSize.y; ++y)
        for (int x = 0; x < kSize.x; ++x) {
            const Ray r = pixel_ray(show, x + 0.5, y + 0.5);
            if (r.dir.z >= 0.0) continue;
            const glm::dvec3 p = r.origin + (-r.origin.z / r.dir.z) * r.dir;
            if (glm::length(glm::dvec2(p)) > 0.9 * 5.0 * std::tan(glm::radians(15.0))) continue;  // the lit spot
            const double t_eye = glm::distance(p, r.origin), d_light = glm::distance(p, glm::dvec3(0, 0, 5));
            const double expected = luminance_at(clear, {x, y}) * std::exp(-air.extinction_per_m() * (t_eye + d_light));
            const double surface = luminance_at(hazy, {x, y}) - luminance_at(air_only, {x, y});
            ++considered;
            if (std::abs(surface - expected) <= 0.02 * expected) ++matching;
        }
    EXPECT_GT(considered, 200);
    EXPECT_GE(double(matching) / std::max(considered, 1), 0.97) << matching << " of " << considered;
}

// Clear air draws exactly what the renderer drew before haze existed (no air pass at all),
// whatever the phase function's settings, also right after a hazy frame; and a hazy still is
// the same twice over (the sample pattern is fixed).
TEST_F(HazeGLTest, ClearAirIsUntouchedAndHazyStillsAreDeterministic) {
    Scene show = dark_room();
    show.gobos.push_back({"bars", bars(64)});
    show.spots.push_back(hung_spot("down", {0.0f, 0.0f, 5.0f}, 30.0f, 0));
    const Image before = render(show, {}, gl::ViewMode::lit);
    const Image hazy = render(show, haze(30.0f), gl::ViewMode::lit);
    const Image after = render(show, {.haze_percent = 0.0f, .anisotropy = -0.5f}, gl::ViewMode::lit);
    EXPECT_EQ(before.pixels, after.pixels);
    EXPECT_NE(before.pixels, hazy.pixels);
    EXPECT_EQ(hazy.pixels, render(show, haze(30.0f), gl::ViewMode::lit).pixels);
    // A hazy frame leaves nothing behind for the next: seen from elsewhere, a frame drawn after it
    // is the frame drawn after a clear one (the air pass turns depth writes off; the next frame's
    // clear must not keep the old depths).
    Scene moved = show;
    moved.venue.cameras.front().position += glm::vec3(1.5f, 0.5f, 0.3f);
    render(show, {}, gl::ViewMode::lit);
    const Image after_clear = render(moved, haze(30.0f), gl::ViewMode::lit);
    render(show, haze(30.0f), gl::ViewMode::lit);
    EXPECT_EQ(after_clear.pixels, render(moved, haze(30.0f), gl::ViewMode::lit).pixels);
}

// The air's sampling noise: the difference between a frame and the converged one, relative to the
// converged air (RMS), over the pixels between `top` and `bottom` (corners, pixels).
struct AirNoise {
    double relative_rms = 0.0;
    int pixels = 0;
};
AirNoise air_noise(const Image& frame, const Image& converged, glm::ivec2 top, glm::ivec2 bottom) {
    double error = 0.0, level = 0.0;
    AirNoise n;
    for (int y = top.y; y <= bottom.y; ++y)
        for (int x = top.x; x <= bottom.x; ++x) {
            const double c = luminance_at(converged, {x, y});
            const double d = luminance_at(frame, {x, y}) - c;
            error += d * d;
            level += c * c;
            ++n.pixels;
        }
    n.relative_rms = std::sqrt(error / level);
    return n;
}

// The strongest spatial frequency of the noise `frame - converged` over a square of `side` pixels
// at `corner`, as a multiple of the mean of all (a discrete Fourier transform, the constant term
// left out): white noise peaks at about 3 for this many frequencies; a repeating pattern, such as
// interleaved gradient noise's diagonal ramps, many times that.
double noise_peak(const Image& frame, const Image& converged, glm::ivec2 corner, int side) {
    std::vector<double> noise;
    for (int y = 0; y < side; ++y)
        for (int x = 0; x < side; ++x)
            noise.push_back(luminance_at(frame, corner + glm::ivec2(x, y)) -
                            luminance_at(converged, corner + glm::ivec2(x, y)));
    double sum = 0.0, peak = 0.0;
    int count = 0;
    for (int v = 0; v < side; ++v)
        for (int u = 0; u < side; ++u) {
            if (u == 0 && v == 0) continue;
            double re = 0.0, im = 0.0;
            for (int y = 0; y < side; ++y)
                for (int x = 0; x < side; ++x) {
                    const double a = -2.0 * std::numbers::pi * double(u * x + v * y) / side;
                    re += noise[std::size_t(y * side + x)] * std::cos(a);
                    im += noise[std::size_t(y * side + x)] * std::sin(a);
                }
            const double magnitude = std::hypot(re, im);
            sum += magnitude;
            peak = std::max(peak, magnitude);
            ++count;
        }
    return peak / (sum / count);
}

// The air's samples differ from frame to frame and from sample to sample (the noise seed), the
// same seed giving the same frame: at 8 samples a frame the air is within 2 % (RMS, in the beam)
// of 64, a single frame's noise has no spatial period, and the seeds' frames average out.
TEST_F(HazeGLTest, TheAirsSamplingVariesPerFrameAndSampleAndConverges) {
    Scene show = dark_room();
    show.gobos.push_back({"open", open_white(16)});
    show.spots.push_back(hung_spot("down", {0.0f, 0.0f, 5.0f}, 30.0f, 0));
    const Atmosphere air = haze(30.0f);
    const Image converged = render(show, air, gl::ViewMode::haze, 1, 64);
    const Image one = render(show, air, gl::ViewMode::haze, 1, 1, 0);
    EXPECT_EQ(one.pixels, render(show, air, gl::ViewMode::haze, 1, 1, 0).pixels);
    EXPECT_NE(one.pixels, render(show, air, gl::ViewMode::haze, 1, 1, 1).pixels);
    // The beam's core from 1.5 m under the lens to 1 m above the floor, a third of its width there.
    const glm::ivec2 top = screen_of(show, {0.0f, 0.0f, 3.5f}), bottom = screen_of(show, {0.0f, 0.0f, 1.0f});
    const int half_width = (screen_of(show, {0.2f, 0.0f, 3.5f}) - top).x;
    const glm::ivec2 from = top - glm::ivec2(half_width, 0), to = bottom + glm::ivec2(half_width, 0);
    const AirNoise single = air_noise(one, converged, from, to);
    const AirNoise eight = air_noise(render(show, air, gl::ViewMode::haze, 1, 8), converged, from, to);
    EXPECT_GT(single.pixels, 500);
    EXPECT_LE(eight.relative_rms, 0.02);
    EXPECT_LT(eight.relative_rms, single.relative_rms);
    // A square inside the beam, below the lens.
    const glm::ivec2 centre = screen_of(show, {0.0f, 0.0f, 2.6f});
    const double peak = noise_peak(one, converged, centre - glm::ivec2(16), 32);
    EXPECT_LT(peak, 6.0);
    std::cout << "air noise over " << single.pixels << " pixels: 1 sample " << single.relative_rms << ", 8 samples "
              << eight.relative_rms << " (RMS, relative); strongest frequency " << peak << "x the mean\n";
}

}  // namespace
}  // namespace previs
