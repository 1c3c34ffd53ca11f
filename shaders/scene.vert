#version 450 core
// Scene, depth prepass and shadow passes: world positions for the spots' projections, clip
// space for the camera that draws (in the shadow pass, the spot itself). Venue objects come one
// draw each (u_model); the fixture bodies have their own program (body.vert).

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;

layout(location = 0) uniform mat4 u_model;
layout(location = 1) uniform mat4 u_view_projection;  // the camera that draws
layout(location = 2) uniform mat3 u_normal_matrix;    // occupies locations 2..4

// The depth prepass draws with this same shader, so the scene pass can test depth for equality.
invariant gl_Position;

out vec3 v_world;
out vec3 v_normal;

void main() {
    vec4 world = u_model * vec4(a_position, 1.0);
    v_world = world.xyz;
    v_normal = u_normal_matrix * a_normal;
    gl_Position = u_view_projection * world;
}
