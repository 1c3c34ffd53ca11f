#version 450 core
// The glare's pyramid one level down (render/src/glare.cpp): a 4 x 4 texel box of the level above
// as four bilinear taps. From the scene itself (u_exposure > 0), only what the exposed picture
// holds beyond the display's white, in its own colour: light that does not over-expose makes no
// glare, so a picture without it is unchanged.

layout(binding = 0) uniform sampler2D u_source;
layout(location = 0) uniform float u_exposure;  // display value per cd/m^2; 0: the source is a level

layout(location = 0) out vec4 o_color;

vec3 excess(vec3 c) {
    if (u_exposure <= 0.0) return c;
    c = max(c * u_exposure, vec3(0.0));
    float peak = max(c.r, max(c.g, c.b));
    return peak > 1.0 ? c * ((peak - 1.0) / peak) : vec3(0.0);
}

void main() {
    vec2 texel = 1.0 / vec2(textureSize(u_source, 0));
    vec2 centre = 2.0 * gl_FragCoord.xy * texel;  // the corner the 2 x 2 texels under this one share
    vec3 sum = vec3(0.0);
    for (int k = 0; k < 4; ++k) {
        vec2 offset = vec2(float(k & 1), float(k >> 1)) * 2.0 - 1.0;
        sum += excess(texture(u_source, centre + offset * texel).rgb);
    }
    o_color = vec4(0.25 * sum, 1.0);
}
