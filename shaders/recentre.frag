#version 450 core
// The first sample's surfaces as the later samples of an anti-aliased frame keep them between the
// edges (FrameSettings::samples, edge_mask.frag): moved back to the pixel's centre. The first
// sample sees the picture `offset` from the centre, so along a gradient it is off the pixel's mean
// by the slope times the offset (a fifth of a pixel at 8 samples); between the edges the picture
// is straight across the pixel, and the slope's central difference brings it back. The kept value
// is put past the centre by a share of that, so that the first sample itself and the N - 1 kept
// ones average to the centre: u_shift is the offset times N / (N - 1).

layout(binding = 0) uniform sampler2D u_source;  // the first sample's scene target, before the air
layout(location = 0) uniform vec2 u_shift;

layout(location = 0) out vec4 o_color;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    ivec2 last = textureSize(u_source, 0) - 1;
    vec4 c = texelFetch(u_source, pixel, 0);
    // Central differences, one-sided at the picture's sides.
    ivec2 left = ivec2(max(pixel.x - 1, 0), pixel.y), right = ivec2(min(pixel.x + 1, last.x), pixel.y);
    ivec2 below = ivec2(pixel.x, max(pixel.y - 1, 0)), above = ivec2(pixel.x, min(pixel.y + 1, last.y));
    vec4 dx = (texelFetch(u_source, right, 0) - texelFetch(u_source, left, 0)) / float(max(right.x - left.x, 1));
    vec4 dy = (texelFetch(u_source, above, 0) - texelFetch(u_source, below, 0)) / float(max(above.y - below.y, 1));
    o_color = max(c + u_shift.x * dx + u_shift.y * dy, vec4(0.0));
}
