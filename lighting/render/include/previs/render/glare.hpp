// The glare of over-exposed light, as a camera's lens and sensor spread it: what the exposed
// picture holds beyond the display's white, blurred over a pyramid of levels each half the size of
// the one above (down: 4 x 4 boxes; up: 3 x 3 tents, each level adding the coarser ones), so a
// lens looking into the camera or a hot spot glows with a falloff instead of ending in a clipped
// edge. A picture that nowhere exceeds white gets none. The output pass adds kGlareShare of it
// to the exposed picture before the tone curve; the scene target (EXR, readbacks) stays as lit.
#pragma once

#include <glm/glm.hpp>
#include <vector>

#include "previs/core/result.hpp"
#include "previs/render/gl_object.hpp"

namespace previs::gl {

// The share of the excess light that the glare spreads: a photographic lens's veiling glare is a
// few per cent.
inline constexpr float kGlareShare = 0.04f;
// Levels below the half-size one: the coarsest is 1/64 of the picture, a glow about a tenth of
// the frame across.
inline constexpr int kGlareLevels = 6;

class Glare {
public:
    static Result<Glare> create();

    // The glare of `scene` (the HDR scene colour, cd/m^2, `size` texels) at `exposure` (display
    // value per cd/m^2), in texture(): half the picture's size, the mean of its levels' blurs.
    // Leaves blending off and the framebuffer binding changed; `empty_vertex_array` draws the
    // full-screen triangle.
    void build(GLuint scene, glm::ivec2 size, float exposure, GLuint empty_vertex_array);
    GLuint texture() const { return levels_.empty() ? 0 : levels_.front().texture.id(); }

private:
    Glare() = default;
    void resize(glm::ivec2 size);

    struct Level {
        Texture texture;
        Framebuffer framebuffer;
        glm::ivec2 size{0};
    };
    Program down_;
    Program up_;
    Sampler linear_;  // for the scene, which keeps its own nearest filtering
    std::vector<Level> levels_;
    glm::ivec2 size_{0};
};

}  // namespace previs::gl
