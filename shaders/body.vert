#version 450 core
// Fixture bodies (fixture_bodies.cpp): unit parts, each instance one part of one fixture, placed
// (turned, scaled along its own axes, moved) and glowing per instance.

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;

struct Instance {                  // std430; must match BodyInstance in fixture_bodies.cpp
    mat4 model;
    vec4 emission;                 // rgb cd/m^2 of the lens on a head's front cap, else 0
};
layout(std430, binding = 2) readonly buffer Instances { Instance instances[]; };

layout(location = 0) uniform mat4 u_view_projection;
layout(location = 3) uniform int u_first_instance;  // of this draw's part in instances[]

out vec3 v_normal;
out vec3 v_part;  // the position in the unit part: where the lens is
flat out vec3 v_emission;

void main() {
    Instance instance = instances[u_first_instance + gl_InstanceID];
    mat3 m = mat3(instance.model);
    // The model is a rotation times a scale: its inverse transpose is m with each column divided
    // by its squared length, no inverse needed per vertex.
    v_normal = m * (a_normal / vec3(dot(m[0], m[0]), dot(m[1], m[1]), dot(m[2], m[2])));
    v_part = a_position;
    v_emission = instance.emission.rgb;
    gl_Position = u_view_projection * (instance.model * vec4(a_position, 1.0));
}
