#version 450 core
// Fixture bodies (fixture_bodies.cpp): unit parts, each instance one part of one fixture, placed
// (turned, scaled along its own axes, moved) and glowing per instance.

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
// Per instance (FixtureBodies::Instance):
layout(location = 2) in mat4 a_model;     // locations 2..5
layout(location = 6) in vec4 a_emission;  // rgb cd/m^2 of the lens on a head's front cap, else 0

layout(location = 0) uniform mat4 u_view_projection;

out vec3 v_normal;
out vec3 v_part;  // the position in the unit part: where the lens is
flat out vec3 v_emission;

void main() {
    mat3 m = mat3(a_model);
    // The model is a rotation times a scale: its inverse transpose is m with each column divided
    // by its squared length, no inverse needed per vertex.
    v_normal = m * (a_normal / vec3(dot(m[0], m[0]), dot(m[1], m[1]), dot(m[2], m[2])));
    v_part = a_position;
    v_emission = a_emission.rgb;
    gl_Position = u_view_projection * (a_model * vec4(a_position, 1.0));
}
