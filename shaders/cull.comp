#version 450 core
// Tiled light culling: for each 16 x 16 pixel tile, the spots whose cone can reach the geometry
// the tile sees. The tile's depth range (from the depth prepass) bounds that geometry by a
// sphere in world space; a spot is kept unless its cone misses the sphere (cone-sphere test,
// B. Wronski). The result is a bit mask per tile, read in order by scene.frag, so the sum of
// the spots is taken in the same order every frame: stills stay deterministic.

#define TILE 16
#define MAX_WORDS 32  // 1024 spots; must match kMaxSpots in lighting/render/src/renderer.cpp

struct Spot {                      // std430; must match SpotGpu in lighting/render/spot_buffer.hpp
    mat4 view_projection;
    vec4 position_intensity;
    vec4 direction_cone_scale;
    vec4 color_cone_offset;
    vec4 cone_cull;                // x cos(half-angle), y sin(half-angle), z range (m)
    ivec4 gobo;
};

layout(local_size_x = TILE, local_size_y = TILE) in;
layout(binding = 0) uniform sampler2D u_depth;
layout(std430, binding = 0) readonly buffer Spots { Spot spots[]; };
layout(std430, binding = 1) writeonly buffer TileMasks { uint masks[]; };

layout(location = 0) uniform mat4 u_inverse_view_projection;
layout(location = 1) uniform int u_spot_count;
layout(location = 2) uniform int u_words;  // ceil(spot count / 32)

shared uint s_min_depth;
shared uint s_max_depth;
shared uint s_mask[MAX_WORDS];

vec3 unproject(vec2 ndc_xy, float depth) {
    vec4 p = u_inverse_view_projection * vec4(ndc_xy, depth * 2.0 - 1.0, 1.0);
    return p.xyz / p.w;
}

void main() {
    uint local = gl_LocalInvocationIndex;
    if (local == 0u) {
        s_min_depth = 0xffffffffu;
        s_max_depth = 0u;
    }
    if (local < uint(MAX_WORDS)) s_mask[local] = 0u;
    barrier();

    ivec2 size = textureSize(u_depth, 0);
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (all(lessThan(pixel, size))) {
        float depth = texelFetch(u_depth, pixel, 0).r;
        if (depth < 1.0) {  // 1.0: nothing drawn here
            // Depths are >= 0, so their bit patterns order like the values.
            atomicMin(s_min_depth, floatBitsToUint(depth));
            atomicMax(s_max_depth, floatBitsToUint(depth));
        }
    }
    barrier();

    if (s_min_depth <= s_max_depth) {  // the tile sees some geometry
        float near_depth = uintBitsToFloat(s_min_depth), far_depth = uintBitsToFloat(s_max_depth);
        vec2 lo = vec2(gl_WorkGroupID.xy * uint(TILE)) / vec2(size) * 2.0 - 1.0;
        vec2 hi = vec2(min((gl_WorkGroupID.xy + 1u) * uint(TILE), uvec2(size))) / vec2(size) * 2.0 - 1.0;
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

        for (int i = int(local); i < u_spot_count; i += TILE * TILE) {
            Spot s = spots[i];
            vec3 v = centre - s.position_intensity.xyz;
            float v_len_sq = dot(v, v);
            float v1_len = dot(v, s.direction_cone_scale.xyz);
            float closest = s.cone_cull.x * sqrt(max(v_len_sq - v1_len * v1_len, 0.0)) - v1_len * s.cone_cull.y;
            bool culled = closest > radius || v1_len > radius + s.cone_cull.z || v1_len < -radius;
            if (!culled) atomicOr(s_mask[i / 32], 1u << uint(i % 32));
        }
    }
    barrier();

    uint tile = gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x;
    if (local < uint(u_words)) masks[tile * uint(u_words) + local] = s_mask[local];
}
