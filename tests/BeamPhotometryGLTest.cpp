// The beam's photometry as the renderer draws it, measured on a floor the way a light meter
// would: one spot hung 4 m above a white floor, seen from straight above, its illuminance read
// pixel by pixel (the scene target's w). Against literal figures (photometry.hpp's definitions,
// computed apart): the on-axis illuminance I / d^2, the angles at which the intensity falls to
// 50 % and 10 % of its peak (the beam and field angles), and the flux that lands on the floor,
// from a 1 degree pin beam to a 90 degree flood.
#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <optional>
#include <vector>

#include "previs/core/fixture_spot.hpp"
#include "previs/core/photometry.hpp"
#include "previs/core/show.hpp"
#include "previs/io/fixture_type_file.hpp"
#include "previs/render/context.hpp"
#include "previs/render/renderer.hpp"
#include "gl_test_suite.hpp"
#include "reference_projection.hpp"

namespace previs {
namespace {

constexpr glm::ivec2 kSize{320, 320};
constexpr double kHeight = 4.0;  // the lens above the floor, m

struct Measured {
    double on_axis_lux = 0.0;
    double beam_deg = 0.0;   // where I / I0 falls to 0.5, full angle
    double field_deg = 0.0;  // to 0.1
    double flux_lm = 0.0;    // the illuminance summed over the floor
};

class BeamPhotometryGLTest : public test::GlTestSuite {
protected:
    // The floor under `spot` (hung at kHeight, pointing down) as the camera straight above sees it,
    // its view just holding the profile's cutoff.
    static Measured measure(Spot spot) {
        spot.name = "spot";
        spot.body_size = glm::vec3(0.0f);  // the light, not the fixture
        spot.position = {0.0f, 0.0f, float(kHeight)};
        const double reach = kHeight * std::tan(test::ReferenceProfile(spot).frustum_half());
        test::Scene scene;
        scene.house_lux = 0.0f;
        scene.venue.materials.push_back({.name = "white", .albedo = glm::vec3(1.0f), .roughness = 1.0f});
        scene.venue.meshes.push_back(make_plane(glm::vec2(float(2.5 * reach))));
        scene.venue.objects.push_back({.name = "floor", .mesh = 0, .material = 0});
        const double camera_z = 3.0 * kHeight;
        const float fov = float(2.0 * glm::degrees(std::atan(1.1 * reach / camera_z)));
        scene.venue.cameras.push_back(
            {.name = "above", .position = {0.0f, 1e-5f, float(camera_z)}, .target = {0, 0, 0}, .fov_deg = fov});
        Image open(16, 16, 3);
        std::fill(open.pixels.begin(), open.pixels.end(), 1.0f);
        scene.gobos.push_back({"open", open});
        scene.spots.push_back(spot);

        renderer_->load(scene);
        gl::OffscreenTarget target(kSize);
        test::drawn(
            renderer_->render(scene, scene.spots, scene.venue.cameras[0], {.size = kSize}, target.framebuffer()));
        const Image lux = renderer_->sample_scene(kSize);  // w: the illuminance
        const Aabb bounds = scene.venue.bounds();
        const auto floor_at = [&](double x, double y) {
            return test::pixel_on_plane(scene.venue.cameras[0], kSize, x, y, 0.0, bounds);
        };

        Measured m;
        // The flux: each pixel's illuminance times the floor area it covers.
        for (int y = 0; y < kSize.y; ++y)
            for (int x = 0; x < kSize.x; ++x) {
                const auto p = floor_at(x, y), px = floor_at(x + 1, y), py = floor_at(x, y + 1);
                if (!p || !px || !py) continue;
                m.flux_lm += double(lux.at(x, y, 3)) * glm::length(glm::cross(*px - *p, *py - *p));
            }
        // The profile along the row through the axis, outwards from the centre: I / I0 from the
        // illuminance, E = I cos^3(theta) / h^2 on the floor.
        const int row = kSize.y / 2, centre = kSize.x / 2;
        const auto theta_at = [&](int x) {
            const glm::dvec3 p = *floor_at(x, row);
            return std::atan(glm::length(glm::dvec2(p)) / kHeight);
        };
        const auto relative = [&](int x) {
            const double c = std::cos(theta_at(x));
            return double(lux.at(x, row, 3)) / (c * c * c);
        };
        const double peak = relative(centre);
        m.on_axis_lux = peak;
        const auto crossing = [&](double level) {
            for (int x = centre + 1; x < kSize.x; ++x) {
                const double a = relative(x - 1) / peak, b = relative(x) / peak;
                if (b > level) continue;
                const double t = (a - level) / (a - b);
                return 2.0 * glm::degrees(theta_at(x - 1) + t * (theta_at(x) - theta_at(x - 1)));
            }
            return 0.0;
        };
        m.beam_deg = crossing(0.5);
        m.field_deg = crossing(0.1);
        return m;
    }
};

struct Case {
    float beam, field;
    double candela;  // of 1,000 lm, literal (an independent integration of the profile)
};

// 1 000 lm at 1, 3.8 (the old narrow-beam failure), 5.5, 25, 55 and 90 degrees.
TEST_F(BeamPhotometryGLTest, TheFloorShowsTheBeamAndFieldAnglesTheInverseSquareAndTheFlux) {
    const Case cases[] = {{1.0f, 1.3f, 4.06288e6}, {3.8f, 5.0f, 279539.0},  {5.5f, 7.0f, 135781.0},
                          {25.0f, 50.0f, 4306.18}, {55.0f, 70.0f, 1389.24}, {90.0f, 117.0f, 534.82}};
    for (const Case& c : cases) {
        SCOPED_TRACE(c.beam);
        Spot s;
        s.beam_angle_deg = c.beam;
        s.field_angle_deg = c.field;
        s.candela = beam_candela(1000.0f, {c.beam, c.field});
        EXPECT_NEAR(s.candela, c.candela, c.candela * 1e-5);
        const Measured m = measure(s);
        EXPECT_NEAR(m.on_axis_lux, c.candela / (kHeight * kHeight), 0.02 * c.candela / (kHeight * kHeight));
        EXPECT_NEAR(m.beam_deg, c.beam, 0.01 * c.beam);
        EXPECT_NEAR(m.field_deg, c.field, 0.01 * c.field);
        EXPECT_NEAR(m.flux_lm, 1000.0, 20.0);
    }
}

// Dimmer and filter scale the light that lands: a 25 deg wash at half its dimmer through a
// filter passing 40 % of red delivers 1,000 x 0.5 x 0.4 = 200 lm of it.
TEST_F(BeamPhotometryGLTest, TheFluxFollowsTheDimmerAndTheFilter) {
    Spot s;
    s.beam_angle_deg = 25.0f;
    s.field_angle_deg = 50.0f;
    s.candela = beam_candela(1000.0f, {25.0f, 50.0f});
    s.intensity = 0.5f;
    s.color = {0.4f, 0.4f, 0.4f};
    EXPECT_NEAR(measure(s).flux_lm, 200.0, 4.0);
}

// The demo's beam at its narrowest, as a built-in type makes it: beam_190 (3.8 deg in a 5 deg
// field, 7,950 lm). The old cone reached 31 % of its intensity on axis and 10.6 % of its flux.
TEST_F(BeamPhotometryGLTest, ANarrowBuiltInBeamReachesItsFullIntensityOnAxis) {
    const std::filesystem::path source(PREVIS_SOURCE_DIR);
    auto type = io::load_fixture_type(source / "lighting/profiles/beam_190.json", source / "gobos");
    ASSERT_TRUE(type) << type.error().message;
    FixtureState state = home_state(*type, type->modes.at(0));
    state.dimmer = 1.0f;
    state.shutter = ShutterMode::open;
    state.strobe_hz = 0.0f;
    const Spot s = fixture_spot(Fixture{}, *type, state, 0.0, 0.0,
                                [](const std::string&) -> std::optional<std::size_t> { return 0; });
    EXPECT_FLOAT_EQ(s.intensity, 1.0f);
    EXPECT_FLOAT_EQ(s.beam_angle_deg, 3.8f);
    EXPECT_FLOAT_EQ(s.field_angle_deg, 5.0f);
    EXPECT_NEAR(s.candela, 2.22234e6, 30.0);
    const Measured m = measure(s);
    EXPECT_NEAR(m.on_axis_lux, 2.22234e6 / 16.0, 0.02 * 2.22234e6 / 16.0);
    EXPECT_NEAR(m.flux_lm, 7950.0, 0.02 * 7950.0);
}

}  // namespace
}  // namespace previs
