#version 450 core
// The pixels that the later samples of an anti-aliased frame shade again (FrameSettings::samples):
// those where the first sample's surfaces bend, in any channel, across the pixel along a row, a
// column or a diagonal (the second difference of its two neighbours on that line) by more than the
// eye tells apart: the edges of surfaces, gobos, shadows and beams, thin lines and corners. Sub-pixel moves
// average a gradient that is straight across the pixel to its value at the centre, to which
// recentre.frag moves the first sample back (the samples' mean differs from it by about a 24th of
// the bend), so a smooth falloff of light needs no more samples: a first difference marked the
// whole of every lit area (a fifth of the demo's pixels at 1080p, against a twelfth), and the scene
// pass ran again over most of it. Between the edges the first sample's surfaces are added for the
// later samples too (renderer.cpp), seen through the air from one sample's depths.
// Output: 1, and the stencil's reference, where the pixel is shaded again; elsewhere nothing (the
// target is cleared to 0: the first sample's surfaces are kept there).
layout(binding = 0) uniform sampler2D u_surfaces;  // the first sample's scene target, before the air
layout(location = 0) uniform float u_exposure;     // display value per cd/m^2, as the output pass's

layout(location = 0) out float o_edge;

// Differences a display shows: a fraction of the brighter value plus a floor in display units.
const float kRelative = 0.005;
const float kFloor = 1e-4;

vec3 display(ivec2 pixel) { return texelFetch(u_surfaces, pixel, 0).rgb * u_exposure; }

bool inside(ivec2 pixel, ivec2 last) { return all(greaterThanEqual(pixel, ivec2(0))) && all(lessThanEqual(pixel, last)); }

// Whether the line a, m, b bends at m by more than a display shows.
bool bends(vec3 a, vec3 m, vec3 b) {
    return any(greaterThan(abs(a + b - 2.0 * m), kRelative * max(max(a, b), m) + kFloor));
}

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    ivec2 last = textureSize(u_surfaces, 0) - 1;
    bool edge = false;
    const ivec2 across[4] = ivec2[4](ivec2(1, 0), ivec2(0, 1), ivec2(1, 1), ivec2(1, -1));
    for (int i = 0; i < 4; ++i) {
        // The line's three pixels: the pixel between its two neighbours, or where the line leaves
        // the picture, the pixel and the two inside it (a clamped neighbour would make any slope a
        // bend, and skipping the line missed the picture's top row crossing an edge along it).
        // Chosen, not branched to: llvmpipe runs both sides of a branch its lanes differ on.
        ivec2 d = across[i];
        bool back = inside(pixel - d, last), ahead = inside(pixel + d, last);
        ivec2 inward = back ? -d : d;
        bool both = back && ahead;
        ivec2 a = both ? pixel - d : pixel, m = both ? pixel : pixel + inward, b = both ? pixel + d : pixel + 2 * inward;
        bool judged = both || ((back || ahead) && inside(pixel + 2 * inward, last));
        edge = edge || (judged && bends(display(clamp(a, ivec2(0), last)), display(clamp(m, ivec2(0), last)),
                                        display(clamp(b, ivec2(0), last))));
    }
    if (!edge) discard;
    o_edge = 1.0;
}
