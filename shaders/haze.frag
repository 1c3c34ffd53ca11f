#version 450 core
// Air pass: the light the haze scatters towards the camera, single scattering from every spot
// along each view ray, through the same projector cameras as the surfaces (spot_light.glsl): a
// point in the air inside a beam takes the gobo (both wheels, prism, iris, blur) and the shadow
// map exactly as a surface point does, so gobos show as shafts and occluders cast dark shafts.
//
// Per pixel and candidate spot (its 8 x 8 part's air mask from cull.comp), only the part of the ray
// inside the cone is integrated (cone_interval), up to the surface seen there. Its samples are
// equiangular as seen from the lens (Kulla and Fajardo 2012): t = tc + h tan(theta), theta even
// between the interval's ends, which cancels the inverse square exactly, so a ray grazing a lens
// is as well resolved as one far from it. Their number follows the interval's length in the
// beam's own gobo texels at the detail the pixel can show (the texels one pixel covers there),
// from kMinSamples to kMaxSamples, times u_step_share (at several samples a frame, the steps shared
// out between the samples that draw the air, or gathered into the few that do);
// each sample reads the gobo prefiltered over the pixel's footprint (textureGrad), so few samples
// still integrate the pattern. The samples are offset by a per-pixel hash of the pixel and the
// frame's noise seed and sample (sample_jitter): two stills of one frame are identical, and the
// samples of an anti-aliased frame or of a sequence differ.
//
// Drawn at a reduced resolution (u_scale full pixels a side); each pixel takes one of its full
// pixels' depths, the nearest and the farthest in a checkerboard, so that the depth-aware
// upsample (haze_composite.frag) finds both sides of a silhouette. Output: rgb the scattered
// radiance (cd/m^2), a the distance its ray ran to (m).
//
// Built twice, with and without FULL_OPTICS, as scene.frag is.

#extension GL_GOOGLE_include_directive : require
#include "spot_light.glsl"
#include "spot_texels.glsl"
#include "cone.glsl"

layout(std430, binding = 3) readonly buffer AirMasks { uint air_masks[]; };  // from cull.comp
layout(binding = 2) uniform sampler2D u_depth;  // the scene's, full resolution

layout(location = 0) uniform mat4 u_inverse_view_projection;
layout(location = 1) uniform vec3 u_eye;
layout(location = 2) uniform int u_scale;          // full pixels per air pixel, a side
layout(location = 3) uniform int u_parts_x;        // cull.comp's 8 x 8 full-pixel parts per row
layout(location = 4) uniform int u_words;
layout(location = 5) uniform float u_scattering;   // 1/m
layout(location = 6) uniform float u_extinction;   // 1/m
layout(location = 7) uniform float u_anisotropy;   // Henyey-Greenstein g
layout(location = 8) uniform float u_pixel_angle;  // radians an air pixel spans (vertically)
layout(location = 9) uniform float u_gobo_texels;  // texels across a gobo layer
layout(location = 10) uniform uint u_noise;        // the sampling pattern: the frame's seed
layout(location = 11) uniform float u_stratum;     // this sample's share of the pattern, sample / samples
// The share of the step count below that a ray takes in this sample: a frame of several samples
// (FrameSettings::samples) spreads its steps over those that draw the air (air_sampling_of,
// renderer.cpp), each at its own stratum, so that together they walk the ray as finely as several
// single frames do, while each moves the air's pixels by its own part of a pixel. Above 1 where
// two of a frame's 4 or 8 samples draw the air. 1 at one sample.
layout(location = 12) uniform float u_step_share;
// Whether the rays go through the air pixels' centres (a frame of several samples) rather than
// through the full pixel whose depth each takes. haze_composite.frag puts an air pixel's value at
// its centre; the chosen pixel is its lower left one wherever the depth is even (the open air up to
// the far plane), so a single sample's air sits half a full pixel off, and the 4x frame it is
// measured against an eighth: the samples' mean missed the reference by that shift at every beam's
// edge (`previs bench --aa` from FOH, 960x540: 8 samples' error ratio 0.279 -> 0.268). A single
// sample keeps its rays, and its picture, as they were.
layout(location = 15) uniform bool u_centred;

layout(location = 0) out vec4 o_air;

const int kMinSamples = 2;
const int kMaxSamples = 8;
// Closer than this to the lens the source is no point: it is the lens's own size.
const float kLensRadius = 0.05;

float henyey_greenstein(float g, float cos_theta) {
    float d = 1.0 + g * g - 2.0 * g * cos_theta;
    return (1.0 - g * g) / (4.0 * PI * d * sqrt(d));
}

// The samples' offset along the ray, in [0, 1): a hash of the pixel and the frame's seed (PCG,
// Jarzynski and Olano 2020), white noise without a spatial period that differs from frame to frame
// (FrameSettings::noise_seed), shifted by the sample's stratum, so that the samples of one
// anti-aliased frame fall evenly between each other along the ray (a rotated lattice: N samples
// integrate as one of N times the steps).
uint pcg(uint v) {
    uint state = v * 747796405u + 2891336453u;
    uint word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
    return (word >> 22u) ^ word;
}
float sample_jitter(uvec2 pixel, uint noise) {
    return float(pcg(pixel.x + pcg(pixel.y + pcg(noise))) >> 8) * (1.0 / 16777216.0);
}

#include "unproject.glsl"

// Spot s's light scattered towards the eye along origin + t dir, t in `interval`.
vec3 in_scattered(Spot s, vec3 origin, vec3 dir, vec2 interval, float jitter) {
    vec3 lens = s.position_intensity.xyz;
    float tc = dot(lens - origin, dir);  // where the ray passes the lens closest
    float h = max(length(origin + tc * dir - lens), kLensRadius);
    float a0 = atan((interval.x - tc) / h), a1 = atan((interval.y - tc) / h);

    // The interval in gobo coordinates (a straight segment: projection keeps lines straight), and
    // the gobo's size one air pixel covers at its middle, both in texels.
    vec4 clip0, clip1;
    vec2 uv0 = gobo_uv(s, origin + interval.x * dir, clip0);
    vec2 uv1 = gobo_uv(s, origin + interval.y * dir, clip1);
    float t_mid = 0.5 * (interval.x + interval.y);
    float from_lens = max(distance(origin + t_mid * dir, lens), kLensRadius);
    float tan_half = s.cone_cull.y / s.cone_cull.x;
    float footprint = t_mid * u_pixel_angle / (2.0 * from_lens * tan_half);  // in uv
    float cells = length(uv1 - uv0) / max(footprint, 1.0 / u_gobo_texels);
    int n = max(int(ceil(float(clamp(int(ceil(cells)), kMinSamples, kMaxSamples)) * u_step_share)), 1);

    // The gobo is read prefiltered over the pixel's footprint, across the path and along it (the
    // filter is isotropic): prefiltering over a whole step along it would blur sheets of light
    // seen edge on (a gobo's bars along the ray) into their neighbours. What the samples leave
    // out along the path, the jitter averages.
    vec2 step_uv = (uv1 - uv0) / float(n);
    float along = length(step_uv);
    vec2 path = along > 0.0 ? step_uv / along : vec2(1.0, 0.0);
    vec2 along_uv = path * min(along, footprint);
    vec2 across = vec2(-path.y, path.x) * footprint;

    vec3 sum = vec3(0.0);
    int k = 0;
    do {  // n >= 1; tested at the end, as main()'s loops are, for no masked turn past the last
        float angle = mix(a0, a1, (float(k) + jitter) / float(n));
        float x = h * tan(angle);
        float t = tc + x;
        vec3 p = origin + t * dir;
        vec3 to_p = p - lens;
        float d2 = max(dot(to_p, to_p), kLensRadius * kLensRadius);
        vec3 l = to_p * inversesqrt(d2);
        Projection pr = project_uv(s, p, along_uv, across);
        if (!pr.inside) continue;
        float phase = henyey_greenstein(u_anisotropy, dot(l, -dir));
        float through_air = exp(-u_extinction * (t + sqrt(d2)));
        // The sample density is 1 / (h^2 + x^2): where the lens radius holds d2, that is not d2.
        float weight = phase * through_air * beam_profile(s, l) * (h * h + x * x) / d2;
        sum += pr.gobo * (weight * visibility(s, pr));
    } while (++k < n);
    return s.color_exponent.rgb *
           (u_scattering * s.position_intensity.w * (a1 - a0) / h / float(n)) * sum;
}

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    ivec2 size = textureSize(u_depth, 0);
    // The nearest or the farthest depth of the full pixels under this one, in a checkerboard.
    bool nearest = ((pixel.x + pixel.y) & 1) == 0;
    ivec2 chosen = min(pixel * u_scale, size - 1);
    float depth = texelFetch(u_depth, chosen, 0).r;
    int y = 0;  // u_scale >= 1; tested at the end, as the candidate loops below are
    do {
        int x = 0;
        do {
            ivec2 q = min(pixel * u_scale + ivec2(x, y), size - 1);
            float d = texelFetch(u_depth, q, 0).r;
            if (nearest ? d < depth : d > depth) { depth = d; chosen = q; }
        } while (++x < u_scale);
    } while (++y < u_scale);

    vec2 through = u_centred ? (vec2(pixel) + 0.5) * float(u_scale) : vec2(chosen) + 0.5;
    vec2 ndc = through / vec2(size) * 2.0 - 1.0;
    vec3 far_point = unproject(ndc, depth);  // depth 1: the far plane, where nothing is drawn
    vec3 dir = far_point - u_eye;
    float t_end = length(dir);
    dir /= t_end;

    float jitter = fract(sample_jitter(uvec2(pixel), u_noise) + u_stratum);

    ivec2 part = chosen / 8;  // cull.comp's 8 x 8 parts, as the surfaces' (scene.frag)
    int summary_words = (u_words + 31) / 32;  // as cull.comp lays a part's record out
    int record = (part.y * u_parts_x + part.x) * (summary_words + u_words);
    vec3 air = vec3(0.0);
    // The loops test at their ends (do ... while, after an `if` for the first turn): llvmpipe runs
    // a loop's body for all 8 lanes until no lane goes on, and a `while` that tests first runs one
    // more turn, masked, to find that none does: one more walk through the air at each level.
    int sw = 0;
    do {
        uint words = air_masks[record + sw];
        if (words != 0u) do {
            int w = sw * 32 + findLSB(words);
            words &= words - 1u;
            uint bits = air_masks[record + summary_words + w];  // not empty: the summary says so
            do {
                int i = w * 32 + findLSB(bits);
                bits &= bits - 1u;
                Spot s = spot_texels(i);
                vec2 interval = cone_interval(u_eye, dir, s.position_intensity.xyz, s.direction_inv_scale.xyz,
                                              s.cone_cull.x, 0.0, t_end);
                if (interval.x >= interval.y) continue;
                air += in_scattered(s, u_eye, dir, interval, jitter);
            } while (bits != 0u);
        } while (words != 0u);
    } while (++sw < summary_words);
    o_air = vec4(air, t_end);
}
