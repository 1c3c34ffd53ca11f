#version 450 core
// Output pass: the HDR scene to display values. The lit view is exposed, tone-mapped (ACES
// fit by K. Narkowicz) and sRGB-encoded; the uv view is data and passes unchanged; the gobo and
// clip views are colours and are only sRGB-encoded.

layout(binding = 0) uniform sampler2D u_hdr;
layout(location = 0) uniform int u_mode;       // 0 tonemap, 1 data, 2 colour
layout(location = 1) uniform float u_exposure;  // display value per cd/m^2
layout(location = 2) uniform ivec2 u_origin;    // the viewport's corner in the target framebuffer

layout(location = 0) out vec4 o_color;

vec3 aces(vec3 x) {
    return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
}

vec3 srgb_encode(vec3 c) {
    c = clamp(c, 0.0, 1.0);
    return mix(12.92 * c, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, c));
}

void main() {
    vec3 c = texelFetch(u_hdr, ivec2(gl_FragCoord.xy) - u_origin, 0).rgb;
    if (u_mode == 0) c = srgb_encode(aces(c * u_exposure));
    else if (u_mode == 2) c = srgb_encode(c);
    o_color = vec4(clamp(c, 0.0, 1.0), 1.0);
}
