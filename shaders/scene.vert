#version 450 core
// Scene, depth prepass and shadow passes: world positions for the spots' projections, clip
// space for the camera that draws (in the shadow pass, the spot itself). Venue objects come one
// draw each (u_model); fixture bodies come instanced, their placement and glow per instance.

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;

struct Instance {                  // std430; must match BodyInstance in fixture_bodies.cpp
    mat4 model;
    vec4 emission;                 // rgb cd/m^2
};
layout(std430, binding = 2) readonly buffer Instances { Instance instances[]; };

layout(location = 0) uniform mat4 u_model;
layout(location = 1) uniform mat4 u_view_projection;  // the camera that draws
layout(location = 2) uniform mat3 u_normal_matrix;    // occupies locations 2..4
layout(location = 16) uniform bool u_instanced;

// The depth prepass draws with this same shader, so the scene pass can test depth for equality.
invariant gl_Position;

out vec3 v_world;
out vec3 v_normal;
flat out vec3 v_emission;
flat out int v_body;  // 1 for a fixture body

void main() {
    mat4 model = u_model;
    mat3 normal_matrix = u_normal_matrix;
    v_emission = vec3(0.0);
    v_body = u_instanced ? 1 : 0;
    if (u_instanced) {
        model = instances[gl_InstanceID].model;
        normal_matrix = transpose(inverse(mat3(model)));
        v_emission = instances[gl_InstanceID].emission.rgb;
    }
    vec4 world = model * vec4(a_position, 1.0);
    v_world = world.xyz;
    v_normal = normal_matrix * a_normal;
    gl_Position = u_view_projection * world;
}
