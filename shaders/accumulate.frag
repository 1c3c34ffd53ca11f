#version 450 core
// A texture times a weight, into a target of the same size: the mean of an anti-aliased frame's
// samples put back from their sum into the scene target (FrameSettings::samples).

layout(binding = 0) uniform sampler2D u_source;
layout(location = 0) uniform float u_weight;

layout(location = 0) out vec4 o_color;

void main() { o_color = texelFetch(u_source, ivec2(gl_FragCoord.xy), 0) * u_weight; }
