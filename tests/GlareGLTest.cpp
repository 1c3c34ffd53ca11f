// The glare of over-exposed light (render/glare.hpp): its pyramid keeps the excess's energy at
// every level, falls off away from the source, and is nothing where nothing exceeds white; the
// output pass shows a picture without over-exposure exactly as without glare.
#include <gtest/gtest.h>

#include <vector>

#include "gl_test_suite.hpp"
#include "previs/core/exposure.hpp"
#include "previs/core/mesh.hpp"
#include "previs/render/glare.hpp"

namespace previs {
namespace {

constexpr glm::ivec2 kScene{256, 192};

class GlareGLTest : public test::GlTestSuite {
protected:
    // A scene target of kScene texels, 0 but for `value` (cd/m^2, grey) in the 4 x 4 block at
    // (128, 96), built into `glare` at `exposure`; the finest level read back (half size, RGBA).
    static std::vector<float> finest_level(gl::Glare& glare, float value, float exposure) {
        std::vector<float> texels(std::size_t(kScene.x) * kScene.y * 4, 0.0f);
        for (int y = 96; y < 100; ++y)
            for (int x = 128; x < 132; ++x)
                for (int c = 0; c < 3; ++c) texels[(std::size_t(y) * kScene.x + x) * 4 + c] = value;
        gl::Texture scene = gl::create_texture(GL_TEXTURE_2D);
        glTextureStorage2D(scene.id(), 1, GL_RGBA32F, kScene.x, kScene.y);
        glTextureSubImage2D(scene.id(), 0, 0, 0, kScene.x, kScene.y, GL_RGBA, GL_FLOAT, texels.data());
        gl::VertexArray empty = gl::create_vertex_array();
        glare.build(scene.id(), kScene, exposure, empty.id());
        std::vector<float> out(std::size_t(kScene.x / 2) * (kScene.y / 2) * 4);
        glGetTextureImage(glare.texture(), 0, GL_RGBA, GL_FLOAT, GLsizei(out.size() * sizeof(float)), out.data());
        return out;
    }
};

TEST_F(GlareGLTest, EachLevelKeepsTheExcessOverWhite) {
    auto glare = gl::Glare::create();
    ASSERT_TRUE(glare) << glare.error().message;
    // Exposed, the block is 100 x white: an excess of 99 over 16 pixels.
    const std::vector<float> finest = finest_level(*glare, 100.0f / 0.01f, 0.01f);
    double energy = 0.0;  // in full-size pixels: a texel of the finest level covers 4
    for (std::size_t i = 0; i < finest.size(); i += 4) energy += 4.0 * finest[i];
    EXPECT_NEAR(energy / (gl::kGlareLevels * 99.0 * 16.0), 1.0, 0.03);
    // Away from the block it falls off, on every side alike.
    const auto at = [&](int x, int y) { return finest[(std::size_t(y) * (kScene.x / 2) + x) * 4]; };
    // The block covers texels 64 and 65 across, 48 and 49 down. (Farther out the coarsest levels'
    // few texels and the picture's edges make it less round.)
    float previous = at(65, 49);
    for (const int d : {2, 4, 8, 16, 32}) {
        SCOPED_TRACE(d);
        EXPECT_LT(at(65 + d, 49), previous);
        EXPECT_GT(at(65 + d, 49), 0.0f);
        EXPECT_NEAR(at(64 - d, 49) / at(65 + d, 49), 1.0, 0.05);
        if (d <= 16) {
            EXPECT_NEAR(at(65, 49 + d) / at(65 + d, 49), 1.0, 0.05);
            EXPECT_NEAR(at(65, 48 - d) / at(65 + d, 49), 1.0, 0.05);
        }
        previous = at(65 + d, 49);
    }
}

TEST_F(GlareGLTest, NothingOverWhiteMakesNoGlare) {
    auto glare = gl::Glare::create();
    ASSERT_TRUE(glare) << glare.error().message;
    const std::vector<float> finest = finest_level(*glare, 0.99f / 0.01f, 0.01f);
    for (std::size_t i = 0; i < finest.size(); i += 4)
        for (int c = 0; c < 3; ++c) ASSERT_EQ(finest[i + c], 0.0f) << "texel " << i / 4 << " channel " << c;
}

// A floor lit below white looks the same with and without glare, byte for byte; lit far over it,
// the floor around the hot spot gets brighter.
TEST_F(GlareGLTest, TheOutputChangesOnlyWhereSomethingOverExposes) {
    test::Scene show;
    show.house_lux = 0.0f;
    show.venue.materials.push_back({.name = "grey", .albedo = glm::vec3(0.5f)});
    show.venue.meshes.push_back(make_plane({12, 12}));
    show.venue.objects.push_back({.name = "floor", .mesh = 0, .material = 0});
    show.venue.cameras.push_back({.name = "above", .position = {0, -1, 6}, .target = {0, 0, 0}, .fov_deg = 50});
    Image white(4, 4, 3);
    std::fill(white.pixels.begin(), white.pixels.end(), 1.0f);
    show.gobos.push_back({"open", white});
    Spot s;
    s.body_size = glm::vec3(0.0f);
    s.position = {0, 0, 4};
    s.beam_angle_deg = 10.0f;
    s.field_angle_deg = 14.0f;
    s.candela = 20000.0f;  // 1,250 lx on axis, 200 cd/m^2 off the grey floor
    show.spots.push_back(s);
    renderer_->load(show);
    const auto picture = [&](float ev100, bool glare) {
        gl::OffscreenTarget target(kScene);
        gl::FrameSettings settings{.size = kScene, .exposure_ev100 = ev100};
        settings.glare = glare;
        test::drawn(renderer_->render(show, show.spots, show.venue.cameras[0], settings, target.framebuffer()));
        return target.read_display();
    };
    // At EV 8 white is 307 cd/m^2: nothing exceeds it.
    EXPECT_EQ(picture(8.0f, true).pixels, picture(8.0f, false).pixels);
    // At EV 2, 4.8 cd/m^2: the spot is 40 x white, and its glare lights the dark floor beside it.
    const DisplayImage with = picture(2.0f, true), without = picture(2.0f, false);
    int brighter = 0;
    for (std::size_t i = 0; i < with.pixels.size(); ++i) brighter += with.pixels[i] > without.pixels[i];
    EXPECT_GT(brighter, 1000);
}

}  // namespace
}  // namespace previs
