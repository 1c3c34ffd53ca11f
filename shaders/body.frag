#version 450 core
// Fixture bodies: the house light and the lens's glow only. Lighting them by every beam would
// cost a CPU rasteriser dearly (their small triangles waste most of each SIMD block) for little
// to see, and their own program keeps the scene pass's spot loop out of their fragments.

layout(location = 1) uniform vec3 u_albedo;
layout(location = 2) uniform float u_house_lux;

in vec3 v_normal;
in vec3 v_part;
flat in vec3 v_emission;

layout(location = 0) out vec4 o_color;

const float PI = 3.14159265358979;
// The lens: a disc of this radius (of the head's) on the head's front cap, z = 0 of the unit
// cylinder (fixture_bodies.cpp kLensShare: the glow is sized by it). The side lies farther out (no
// polygon of 6 or more sides comes nearer than 0.87).
const float LENS_RADIUS = 0.8;

void main() {
    vec3 n = normalize(v_normal);  // back faces are culled
    // As scene.frag's house light; alpha the illuminance (lux) the surface receives.
    float house = u_house_lux * (0.75 + 0.25 * n.z);
    bool lens = v_part.z < 0.5 && dot(v_part.xy, v_part.xy) < LENS_RADIUS * LENS_RADIUS;
    o_color = vec4(u_albedo / PI * house + (lens ? v_emission : vec3(0.0)), house);
}
