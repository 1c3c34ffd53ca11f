// Move-only owners of OpenGL names (after Magnum GL/Buffer.h): deleted copy, noexcept move, and
// an empty state that needs no context, so a moved-from or default object is free to destroy.
#pragma once

#include <epoxy/gl.h>

#include <utility>

namespace previs::gl {

template <void (*Delete)(GLuint)>
class Object {
public:
    Object() noexcept = default;
    explicit Object(GLuint id) noexcept : id_(id) {}
    Object(const Object&) = delete;
    Object& operator=(const Object&) = delete;
    Object(Object&& other) noexcept : id_(std::exchange(other.id_, 0)) {}
    Object& operator=(Object&& other) noexcept {
        if (this != &other) {
            reset();
            id_ = std::exchange(other.id_, 0);
        }
        return *this;
    }
    ~Object() { reset(); }

    GLuint id() const noexcept { return id_; }
    explicit operator bool() const noexcept { return id_ != 0; }
    void reset() noexcept {
        if (id_ != 0) Delete(std::exchange(id_, 0));
    }

private:
    GLuint id_ = 0;
};

namespace detail {
inline void delete_buffer(GLuint id) { glDeleteBuffers(1, &id); }
inline void delete_texture(GLuint id) { glDeleteTextures(1, &id); }
inline void delete_framebuffer(GLuint id) { glDeleteFramebuffers(1, &id); }
inline void delete_vertex_array(GLuint id) { glDeleteVertexArrays(1, &id); }
inline void delete_program(GLuint id) { glDeleteProgram(id); }
inline void delete_shader(GLuint id) { glDeleteShader(id); }
inline void delete_query(GLuint id) { glDeleteQueries(1, &id); }
inline void delete_sampler(GLuint id) { glDeleteSamplers(1, &id); }
}  // namespace detail

using Buffer = Object<detail::delete_buffer>;
using Texture = Object<detail::delete_texture>;
using Framebuffer = Object<detail::delete_framebuffer>;
using VertexArray = Object<detail::delete_vertex_array>;
using Program = Object<detail::delete_program>;
using Shader = Object<detail::delete_shader>;
using Query = Object<detail::delete_query>;
using Sampler = Object<detail::delete_sampler>;

// DSA creation (GL 4.5).
inline Buffer create_buffer() {
    GLuint id = 0;
    glCreateBuffers(1, &id);
    return Buffer(id);
}
inline Texture create_texture(GLenum target) {
    GLuint id = 0;
    glCreateTextures(target, 1, &id);
    return Texture(id);
}
inline Framebuffer create_framebuffer() {
    GLuint id = 0;
    glCreateFramebuffers(1, &id);
    return Framebuffer(id);
}
inline Query create_query(GLenum target) {
    GLuint id = 0;
    glCreateQueries(target, 1, &id);
    return Query(id);
}
inline Sampler create_sampler() {
    GLuint id = 0;
    glCreateSamplers(1, &id);
    return Sampler(id);
}
inline VertexArray create_vertex_array() {
    GLuint id = 0;
    glCreateVertexArrays(1, &id);
    return VertexArray(id);
}

}  // namespace previs::gl
