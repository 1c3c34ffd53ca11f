#version 450 core
// The pixels that the later samples of an anti-aliased frame shade again (FrameSettings::samples):
// those whose first sample differs from a neighbour's (of the eight round it) by more than the
// eye tells apart, in any channel, so that sub-pixel moves can change them: the edges of surfaces,
// gobos, shadows and beams. Elsewhere the picture is smooth over the pixel, the first sample is the
// pixel's mean as well as the samples' would be, and the scene pass need not run again there.
// Output: 1, and the stencil's reference, where the pixel is shaded again; elsewhere nothing (the
// target is cleared to 0: the first sample's surfaces are kept there).

layout(binding = 0) uniform sampler2D u_surfaces;  // the first sample's scene target, before the air
layout(location = 0) uniform float u_exposure;     // display value per cd/m^2, as the output pass's

layout(location = 0) out float o_edge;

// Differences a display shows: a fraction of the brighter value plus a floor in display units.
const float kRelative = 0.005;
const float kFloor = 1e-4;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    ivec2 last = textureSize(u_surfaces, 0) - 1;
    vec3 c = texelFetch(u_surfaces, pixel, 0).rgb * u_exposure;
    bool edge = false;
    for (int y = -1; y <= 1; ++y)
        for (int x = -1; x <= 1; ++x) {
            vec3 n = texelFetch(u_surfaces, clamp(pixel + ivec2(x, y), ivec2(0), last), 0).rgb * u_exposure;
            edge = edge || any(greaterThan(abs(n - c), kRelative * max(n, c) + kFloor));
        }
    if (!edge) discard;
    o_edge = 1.0;
}
