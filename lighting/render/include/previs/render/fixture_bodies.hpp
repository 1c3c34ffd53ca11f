// The moving heads themselves: base, yoke and head drawn as simple shapes that follow pan and
// tilt, with the lens glowing in the beam's colour. They take part in the depth prepass and
// the scene pass but cast no shadows, so that a moving head never invalidates the cached maps.
#pragma once

#include <span>

#include "previs/core/spot.hpp"
#include "previs/render/gl_object.hpp"

namespace previs::gl {

class FixtureBodies {
public:
    FixtureBodies();
    // Draws every spot's body with `program` bound (scene.vert's locations); with materials,
    // also albedo, roughness and the lens's emission.
    void draw(GLuint program, std::span<const Spot> spots, bool with_materials) const;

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
};

}  // namespace previs::gl
