// A saved show reloads to the same rendering: the demo with fixtures added through a rig edit
// and looks set, drawn, saved with io::save_show, loaded with io::load_show and drawn again by a
// renderer of its own: the same linear pixels, exactly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <filesystem>
#include <glm/glm.hpp>
#include <vector>

#include "previs/core/aim.hpp"
#include "previs/core/rig_edit.hpp"
#include "previs/core/show.hpp"
#include "previs/io/fixture_library.hpp"
#include "previs/io/show_file.hpp"
#include "previs/render/context.hpp"
#include "previs/render/renderer.hpp"
#include "gl_test_suite.hpp"
#include "temp_dir_test.hpp"

namespace previs {
namespace {

namespace fs = std::filesystem;

const fs::path source_dir = PREVIS_SOURCE_DIR;
const fs::path gobo_dir = source_dir / "gobos";

constexpr glm::ivec2 kSize{320, 180};
// A time at which the demo's spinning gobos have turned, and a camera's exposure.
constexpr double kTime = 1.5, kExposure = 1.0 / 30.0;

class SavedShowGLTest : public test::TempDirTest {
protected:
    SavedShowGLTest() : TempDirTest("previs-saved-show-") {}
    void TearDown() override {
        test::expect_no_gl_errors();  // GL errors of the test's own context, made in the test
        TempDirTest::TearDown();
    }

    // The show from its first camera (the demo's foh), bodies and shadows on, by a new renderer:
    // nothing (no shadow layer, no gobo upload) carries over from drawing another show.
    static Image render(const Show& show) {
        auto renderer = gl::Renderer::create();
        EXPECT_TRUE(renderer) << renderer.error().message;
        if (!renderer) return {};
        renderer->load(show);
        gl::OffscreenTarget target(kSize);
        const std::vector<Spot> spots = frame_spots(show, kTime, kExposure);
        test::drawn(renderer->render(show, spots, show.venue.cameras.front(), {.size = kSize}, target.framebuffer()));
        return renderer->read_scene();
    }

    static std::size_t differing_values(const Image& a, const Image& b) {
        EXPECT_EQ(a.pixels.size(), b.pixels.size());
        std::size_t n = 0;
        for (std::size_t i = 0; i < std::min(a.pixels.size(), b.pixels.size()); ++i) n += a.pixels[i] != b.pixels[i];
        return n;
    }
};

TEST_F(SavedShowGLTest, ASavedShowReloadsToTheSamePixels) {
    auto context = gl::create_headless_context();
    ASSERT_TRUE(context) << context.error().message;
    gl::enable_debug_error_checks();
    const fs::path demo = dir() / "demo";
    fs::copy(source_dir / "venues/demo", demo, fs::copy_options::recursive);
    auto loaded = io::load_show(demo / "show.json", gobo_dir);
    ASSERT_TRUE(loaded) << loaded.error().message;
    Show show = std::move(*loaded);
    const Image demo_picture = render(show);

    // Two LED PARs (a type the demo lacks) hung in a gap of the back truss, aimed downstage.
    const auto par = io::add_fixture_type(show, "led_par", demo, gobo_dir);
    ASSERT_TRUE(par) << par.error().message;
    const std::size_t first = show.rig.fixtures.size();
    const auto added = plan_add(show.rig, {.type = *par, .count = 2, .universe = 3});
    ASSERT_TRUE(added) << added.error().message;
    apply_rig_edit(show, *added);
    const std::vector<std::size_t> pars{first, first + 1};
    const auto hung = plan_hang(show.rig, pars, {-4.0f, 2.5f, 6.4f}, {-2.0f, 2.5f, 6.4f});
    ASSERT_TRUE(hung) << hung.error().message;
    apply_rig_edit(show, *hung);
    const glm::vec3 targets[] = {{-3.0f, -1.0f, 0.0f}, {-1.6f, 0.3f, 0.0f}};
    const glm::vec3 colors[] = {{1.0f, 0.2f, 0.1f}, {0.1f, 0.9f, 0.3f}};
    for (std::size_t k = 0; k < 2; ++k) {
        FixtureState& look = show.fixture_states[pars[k]];
        const auto aimed =
            aim_at(show.rig.fixtures[pars[k]], show.rig.types[*par], targets[k], {look.pan_deg, look.tilt_deg});
        ASSERT_TRUE(aimed);
        look.pan_deg = aimed->pan_deg;
        look.tilt_deg = aimed->tilt_deg;
        look.color = colors[k];
        look.dimmer = 0.7f + 0.3f * float(k);
    }
    // And a moving head's look changed: Profile 1 wider, its gobo turned on.
    show.fixture_states[1].zoom_deg = 33.3f;
    show.fixture_states[1].gobos[0].rotation_deg = 71.7f;
    show.fixture_states[1].dimmer = 0.61f;

    const Image edited = render(show);
    ASSERT_EQ(edited.pixels.size(), std::size_t(kSize.x) * kSize.y * 3);
    // The edits are in the picture, so a reload that lost one would show.
    EXPECT_GT(differing_values(edited, demo_picture), 1000u);

    ASSERT_TRUE(io::save_show(demo / "saved.json", show));
    auto reloaded = io::load_show(demo / "saved.json", gobo_dir);
    ASSERT_TRUE(reloaded) << reloaded.error().message;
    ASSERT_EQ(reloaded->rig.fixtures.size(), first + 2);
    EXPECT_EQ(differing_values(render(*reloaded), edited), 0u);
}

}  // namespace
}  // namespace previs
