#version 450 core
// A texture times a weight, into a target of the same size: the samples of one frame summed in
// linear light (blended, one added a draw), and their mean put back (FrameSettings::samples).

layout(binding = 0) uniform sampler2D u_source;
layout(location = 0) uniform float u_weight;

layout(location = 0) out vec4 o_color;

void main() { o_color = texelFetch(u_source, ivec2(gl_FragCoord.xy), 0) * u_weight; }
