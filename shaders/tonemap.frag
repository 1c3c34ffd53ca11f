#version 450 core
// Output pass: the HDR scene to display values. The lit view is exposed, tone-mapped and
// sRGB-encoded; the uv view is data and passes unchanged; the gobo and clip views are colours and
// are only sRGB-encoded.
//
// The standard look keeps a light's hue: the tone curve (the ACES fit by K. Narkowicz) maps the
// peak channel and scales the colour with it, so its chromaticity stays; a colour exposed past the
// display's white then whitens at the same CIELAB hue (a saturated light that over-exposes turns
// pale, as in a photograph, not into a neighbouring hue), giving up chroma where the display cannot
// show it at that lightness. Greys are exactly the per-channel fit's. The aces look is that fit per channel, which turns amber yellow and deep
// blue cyan as they brighten; kept for comparison (--look aces).

layout(binding = 0) uniform sampler2D u_hdr;
layout(location = 0) uniform int u_mode;        // 0 tonemap, 1 data, 2 colour
layout(location = 1) uniform float u_exposure;  // display value per cd/m^2
layout(location = 2) uniform ivec2 u_origin;    // the viewport's corner in the target framebuffer
layout(location = 3) uniform int u_look;        // 0 standard, 1 aces (render's DisplayLook)
layout(binding = 1) uniform sampler2D u_glare;  // what over-exposes, blurred (render/glare.hpp), half size
layout(location = 4) uniform float u_glare_gain;  // 0: none

layout(location = 0) out vec4 o_color;

vec3 aces(vec3 x) {
    return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
}

// Linear Rec. 709 (D65) and CIE XYZ; GLSL matrices are given column by column.
const mat3 kRgbToXyz = mat3(0.4124564, 0.2126729, 0.0193339, 0.3575761, 0.7151522, 0.1191920, 0.1804375,
                            0.0721750, 0.9503041);
const mat3 kXyzToRgb = mat3(3.2404542, -0.9692660, 0.0556434, -1.5371385, 1.8760108, -0.2040259, -0.4985314,
                            0.0415560, 1.0572252);
const vec3 kWhite = vec3(0.95047, 1.0, 1.08883);
const float kEpsilon = 216.0 / 24389.0, kKappa = 24389.0 / 27.0;

vec3 lab_f(vec3 t) {
    return mix((kKappa * t + 16.0) / 116.0, pow(max(t, vec3(0.0)), vec3(1.0 / 3.0)), step(kEpsilon, t));
}
vec3 lab_f_inverse(vec3 f) {
    vec3 cube = f * f * f;
    return mix((116.0 * f - 16.0) / kKappa, cube, step(kEpsilon, cube));
}
vec3 lab_from_rgb(vec3 rgb) {
    vec3 f = lab_f(kRgbToXyz * rgb / kWhite);
    return vec3(116.0 * f.y - 16.0, 500.0 * (f.x - f.y), 200.0 * (f.y - f.z));
}
vec3 rgb_from_lab(vec3 lab) {
    float fy = (lab.x + 16.0) / 116.0;
    return kXyzToRgb * (lab_f_inverse(vec3(fy + lab.y / 500.0, fy, fy - lab.z / 200.0)) * kWhite);
}
bool displayable(vec3 rgb) {
    return all(greaterThanEqual(rgb, vec3(-1e-4))) && all(lessThanEqual(rgb, vec3(1.0 + 1e-4)));
}

// How fast an over-exposed colour gives up chroma: at a peak channel p times the display's white it
// keeps 1 / (1 + kWhitening (p - 1)) of it (half at p = 11).
const float kWhitening = 0.1;

vec3 standard_look(vec3 x) {
    x = max(x, vec3(0.0));
    float peak = max(x.r, max(x.g, x.b));
    if (peak <= 0.0) return vec3(0.0);
    // The tone curve on the peak channel: the colour scaled, its chromaticity (and hue) unchanged.
    float shown_peak = aces(vec3(peak)).x;
    vec3 scaled = x * (shown_peak / peak);
    if (peak <= 1.0) return scaled;  // not over-exposed: nothing to whiten
    vec3 lab = lab_from_rgb(scaled);
    // Over-exposed: towards the white of the same peak, at the same CIELAB hue.
    float keep = 1.0 / (1.0 + kWhitening * (peak - 1.0));
    float white_l = 116.0 * lab_f(vec3(shown_peak)).x - 16.0;
    float l = mix(white_l, lab.x, keep);
    vec2 ab = lab.yz * keep;
    vec3 shown = rgb_from_lab(vec3(l, ab));
    if (displayable(shown)) return clamp(shown, 0.0, 1.0);
    // Too colourful for the display at this lightness: the most chroma that fits, by bisection
    // (grey, at no chroma, always fits).
    float inside = 0.0, outside = 1.0;
    for (int i = 0; i < 12; ++i) {
        float k = 0.5 * (inside + outside);
        if (displayable(rgb_from_lab(vec3(l, ab * k)))) inside = k;
        else outside = k;
    }
    return clamp(rgb_from_lab(vec3(l, ab * inside)), 0.0, 1.0);
}

vec3 srgb_encode(vec3 c) {
    c = clamp(c, 0.0, 1.0);
    return mix(12.92 * c, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, c));
}

void main() {
    ivec2 texel = ivec2(gl_FragCoord.xy) - u_origin;
    vec3 c = texelFetch(u_hdr, texel, 0).rgb;
    if (u_mode == 0) {
        c *= u_exposure;
        if (u_glare_gain > 0.0)
            c += u_glare_gain * texture(u_glare, (vec2(texel) + 0.5) / vec2(textureSize(u_hdr, 0))).rgb;
        c = srgb_encode(u_look == 1 ? aces(c) : standard_look(c));
    }
    else if (u_mode == 2) c = srgb_encode(c);
    o_color = vec4(clamp(c, 0.0, 1.0), 1.0);
}
