#version 450 core
// The edges edge_mask.frag marked, kept, the rest discarded; no colour. Draws them into the stencil
// of the samples' sum (the draw's stencil operation writes its reference where this keeps the
// fragment), which the passes adding the later samples' surfaces test: they read the scene
// target's depths, whose stencil holds the same edges for the scene pass, and a texture may not be
// sampled while it is attached to the target drawn into.
layout(binding = 4) uniform sampler2D u_edges;

void main() {
    if (texelFetch(u_edges, ivec2(gl_FragCoord.xy), 0).r == 0.0) discard;
}
