#version 450 core
// A texture times a weight, into a target of the same size: the samples of one frame summed in
// linear light (blended, one added a draw), and their mean put back (FrameSettings::samples). With
// u_clear_edges, the first sample's surfaces for a later sample to start from: cleared (as the
// scene target is before a frame) where edge_mask.frag marked the pixel, which the later sample
// shades again, so that what it does not draw there is empty as it is at the first sample.

layout(binding = 0) uniform sampler2D u_source;
layout(binding = 4) uniform sampler2D u_edges;
layout(location = 0) uniform float u_weight;
layout(location = 1) uniform bool u_clear_edges;

layout(location = 0) out vec4 o_color;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    bool cleared = u_clear_edges && texelFetch(u_edges, pixel, 0).r != 0.0;
    o_color = cleared ? vec4(0.0) : texelFetch(u_source, pixel, 0) * u_weight;
}
