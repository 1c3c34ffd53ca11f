#version 450 core
#extension GL_GOOGLE_include_directive : require
// The air over the surfaces: each full pixel's surface radiance is attenuated by the haze
// between it and the eye, and the air pass's scattered light is added, brought up from the air's
// reduced resolution by a depth-aware upsample: of the four air pixels around, those whose rays
// ran about as far as this pixel's are weighted bilinearly, so a silhouette in front of a beam
// keeps its own air and the beam's edge stays sharp; where none ran about as far (a thin
// object), the one that ran nearest to this pixel's distance is taken.
// In a frame of one sample it is blended over the scene target (dst * a + src rgb; the alpha
// channel, the surface's illuminance, left as it is). With SAMPLE_SUM, in a frame of several, it
// reads a sample's surfaces and adds them, seen through the air, times a weight to the samples'
// sum, or the first sample's kept surfaces to their mean (FrameSettings::samples, renderer.cpp's
// add_seen; in clear air, with no extinction and no air, a weighted copy): one pass a sample where
// a composite, a copy and an addition were.

layout(binding = 0) uniform sampler2D u_air;    // rgb cd/m^2, a the distance its ray ran (m)
layout(binding = 2) uniform sampler2D u_depth;  // the scene's, full resolution

layout(location = 0) uniform mat4 u_inverse_view_projection;
layout(location = 1) uniform vec3 u_eye;
layout(location = 2) uniform int u_scale;
layout(location = 6) uniform float u_extinction;  // 1/m
// The weight of the air added: 1 in a frame of one sample; in a frame of several, the samples over
// those that draw the air (air_sampling_of, renderer.cpp) in those, so that the samples' mean holds
// the air's mean, and 0 in the others, which attenuate their surfaces only.
layout(location = 16) uniform float u_air_weight;

#ifdef SAMPLE_SUM
layout(binding = 1) uniform sampler2D u_surfaces;  // the sample's scene target, or the kept surfaces
layout(binding = 4) uniform sampler2D u_edges;     // edge_mask.frag's
layout(location = 17) uniform float u_weight;      // the sample's share of the frame
// A later sample that draws the air: its surfaces at edge_mask.frag's edges, and between them its
// air alone, as there the first sample's surfaces, kept, stand for the later samples' and are added
// once for all of them (the passes without air are held to their pixels by the stencil).
layout(location = 18) uniform bool u_edges_only;
layout(location = 19) uniform bool u_air_alone;  // the haze view: the air without the surfaces
#endif

layout(location = 0) out vec4 o_color;

#include "unproject.glsl"

// The air at this pixel, whose surface is `t` metres from the eye.
vec3 upsampled_air(ivec2 pixel, float t) {
    // The four air pixels whose centres surround this pixel's, and the bilinear weights.
    ivec2 air_size = textureSize(u_air, 0);
    vec2 at = (vec2(pixel) + 0.5) / float(u_scale) - 0.5;
    ivec2 base = ivec2(floor(at));
    vec2 f = at - vec2(base);
    vec3 sum = vec3(0.0);
    float total = 0.0;  // weights far below the bilinear ones: no air pixel saw this surface
    vec3 closest = vec3(0.0);
    float closest_gap = 1e30;
    for (int k = 0; k < 4; ++k) {
        ivec2 o = ivec2(k & 1, k >> 1);
        vec4 air = texelFetch(u_air, clamp(base + o, ivec2(0), air_size - 1), 0);
        float gap = abs(air.a - t);
        float bilinear = (o.x == 1 ? f.x : 1.0 - f.x) * (o.y == 1 ? f.y : 1.0 - f.y);
        // Rays that ran 2 % further or shorter than this pixel's count half; 10 %, a twentieth:
        // smooth on a floor seen at a grazing angle, and a silhouette's two sides stay apart.
        float relative = gap / (0.02 * t + 0.01);
        float w = bilinear / (1.0 + relative * relative);
        sum += air.rgb * w;
        total += w;
        if (gap < closest_gap) { closest_gap = gap; closest = air.rgb; }
    }
    return total > 0.05 ? sum / total : closest;
}

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);  // the scene target: its own origin
    float t = 0.0;
    if (u_extinction > 0.0 || u_air_weight > 0.0) {
        ivec2 size = textureSize(u_depth, 0);
        float depth = texelFetch(u_depth, pixel, 0).r;
        vec2 ndc = (vec2(pixel) + 0.5) / vec2(size) * 2.0 - 1.0;
        t = distance(unproject(ndc, depth), u_eye);
    }
    vec3 air = u_air_weight == 0.0 ? vec3(0.0) : upsampled_air(pixel, t) * u_air_weight;
    float transmittance = exp(-u_extinction * t);
#ifdef SAMPLE_SUM
    vec4 surfaces = texelFetch(u_surfaces, pixel, 0);
    if (u_edges_only && texelFetch(u_edges, pixel, 0).r == 0.0) surfaces = vec4(0.0);
    vec3 seen = u_air_alone ? air : surfaces.rgb * transmittance + air;
    o_color = vec4(seen, surfaces.a) * u_weight;
#else
    o_color = vec4(air, transmittance);
#endif
}
