#version 450 core
// Scene pass: every spot is a projector camera (shared/gobo-projection.md). Per fragment and
// spot: light-space position, divide by w, map to [0,1] = gobo UV, sample the gobo always, then
// keep the sample only inside the projector's frustum and where the spot's shadow map sees the
// point, and weight it by the spot's light. Only spots that the tile culling kept are visited.
// The view modes show the projection steps one by one for a single spot.
//
// Built twice: with FULL_OPTICS defined (second gobo wheel, prism) for frames that use them, and
// without, because a CPU rasteriser pays for texture reads in branches even when not taken.

#extension GL_GOOGLE_include_directive : require
#include "spot_light.glsl"

layout(std430, binding = 1) readonly buffer TileMasks { uint masks[]; };  // from cull.comp
layout(location = 5) uniform vec3 u_albedo;
layout(location = 6) uniform float u_roughness;
layout(location = 7) uniform vec3 u_eye;
layout(location = 8) uniform int u_spot_count;
layout(location = 9) uniform int u_view;         // 0 lit, 1 uv, 2 gobo, 3 clip
layout(location = 10) uniform int u_debug_spot;  // the spot the uv/gobo/clip views show
layout(location = 11) uniform float u_house_lux;
layout(location = 12) uniform int u_tiles_x;       // cull.comp's surface parts per row (8 x 8 pixels each)
layout(location = 13) uniform int u_words;         // mask words per tile
layout(location = 15) uniform float u_extinction;  // the haze's, 1/m; 0 in clear air
// The part of a pixel's side a sample covers (1 / sqrt(samples)): the gobo is prefiltered over
// the sample's footprint, not the pixel's, so that the samples' mean is as sharp as one large frame.
layout(location = 16) uniform float u_footprint;

in vec3 v_world;
in vec3 v_normal;

layout(location = 0) out vec4 o_color;

// Illuminance (lux) the spot throws on a surface with normal n at `world`, before the gobo.
vec3 illuminance(Spot s, vec3 world, vec3 n, out vec3 l) {
    vec3 to_light = s.position_intensity.xyz - world;
    float d2 = max(dot(to_light, to_light), 1e-4);
    l = to_light * inversesqrt(d2);
    // The haze between the lens and the surface takes its share on the way (none in clear air).
    float through_air = exp(-u_extinction * sqrt(d2));
    return s.color_exponent.rgb *
           (s.position_intensity.w * beam_profile(s, -l) * max(dot(n, l), 0.0) / d2 * through_air);
}

// Lambert plus an energy-normalised Blinn-Phong lobe with a dielectric's 4 % reflectance.
vec3 brdf(vec3 n, vec3 l, vec3 v) {
    float alpha = max(u_roughness * u_roughness, 1e-3);
    float shininess = 2.0 / (alpha * alpha) - 2.0;
    vec3 h = normalize(l + v);
    float specular = 0.04 * (shininess + 8.0) / (8.0 * PI) * pow(max(dot(n, h), 0.0), shininess);
    return u_albedo / PI + vec3(specular);
}

void main() {
    vec3 n = normalize(v_normal);
    if (!gl_FrontFacing) n = -n;
    vec3 v = normalize(u_eye - v_world);
    // In uniform control flow.
    vec3 world_dx = dFdx(v_world) * u_footprint, world_dy = dFdy(v_world) * u_footprint;

    if (u_view != 0) {
        Projection p = project(spots[u_debug_spot], v_world, world_dx, world_dy);
        if (u_view == 1) o_color = vec4(p.uv, 0.0, 1.0);
        else if (u_view == 2) o_color = vec4(p.gobo, 1.0);
        else o_color = vec4(p.inside ? p.gobo : vec3(0.0), 1.0);
        return;
    }

    // House light: a dim, slightly top-weighted ambient so unlit parts stay readable. Alpha
    // carries the illuminance (lux) the surface receives, light meter style: the luminance of the
    // light arriving, before the surface reflects it.
    float house = u_house_lux * (0.75 + 0.25 * n.z);
    vec3 radiance = u_albedo / PI * house;
    vec3 arriving = vec3(house);

    // Only the spots that can reach this 8 x 8 part of a tile (cull.comp), in index order.
    ivec2 tile = ivec2(gl_FragCoord.xy) / 8;
    int summary_words = (u_words + 31) / 32;
    int record = (tile.y * u_tiles_x + tile.x) * (summary_words + u_words);
    // The loops test at their ends, as haze.frag's: a loop that tests first runs one more turn,
    // masked, to find that no lane goes on, a whole light's shading at the innermost level.
    int sw = 0;
    do {
        uint words = masks[record + sw];  // bit b: word 32 sw + b holds candidates
        if (words == 0u) continue;
        do {
            int w = sw * 32 + findLSB(words);
            words &= words - 1u;
            uint bits = masks[record + summary_words + w];  // not empty: the summary says so
            do {
                int i = w * 32 + findLSB(bits);
                bits &= bits - 1u;
                // The tile's candidates are coarse: first a cheap test of this point against the
                // cone, reading only what it needs. The branch diverges, which is safe:
                // project() takes no implicit derivatives.
                vec3 to_point = v_world - spots[i].position_intensity.xyz;
                float along = dot(to_point, spots[i].direction_inv_scale.xyz);
                if (along <= 0.0 || along < spots[i].cone_cull.x * length(to_point)) continue;
                Spot s = spots[i];
                vec3 l;
                vec3 e = illuminance(s, v_world, n, l);
                Projection p = project(s, v_world, world_dx, world_dy);
                if (p.inside) {
                    vec3 through = e * p.gobo * surface_visibility(s, v_world, n, l);
                    radiance += through * brdf(n, l, v);
                    arriving += through;
                }
            } while (bits != 0u);
        } while (words != 0u);
    } while (++sw < summary_words);
    // Luminance in cd/m^2; illuminance in lux (Rec. 709 luminance weights, as core's luminance()).
    o_color = vec4(radiance, dot(arriving, vec3(0.2126, 0.7152, 0.0722)));
}
