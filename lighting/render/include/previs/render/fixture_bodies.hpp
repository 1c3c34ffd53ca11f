// The moving heads themselves: base, yoke and head drawn as simple shapes that follow pan and
// tilt, with the lens glowing in the beam's colour; a fixture without a lens (a hazer) as a box.
// They take part in the depth prepass and the scene pass but cast no shadows, so that a moving
// head never invalidates the cached maps.
#pragma once

#include <span>

#include "previs/core/spot.hpp"
#include "previs/render/gl_object.hpp"

namespace previs::gl {

class FixtureBodies {
public:
    FixtureBodies();
    // Places every spot's parts for this frame: one instance each, two instanced draws in all.
    void update(std::span<const Spot> spots);
    // Draws them with `program` bound (scene.vert's locations); with materials, also albedo
    // and roughness (the lens's glow travels with its instance).
    void draw(GLuint program, bool with_materials) const;

private:
    struct Part {
        GLsizei index_count;
        std::size_t first_index;
        GLint base_vertex;
    };
    VertexArray vertex_array_;
    Buffer vertex_buffer_;
    Buffer index_buffer_;
    Part box_{}, cylinder_{};
    Buffer instances_;
    std::size_t instance_capacity_ = 0;
    GLsizei boxes_ = 0, cylinders_ = 0;  // instances: the boxes first, then the cylinders
};

}  // namespace previs::gl
