// The world point at normalised device coordinates `ndc` and depth-buffer value `depth` (0 near,
// 1 far), through the includer's u_inverse_view_projection. Shared by cull.comp, haze.frag and
// haze_composite.frag.
vec3 unproject(vec2 ndc, float depth) {
    vec4 p = u_inverse_view_projection * vec4(ndc, depth * 2.0 - 1.0, 1.0);
    return p.xyz / p.w;
}
