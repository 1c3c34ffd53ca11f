#version 450 core
// The glare's pyramid one level up (render/src/glare.cpp): the level below through a 3 x 3 tent of
// bilinear taps, blended onto this level's own box, so that each level ends up holding itself and
// every coarser one.

layout(binding = 0) uniform sampler2D u_source;
layout(location = 0) uniform vec2 u_target_texel;  // 1 / this level's size

layout(location = 0) out vec4 o_color;

void main() {
    vec2 uv = gl_FragCoord.xy * u_target_texel;
    vec2 texel = 1.0 / vec2(textureSize(u_source, 0));
    vec3 sum = vec3(0.0);
    for (int y = -1; y <= 1; ++y)
        for (int x = -1; x <= 1; ++x) {
            float weight = (2.0 - abs(float(x))) * (2.0 - abs(float(y)));  // 1 2 1, 2 4 2, 1 2 1
            sum += weight * texture(u_source, uv + vec2(x, y) * texel).rgb;
        }
    o_color = vec4(sum / 16.0, 1.0);
}
