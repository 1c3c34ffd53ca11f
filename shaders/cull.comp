#version 450 core
// Tiled light culling: for each 16 x 16 pixel tile, the spots whose cone can reach the geometry the
// tile sees (a dark spot reaches none). The tile's depths (from the depth prepass) are split at the
// middle of their range into a near and a far part, each bounded by a sphere in world space, so
// that a tile on a silhouette (a performer against the floor far behind) is not one huge sphere; a
// spot is kept unless its cone misses both spheres (cone-sphere test, B. Wronski). One invocation
// per tile, no shared memory or atomics: every loop has the same trip count in all invocations,
// which suits SIMD CPUs (llvmpipe) as well as GPUs. The result is a bit mask per tile, read in
// index order by scene.frag, so the spots are summed in the same order every frame: stills stay
// deterministic. Each tile's record starts with summary words (bit b of summary word s set: word
// 32 s + b is not empty), one per 32 words, so a pixel reads only the words that hold candidates:
// the record is ceil(words / 32) + words long. scene.frag then tests each candidate's cone per
// pixel before projecting anything. Nothing here bounds the spot count: the buffers are sized to
// the frame's spots (Renderer::render).
//
// With haze (u_air), a second mask per 8 x 8 part for the air: the spots whose cones the part's
// view rays can cross before its farthest depth, wherever the surfaces they light are. Any point
// of a frustum up to that distance t_far lies within r = t_far sin(alpha) of its central ray
// (alpha: the angle from it to the corners), so the frustum can meet a cone only where the
// central ray meets the cone widened by r, which is contained in the same cone with its apex
// moved back along the axis by r / sin(half-angle): one exact ray-cone test (cone_interval, as
// haze.frag uses per pixel) per spot for the tile's frustum, then one per part for the tile's.

#extension GL_GOOGLE_include_directive : require
#include "cone.glsl"

#define TILE 16  // pixels; must match kTile in lighting/render/src/renderer.cpp
#define SUB 8    // the surfaces' parts of a tile, pixels; must match kSurfaceTile there and scene.frag

// Two texels per spot: apex and cos(half-angle), axis and sin(half-angle). Every invocation reads
// the same spot at the same time. Filled by Renderer::render, which gives a dark spot (it lights
// nothing) a cosine above 1: kDarkCone in renderer.cpp. Read as a buffer texture (texture unit 1,
// kConeTexelsUnit), not a storage buffer: llvmpipe loads a storage buffer's element lane by lane
// with a branch per lane inside a loop, where a texel fetch loads the 8 lanes at once
// (spot_texels.glsl; the culling of 512 spots in haze took about a third less).
layout(binding = 1) uniform samplerBuffer u_cones;
vec4 cone_texel(int t) { return texelFetch(u_cones, t); }

layout(local_size_x = 8, local_size_y = 8) in;  // 8 x 8 tiles
layout(binding = 0) uniform sampler2D u_depth;
layout(std430, binding = 1) writeonly buffer TileMasks { uint masks[]; };
layout(std430, binding = 3) writeonly buffer AirMasks { uint air_masks[]; };

layout(location = 0) uniform mat4 u_inverse_view_projection;
layout(location = 1) uniform int u_spot_count;
layout(location = 2) uniform int u_words;  // ceil(spot count / 32); a record is summary_words() + u_words
layout(location = 3) uniform ivec2 u_tiles;
layout(location = 4) uniform vec3 u_eye;
layout(location = 5) uniform bool u_air;  // fill air_masks too
layout(location = 6) uniform bool u_air_every_spot;  // every lit spot in every air mask (FrameSettings::air_masks)

int summary_words() { return (u_words + 31) / 32; }

#include "unproject.glsl"

// The NDC corners of the square of `pixels` a side at `origin`, clipped to the frame.
vec2 ndc_lo(ivec2 origin, ivec2 size) { return vec2(origin) / vec2(size) * 2.0 - 1.0; }
vec2 ndc_hi(ivec2 origin, int pixels, ivec2 size) { return vec2(min(origin + pixels, size)) / vec2(size) * 2.0 - 1.0; }

// The sphere (xyz centre, w radius) around the part of the tile's frustum between two depths.
vec4 bounding_sphere(vec2 lo, vec2 hi, float near_depth, float far_depth) {
    vec3 corners[8] = vec3[8](
        unproject(vec2(lo.x, lo.y), near_depth), unproject(vec2(hi.x, lo.y), near_depth),
        unproject(vec2(lo.x, hi.y), near_depth), unproject(vec2(hi.x, hi.y), near_depth),
        unproject(vec2(lo.x, lo.y), far_depth), unproject(vec2(hi.x, lo.y), far_depth),
        unproject(vec2(lo.x, hi.y), far_depth), unproject(vec2(hi.x, hi.y), far_depth));
    vec3 centre = vec3(0.0);
    for (int c = 0; c < 8; ++c) centre += corners[c];
    centre /= 8.0;
    float radius = 0.0;
    for (int c = 0; c < 8; ++c) radius = max(radius, distance(centre, corners[c]));
    return vec4(centre, radius);
}

// Whether a cone (apex_cos: apex and cos of the half-angle; axis_sin: unit axis and sin) can
// reach the sphere. The cone is taken as unbounded: a venue is smaller than any beam's reach.
bool reaches(vec4 apex_cos, vec4 axis_sin, vec4 sphere) {
    vec3 v = sphere.xyz - apex_cos.xyz;
    float v1_len = dot(v, axis_sin.xyz);
    float closest = apex_cos.w * sqrt(max(dot(v, v) - v1_len * v1_len, 0.0)) - v1_len * axis_sin.w;
    return !(closest > sphere.w || v1_len < -sphere.w);
}

// The view rays of a rectangle of the frame ([lo, hi] in NDC) up to `air_depth` (1.0: the far
// plane), bounded for the air's cone tests: the central ray, the distance t_far the rays run at
// most, and r, how far from the central ray any point of them up to t_far lies.
struct AirFrustum {
    vec3 centre;
    float r;
    float t_far;
};

AirFrustum air_frustum(vec2 lo, vec2 hi, float air_depth) {
    vec3 centre = normalize(unproject(0.5 * (lo + hi), air_depth) - u_eye);
    vec2 corners[4] = vec2[4](lo, vec2(hi.x, lo.y), vec2(lo.x, hi.y), hi);
    float t_far = 0.0, cos_alpha = 1.0;
    for (int c = 0; c < 4; ++c) {
        vec3 to_corner = unproject(corners[c], air_depth) - u_eye;
        t_far = max(t_far, length(to_corner));
        cos_alpha = min(cos_alpha, dot(normalize(to_corner), centre));
    }
    float r = t_far * sqrt(max(1.0 - cos_alpha * cos_alpha, 0.0)) * 1.01 + 1e-3;
    return AirFrustum(centre, r, t_far);
}

// Whether the frustum's rays can cross the cone (apex_cos, axis_sin as in `cones`).
bool air_reaches(vec4 apex_cos, vec4 axis_sin, AirFrustum f) {
    vec3 apex = apex_cos.xyz - axis_sin.xyz * (f.r / max(axis_sin.w, 1e-4));
    vec2 in_cone = cone_interval(u_eye, f.centre, apex, axis_sin.xyz, apex_cos.w, 0.0, f.t_far);
    return in_cone.x < in_cone.y || u_air_every_spot;
}

// The air masks of a tile's four 8 x 8 parts (records as the surfaces'): of the spots whose cones
// the tile's rays can cross, those the part's own rays can, each part up to its own farthest
// depth. haze.frag runs 8 lanes as 4 x 2 air pixels, which at the air's scale 2 lie in one part:
// a part's rays passing a beam the rest of the tile misses no longer cost the whole tile.
void air_masks_of(AirFrustum whole, AirFrustum parts[4], int records[4]) {
    uint summaries[4] = uint[4](0u, 0u, 0u, 0u);
    for (int w = 0; w < u_words; ++w) {
        uint bits = 0u;
        for (int b = 0; b < 32; ++b) {
            int i = w * 32 + b;
            if (i >= u_spot_count) break;
            vec4 apex_cos = cone_texel(2 * i), axis_sin = cone_texel(2 * i + 1);
            if (apex_cos.w > 1.0) continue;  // dark
            if (air_reaches(apex_cos, axis_sin, whole)) bits |= 1u << uint(b);
        }
        uint part_bits[4] = uint[4](0u, 0u, 0u, 0u);
        if (bits != 0u) do {  // tested at the end, as haze.frag's loops: no masked turn past the last
            int b = findLSB(bits);
            bits &= bits - 1u;
            vec4 apex_cos = cone_texel(2 * (w * 32 + b)), axis_sin = cone_texel(2 * (w * 32 + b) + 1);
            for (int p = 0; p < 4; ++p)
                if (air_reaches(apex_cos, axis_sin, parts[p])) part_bits[p] |= 1u << uint(b);
        } while (bits != 0u);
        for (int p = 0; p < 4; ++p) {
            air_masks[records[p] + summary_words() + w] = part_bits[p];
            if (part_bits[p] != 0u) summaries[p] |= 1u << uint(w & 31);
        }
        if ((w & 31) == 31 || w == u_words - 1) {
            for (int p = 0; p < 4; ++p) {
                air_masks[records[p] + w / 32] = summaries[p];
                summaries[p] = 0u;
            }
        }
    }
}

// A tile and its four 8 x 8 parts (SUB): each one's depths are split at the middle of their range
// into a near and a far part, each bounded by a sphere. Part p is the tile's quarter p & 1 across,
// p >> 1 up. A part that sees no geometry (or lies past the frame's edge) gets spheres no cone
// reaches.
struct Spheres {
    vec4 near_sphere;
    vec4 far_sphere;
};

Spheres spheres_of(ivec2 origin, int pixels, ivec2 size, float near_depth, float near_end, float far_start,
                   float far_depth) {
    const vec4 none = vec4(0.0, 0.0, 0.0, -1e30);
    if (near_depth > far_depth) return Spheres(none, none);  // no geometry
    vec2 lo = ndc_lo(origin, size), hi = ndc_hi(origin, pixels, size);
    return Spheres(bounding_sphere(lo, hi, near_depth, near_end), bounding_sphere(lo, hi, far_start, far_depth));
}

bool reaches_either(vec4 apex_cos, vec4 axis_sin, Spheres s) {
    return reaches(apex_cos, axis_sin, s.near_sphere) || reaches(apex_cos, axis_sin, s.far_sphere);
}

// The nearest and farthest depth (x, y) an 8 x 8 part at `origin` sees, and the farthest depth of
// all its pixels' (z; 1.0 where nothing is drawn). Past the frame's edge nothing is seen.
vec3 part_depths(ivec2 origin, ivec2 size) {
    vec3 depths = vec3(1.0, 0.0, 0.0);
    for (int y = 0; y < SUB; ++y)
        for (int x = 0; x < SUB; ++x) {
            ivec2 pixel = origin + ivec2(x, y);
            float depth = texelFetch(u_depth, min(pixel, size - 1), 0).r;
            depths.z = max(depths.z, depth);
            if (depth < 1.0 && all(lessThan(pixel, size))) {  // 1.0: nothing drawn here
                depths.x = min(depths.x, depth);
                depths.y = max(depths.y, depth);
            }
        }
    return depths;
}

// Second look at a part's depths: the deepest before `middle` and the shallowest after it (x, y),
// for the part's own middle and (zw, updated) the tile's.
void part_split(ivec2 origin, ivec2 size, vec2 range, float tile_middle, out vec2 part, inout vec2 tile) {
    float middle = 0.5 * (range.x + range.y);
    part = range;
    for (int y = 0; y < SUB; ++y)
        for (int x = 0; x < SUB; ++x) {
            ivec2 pixel = origin + ivec2(x, y);
            float depth = texelFetch(u_depth, min(pixel, size - 1), 0).r;
            if (depth < 1.0 && all(lessThan(pixel, size))) {
                if (depth <= middle) part.x = max(part.x, depth);
                else part.y = min(part.y, depth);
                if (depth <= tile_middle) tile.x = max(tile.x, depth);
                else tile.y = min(tile.y, depth);
            }
        }
}

void main() {
    ivec2 tile = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(tile, u_tiles))) return;
    ivec2 size = textureSize(u_depth, 0);
    int record_words = summary_words() + u_words;

    // First look at the depths: each part's nearest and farthest.
    ivec2 origins[4] = ivec2[4](tile * TILE, tile * TILE + ivec2(SUB, 0), tile * TILE + ivec2(0, SUB),
                                tile * TILE + ivec2(SUB));
    vec3 d0 = part_depths(origins[0], size), d1 = part_depths(origins[1], size);
    vec3 d2 = part_depths(origins[2], size), d3 = part_depths(origins[3], size);
    int records[4];
    for (int p = 0; p < 4; ++p) {
        ivec2 part = tile * 2 + ivec2(p & 1, p >> 1);
        records[p] = (part.y * 2 * u_tiles.x + part.x) * record_words;
    }
    if (u_air) {
        AirFrustum whole = air_frustum(ndc_lo(tile * TILE, size), ndc_hi(tile * TILE, TILE, size),
                                       max(max(d0.z, d1.z), max(d2.z, d3.z)));
        AirFrustum parts[4] = AirFrustum[4](
            air_frustum(ndc_lo(origins[0], size), ndc_hi(origins[0], SUB, size), d0.z),
            air_frustum(ndc_lo(origins[1], size), ndc_hi(origins[1], SUB, size), d1.z),
            air_frustum(ndc_lo(origins[2], size), ndc_hi(origins[2], SUB, size), d2.z),
            air_frustum(ndc_lo(origins[3], size), ndc_hi(origins[3], SUB, size), d3.z));
        air_masks_of(whole, parts, records);
    }
    float tile_near = min(min(d0.x, d1.x), min(d2.x, d3.x));
    float tile_far = max(max(d0.y, d1.y), max(d2.y, d3.y));
    if (tile_near > tile_far) {  // the tile sees no geometry
        for (int p = 0; p < 4; ++p)
            for (int s = 0; s < summary_words(); ++s) masks[records[p] + s] = 0u;
        return;
    }

    // Second look: each near part ends at the deepest depth before the middle, each far part
    // starts at the shallowest after it, for the tile and for each of its parts.
    float tile_middle = 0.5 * (tile_near + tile_far);
    vec2 tile_split = vec2(tile_near, tile_far);
    vec2 s0, s1, s2, s3;
    part_split(origins[0], size, d0.xy, tile_middle, s0, tile_split);
    part_split(origins[1], size, d1.xy, tile_middle, s1, tile_split);
    part_split(origins[2], size, d2.xy, tile_middle, s2, tile_split);
    part_split(origins[3], size, d3.xy, tile_middle, s3, tile_split);
    Spheres whole = spheres_of(tile * TILE, TILE, size, tile_near, tile_split.x, tile_split.y, tile_far);
    Spheres parts[4] = Spheres[4](spheres_of(origins[0], SUB, size, d0.x, s0.x, s0.y, d0.y),
                                  spheres_of(origins[1], SUB, size, d1.x, s1.x, s1.y, d1.y),
                                  spheres_of(origins[2], SUB, size, d2.x, s2.x, s2.y, d2.y),
                                  spheres_of(origins[3], SUB, size, d3.x, s3.x, s3.y, d3.y));

    uint summaries[4] = uint[4](0u, 0u, 0u, 0u);
    for (int w = 0; w < u_words; ++w) {
        uint bits = 0u;
        for (int b = 0; b < 32; ++b) {
            int i = w * 32 + b;
            if (i >= u_spot_count) break;
            vec4 apex_cos = cone_texel(2 * i), axis_sin = cone_texel(2 * i + 1);
            if (apex_cos.w > 1.0) continue;  // dark
            if (reaches_either(apex_cos, axis_sin, whole)) bits |= 1u << uint(b);
        }
        uint part_bits[4] = uint[4](0u, 0u, 0u, 0u);
        if (bits != 0u) do {  // tested at the end, as haze.frag's loops: no masked turn past the last
            int b = findLSB(bits);
            bits &= bits - 1u;
            vec4 apex_cos = cone_texel(2 * (w * 32 + b)), axis_sin = cone_texel(2 * (w * 32 + b) + 1);
            for (int p = 0; p < 4; ++p)
                if (reaches_either(apex_cos, axis_sin, parts[p])) part_bits[p] |= 1u << uint(b);
        } while (bits != 0u);
        for (int p = 0; p < 4; ++p) {
            masks[records[p] + summary_words() + w] = part_bits[p];
            if (part_bits[p] != 0u) summaries[p] |= 1u << uint(w & 31);
        }
        if ((w & 31) == 31 || w == u_words - 1) {
            for (int p = 0; p < 4; ++p) {
                masks[records[p] + w / 32] = summaries[p];
                summaries[p] = 0u;
            }
        }
    }
}
