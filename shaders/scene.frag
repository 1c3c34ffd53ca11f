#version 450 core
// Scene pass: every spot is a projector camera (shared/gobo-projection.md). Per fragment and
// spot: light-space position, divide by w, map to [0,1] = gobo UV, sample the gobo always, then
// keep the sample only inside the projector's frustum and where the spot's shadow map sees the
// point, and weight it by the spot's light. Only spots that the tile culling kept are visited.
// The view modes show the projection steps one by one for a single spot.
//
// Built twice: with FULL_OPTICS defined (second gobo wheel, prism) for frames that use them, and
// without, because a CPU rasteriser pays for texture reads in branches even when not taken.

struct Spot {                      // std430; must match SpotGpu in lighting/render/spot_buffer.hpp
    mat4 view_projection;          // the projector camera
    vec4 position_intensity;       // xyz lens position (m), w on-axis luminous intensity (cd)
    vec4 direction_cone_scale;     // xyz beam axis (unit), w cone scale
    vec4 color_cone_offset;        // rgb linear filter colour, w cone offset
    vec4 cone_cull;                // x cos(half-angle), y sin(half-angle), z far plane (m), w near
                                   // plane (m)
    vec4 gobo_rotation;            // cos, sin of the first gobo's turn, then of the second's
    vec4 optics;                   // x prism turn (rad), y prism offset, z iris radius (gobo
                                   // heights), w blur (mip levels)
    vec4 frame;                    // x projector uv -> gobo uv scale (a prism widens the
                                   // frustum), y the gobo's aspect (width / height)
    ivec4 gobo;                    // x layer in u_gobos, y second gobo's layer or -1,
                                   // z prism facets (1 = none), w 1 for a linear prism
};

layout(std430, binding = 0) readonly buffer Spots { Spot spots[]; };
layout(std430, binding = 1) readonly buffer TileMasks { uint masks[]; };  // from cull.comp
layout(binding = 0) uniform sampler2DArray u_gobos;  // clamp to a black border
layout(binding = 1) uniform sampler2DArrayShadow u_shadows;  // layer i: spot i's depth

layout(location = 5) uniform vec3 u_albedo;
layout(location = 6) uniform float u_roughness;
layout(location = 7) uniform vec3 u_eye;
layout(location = 8) uniform int u_spot_count;
layout(location = 9) uniform int u_view;        // 0 lit, 1 uv, 2 gobo, 3 clip
layout(location = 10) uniform int u_debug_spot;  // the spot the uv/gobo/clip views show
layout(location = 11) uniform float u_house_lux;
layout(location = 12) uniform int u_tiles_x;    // tiles per row (16 x 16 pixels each)
layout(location = 13) uniform int u_words;      // mask words per tile
layout(location = 14) uniform bool u_shadows_on;

in vec3 v_world;
in vec3 v_normal;

layout(location = 0) out vec4 o_color;

const float PI = 3.14159265358979;

struct Projection {
    vec2 uv;      // gobo texture coordinates
    float depth;  // near / distance along the beam's axis, as the shadow maps hold it
    vec3 gobo;    // the gobo's sample at uv (border outside)
    bool inside;  // within the projector frustum in x, y and z
};

vec2 rotate(vec2 v, vec2 cos_sin) {
    return vec2(cos_sin.x * v.x - cos_sin.y * v.y, cos_sin.y * v.x + cos_sin.x * v.y);
}

// Gobo texture coordinates of a point `g` gobo heights from the image's centre, turned by
// `turn` (cos, sin): rigid also for an image that is not square (frame.y is its aspect).
vec2 turned_uv(Spot s, vec2 g, vec2 turn) {
    vec2 t = rotate(g, turn);
    return vec2(t.x / s.frame.y, t.y);
}

// One copy of the gobo (turned), a second wheel's gobo stacked on it, and the iris, at `g`
// gobo heights from the copy's centre; dx, dy are g's steps to the neighbouring pixels.
vec3 gobo_copy(Spot s, vec2 g, vec2 dx, vec2 dy) {
    // Turning the image counter-clockwise means sampling it turned clockwise.
    vec2 turn = s.gobo_rotation.xy * vec2(1.0, -1.0);
    vec3 t = textureGrad(u_gobos, vec3(turned_uv(s, g, turn) + 0.5, float(s.gobo.x)),
                         turned_uv(s, dx, turn), turned_uv(s, dy, turn)).rgb;
#ifdef FULL_OPTICS
    if (s.gobo.y >= 0) {
        turn = s.gobo_rotation.zw * vec2(1.0, -1.0);
        t *= textureGrad(u_gobos, vec3(turned_uv(s, g, turn) + 0.5, float(s.gobo.y)),
                         turned_uv(s, dx, turn), turned_uv(s, dy, turn)).rgb;
    }
#endif
    if (s.optics.z < 0.5) t *= 1.0 - smoothstep(s.optics.z - 0.005, s.optics.z + 0.005, length(g));
    return t;
}

// What the spot's optics let through at projector coordinates uv: gobo_copy, or a prism's
// copies of it, each with its share of the light, blurred by focus and frost.
vec3 through_optics(Spot s, vec2 uv, vec2 uv_dx, vec2 uv_dy) {
    float spread = s.frame.x;
    vec2 to_height = vec2(s.frame.y, 1.0) * spread;  // uv -> gobo heights
    vec2 centred = (uv - 0.5) * to_height;          // from the beam's axis
    float blur = exp2(s.optics.w);
    vec2 dx = uv_dx * to_height * blur, dy = uv_dy * to_height * blur;
#ifndef FULL_OPTICS
    return gobo_copy(s, centred, dx, dy);
#else
    int facets = s.gobo.z;
    if (facets == 1) return gobo_copy(s, centred, dx, dy);
    vec3 sum = vec3(0.0);
    for (int k = 0; k < facets; ++k) {
        float a = s.optics.x;
        vec2 offset;
        if (s.gobo.w == 1) {  // in a row through the axis, turned with the prism
            offset = (float(k) / float(facets - 1) * 2.0 - 1.0) * s.optics.y * vec2(cos(a), sin(a));
        } else {              // around a circle
            a += 6.2831853 * float(k) / float(facets);
            offset = s.optics.y * vec2(cos(a), sin(a));
        }
        sum += gobo_copy(s, centred - offset, dx, dy);
    }
    return sum / float(facets);
#endif
}

vec2 gobo_uv(Spot s, vec3 world, out vec4 clip) {
    clip = s.view_projection * vec4(world, 1.0);
    return clip.xy / clip.w * 0.5 + 0.5;
}

// `world_dx` and `world_dy` are the world-space steps to the neighbouring pixels: projecting
// them gives the sample's footprint in the gobo, so the mip level comes from textureGrad and
// no implicit derivative is taken here, wherever this is called from.
Projection project(Spot s, vec3 world, vec3 world_dx, vec3 world_dy) {
    vec4 clip, clip_dx, clip_dy;
    Projection p;
    p.uv = gobo_uv(s, world, clip);
    vec2 uv_dx = gobo_uv(s, world + world_dx, clip_dx) - p.uv;
    vec2 uv_dy = gobo_uv(s, world + world_dy, clip_dy) - p.uv;
    // Sampled unconditionally, then kept only inside the frustum.
    p.gobo = through_optics(s, p.uv, uv_dx, uv_dy);
    p.inside = all(lessThanEqual(abs(clip.xyz / clip.w), vec3(1.0)));
    p.depth = s.cone_cull.w / clip.w;
    return p;
}

// 1 where spot `i` sees this point, 0 where the venue shadows it; hardware 2 x 2 comparison
// filtering softens the edge. The bias against acne is the shadow pass's, slope-scaled in the
// map's own depth (shadow_maps.cpp). No implicit derivatives: the shadow map has one level.
float visibility(int i, Projection p) {
    if (!u_shadows_on) return 1.0;
    return textureGrad(u_shadows, vec4(p.uv, float(i), p.depth), vec2(0.0), vec2(0.0));
}

// Illuminance (lux) the spot throws on a surface with normal n at `world`, before the gobo.
vec3 illuminance(Spot s, vec3 world, vec3 n, out vec3 l) {
    vec3 to_light = s.position_intensity.xyz - world;
    float d2 = max(dot(to_light, to_light), 1e-4);
    l = to_light * inversesqrt(d2);
    float cone = clamp(dot(-l, s.direction_cone_scale.xyz) * s.direction_cone_scale.w +
                       s.color_cone_offset.w, 0.0, 1.0);
    cone *= cone;
    return s.color_cone_offset.rgb * (s.position_intensity.w * cone * max(dot(n, l), 0.0) / d2);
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
    vec3 world_dx = dFdx(v_world), world_dy = dFdy(v_world);  // in uniform control flow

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

    // Only the spots that can reach this tile (cull.comp), in index order.
    ivec2 tile = ivec2(gl_FragCoord.xy) / 16;
    int record = (tile.y * u_tiles_x + tile.x) * (1 + u_words);
    uint words = masks[record];  // bit w: word w holds candidates
    while (words != 0u) {
        int w = findLSB(words);
        words &= words - 1u;
        uint bits = masks[record + 1 + w];
        while (bits != 0u) {
            int i = w * 32 + findLSB(bits);
            bits &= bits - 1u;
            // The tile's candidates are coarse: first a cheap test of this point against the
            // cone, reading only what it needs. The branch diverges, which is safe:
            // project() takes no implicit derivatives.
            vec3 to_point = v_world - spots[i].position_intensity.xyz;
            float along = dot(to_point, spots[i].direction_cone_scale.xyz);
            if (along <= 0.0 || along < spots[i].cone_cull.x * length(to_point)) continue;
            Spot s = spots[i];
            vec3 l;
            vec3 e = illuminance(s, v_world, n, l);
            Projection p = project(s, v_world, world_dx, world_dy);
            if (p.inside) {
                vec3 through = e * p.gobo * visibility(i, p);
                radiance += through * brdf(n, l, v);
                arriving += through;
            }
        }
    }
    // Luminance in cd/m^2; illuminance in lux (Rec. 709 luminance weights, as core's luminance()).
    o_color = vec4(radiance, dot(arriving, vec3(0.2126, 0.7152, 0.0722)));
}
