// A spot's light as both the surfaces (scene.frag) and the air (haze.frag) receive it: the
// projector camera's gobo lookup through the optics (second wheel, prism, iris, blur), and the
// shadow map. Included (#include, expanded by build_program) after each includer's #version and
// defines; it declares the spot buffer, the gobo and shadow textures and u_shadows_on
// (location 14), so an includer keeps those bindings and that location free.

struct Spot {                  // std430; must match SpotGpu in lighting/render/spot_buffer.hpp
    mat4 view_projection;      // the projector camera
    vec4 position_intensity;   // xyz lens position (m), w on-axis luminous intensity (cd)
    vec4 direction_inv_scale;  // xyz beam axis (unit), w the profile's 1 / s (per radian)
    vec4 color_exponent;       // rgb linear filter colour, w the profile's exponent p
    vec4 cone_cull;            // x cos(half-angle), y sin(half-angle), z far plane (m), w near
                               // plane (m)
    vec4 gobo_rotation;        // cos, sin of the first gobo's turn, then of the second's
    vec4 optics;               // x prism turn (rad), y prism offset, z iris radius (gobo
                               // heights), w blur (mip levels)
    vec4 frame;                // x projector uv -> gobo uv scale (a prism widens the
                               // frustum), y the gobo's aspect (width / height), z the
                               // spot's layer in u_shadows or -1 (none: it casts no shadow),
                               // w the profile's floor gain
    ivec4 gobo;                // x layer in u_gobos, y second gobo's layer or -1,
                               // z prism facets (1 = none), w 1 for a linear prism
    vec4 shadow_map;           // x the share of its layer's side the map fills, y the map's
                               // texels across
};

layout(std430, binding = 0) readonly buffer Spots { Spot spots[]; };
layout(binding = 0) uniform sampler2DArray u_gobos;          // clamp to a black border
layout(binding = 1) uniform sampler2DArrayShadow u_shadows;  // layer frame.z: the spot's depth

layout(location = 14) uniform bool u_shadows_on;

const float PI = 3.14159265358979;

struct Projection {
    vec2 uv;      // gobo texture coordinates
    float depth;  // near / distance along the beam's axis, as the shadow maps hold it
    vec3 gobo;    // the gobo's sample at uv (border outside)
    bool inside;  // within the projector frustum in x, y and z
};

vec2 rotate(vec2 v, vec2 cos_sin) { return vec2(cos_sin.x * v.x - cos_sin.y * v.y, cos_sin.y * v.x + cos_sin.x * v.y); }

// Gobo texture coordinates of a point `g` gobo heights from the image's centre, turned by
// `turn` (cos, sin): rigid also for an image that is not square (frame.y is its aspect).
vec2 turned_uv(Spot s, vec2 g, vec2 turn) {
    vec2 t = rotate(g, turn);
    return vec2(t.x / s.frame.y, t.y);
}

// One copy of the gobo (turned), a second wheel's gobo stacked on it, and the iris, at `g`
// gobo heights from the copy's centre; dx, dy are g's steps to the neighbouring pixels.
//
// Work that only some spots need runs in a loop of as many turns as the spot needs, not under an
// `if`: llvmpipe runs both sides of an `if` for all its lanes (masked) but leaves a loop as soon as
// no lane goes on, so a second wheel's texture read costs only the spots that have one.
vec3 gobo_copy(Spot s, vec2 g, vec2 dx, vec2 dy) {
    int wheels = 1;
#ifdef FULL_OPTICS
    if (s.gobo.y >= 0) wheels = 2;
#endif
    vec3 t = vec3(1.0);
    // Tested at the end (wheels >= 1): a loop that tests first runs one more turn, masked, to find
    // that no lane goes on, which here would be one more texture read.
    int w = 0;
    do {
        // Turning the image counter-clockwise means sampling it turned clockwise.
        vec2 turn = (w == 0 ? s.gobo_rotation.xy : s.gobo_rotation.zw) * vec2(1.0, -1.0);
        float layer = float(w == 0 ? s.gobo.x : s.gobo.y);
        t *= textureGrad(u_gobos, vec3(turned_uv(s, g, turn) + 0.5, layer), turned_uv(s, dx, turn),
                         turned_uv(s, dy, turn))
                 .rgb;
    } while (++w < wheels);
    if (s.optics.z < 0.5) t *= 1.0 - smoothstep(s.optics.z - 0.005, s.optics.z + 0.005, length(g));
    return t;
}

// What the spot's optics let through at projector coordinates uv: gobo_copy, or a prism's
// copies of it, each with its share of the light, blurred by focus and frost.
vec3 through_optics(Spot s, vec2 uv, vec2 uv_dx, vec2 uv_dy) {
    float spread = s.frame.x;
    vec2 to_height = vec2(s.frame.y, 1.0) * spread;  // uv -> gobo heights
    vec2 centred = (uv - 0.5) * to_height;           // from the beam's axis
    float blur = exp2(s.optics.w);
    vec2 dx = uv_dx * to_height * blur, dy = uv_dy * to_height * blur;
#ifndef FULL_OPTICS
    return gobo_copy(s, centred, dx, dy);
#else
    // One loop for a prism's copies and for the one image without a prism, so that gobo_copy's
    // texture reads are compiled once (a second copy made llvmpipe's air pass some 10 % slower).
    int facets = s.gobo.z;
    // A copy whose image, with every texel the filter reads round it, lies wholly away from this
    // point gives exactly the black border, so it is passed over (most of a prism's widened
    // frustum is outside most of its copies). `reach` bounds that distance in gobo heights: the
    // image's half diagonal, plus three times the farthest a trilinear read reaches, a texel of
    // the coarser level it reads (at most twice the footprint in texels of the layer's longer
    // side, or a texel of level 0 when magnified), widened by the aspect both ways.
    vec2 texels = vec2(textureSize(u_gobos, 0).xy);
    float aspect_spread = max(s.frame.y, 1.0) / min(s.frame.y, 1.0);
    float footprint = max(length(dx), length(dy)) * max(texels.x, texels.y);  // texels, at most
    float reach =
        0.5 * length(vec2(s.frame.y, 1.0)) + 6.0 * aspect_spread * max(footprint, 1.0) / min(texels.x, texels.y);
    vec3 sum = vec3(0.0);
    int k = 0;
    do {                          // facets >= 1; tested at the end, as gobo_copy's wheels
        vec2 offset = vec2(0.0);  // no prism: the one image on the axis
        float a = s.optics.x;
        if (facets > 1 && s.gobo.w == 1) {  // in a row through the axis, turned with the prism
            offset = (float(k) / float(facets - 1) * 2.0 - 1.0) * s.optics.y * vec2(cos(a), sin(a));
        } else if (facets > 1) {  // around a circle
            a += 6.2831853 * float(k) / float(facets);
            offset = s.optics.y * vec2(cos(a), sin(a));
        }
        vec2 g = centred - offset;
        if (dot(g, g) > reach * reach) continue;
        sum += gobo_copy(s, g, dx, dy);
    } while (++k < facets);
    return sum / float(facets);
#endif
}

vec2 gobo_uv(Spot s, vec3 world, out vec4 clip) {
    clip = s.view_projection * vec4(world, 1.0);
    return clip.xy / clip.w * 0.5 + 0.5;
}

// The projection of `world`, whose gobo sample covers the uv steps uv_dx and uv_dy (its
// footprint: the mip level comes from textureGrad, so no implicit derivative is taken here,
// wherever this is called from).
Projection project_uv(Spot s, vec3 world, vec2 uv_dx, vec2 uv_dy) {
    vec4 clip;
    Projection p;
    p.uv = gobo_uv(s, world, clip);
    // Sampled unconditionally, then kept only inside the frustum.
    p.gobo = through_optics(s, p.uv, uv_dx, uv_dy);
    p.inside = all(lessThanEqual(abs(clip.xyz / clip.w), vec3(1.0)));
    p.depth = s.cone_cull.w / clip.w;
    return p;
}

// The same for a surface point, `world_dx` and `world_dy` the world-space steps to the
// neighbouring pixels, whose projections are the footprint.
Projection project(Spot s, vec3 world, vec3 world_dx, vec3 world_dy) {
    vec4 clip, clip_dx, clip_dy;
    Projection p;
    p.uv = gobo_uv(s, world, clip);
    vec2 uv_dx = gobo_uv(s, world + world_dx, clip_dx) - p.uv;
    vec2 uv_dy = gobo_uv(s, world + world_dy, clip_dy) - p.uv;
    p.gobo = through_optics(s, p.uv, uv_dx, uv_dy);
    p.inside = all(lessThanEqual(abs(clip.xyz / clip.w), vec3(1.0)));
    p.depth = s.cone_cull.w / clip.w;
    return p;
}

// Where the map's uv (0 to 1 across the spot's frustum) lies in its layer: a moving spot's map,
// drawn coarser while the window's view moves, fills a corner of it (ShadowMaps::update), and is
// read no nearer its edge than half a texel, so that the 2 x 2 filter does not reach the layer's
// older texels beyond.
vec2 shadow_uv(Spot s, vec2 uv) {
    if (s.shadow_map.x == 1.0) return uv;
    return min(uv, vec2(1.0 - 0.5 / s.shadow_map.y)) * s.shadow_map.x;
}

// 1 where spot `s` sees this point of the air, 0 where the venue shadows it; hardware 2 x 2
// comparison filtering softens the edge. No implicit derivatives: the shadow map has one level. A
// spot without a map (past ShadowMaps' kMaxShadowMaps) lights everything in its frustum.
float visibility(Spot s, Projection p) {
    if (!u_shadows_on || s.frame.z < 0.0) return 1.0;
    return textureGrad(u_shadows, vec4(shadow_uv(s, p.uv), s.frame.z, p.depth), vec2(0.0), vec2(0.0));
}

// The same for a point `world` of a surface whose unit normal is `n`, `l` the unit direction from
// it to the lens. Against acne the point is looked up lifted off its surface along the normal
// (normal offset, as Filament's normal bias) by one and a half of the map's texels at its
// distance, times how far the surface's depth changes across a texel: the depth is the distance
// along the beam's axis, whose slope over the surface is the tangent of the normal's angle to the
// axis, and the lifted point slides across the map by the sine of its angle to the light (the 2 x 2
// filter reads texels up to one away). The map itself holds the true depths, so an occluder's foot
// shadows the floor right up to it: a slope bias on the map's depths pushed the grazed floor in
// front of a wall behind the floor past it, lighting a strip there up to a texel wide.
float surface_visibility(Spot s, vec3 world, vec3 n, vec3 l) {
    if (!u_shadows_on || s.frame.z < 0.0) return 1.0;
    mat4 m = s.view_projection;
    // The projection's x focal length: view_projection's first row is it times the view's unit row.
    float focal = length(vec3(m[0][0], m[1][0], m[2][0]));
    float along_axis = (m * vec4(world, 1.0)).w;
    float texel = 2.0 * along_axis / (focal * s.shadow_map.y);
    float cos_light = clamp(dot(n, l), 0.0, 1.0);
    float cos_axis = clamp(-dot(n, s.direction_inv_scale.xyz), 0.05, 1.0);
    float slide = sqrt(1.0 - cos_light * cos_light), slope = sqrt(1.0 - cos_axis * cos_axis) / cos_axis;
    vec3 lifted = world + n * (1.5 * texel * (slide + slope));
    vec4 clip = m * vec4(lifted, 1.0);
    vec2 uv = clip.xy / clip.w * 0.5 + 0.5;
    return textureGrad(u_shadows, vec4(shadow_uv(s, uv), s.frame.z, s.cone_cull.w / clip.w), vec2(0.0), vec2(0.0));
}

// The beam's intensity profile, I(theta) / I(0), for light leaving the lens along the unit
// direction `from_lens` (core photometry.hpp, whose constants spot_buffer.cpp packs):
// max(1 - gain (1 - exp2(-(theta / s)^p)), 0). The angle from the axis comes from atan2 of the
// cross and dot products, precise at the small angles of a 1 degree beam where acos is not.
float beam_profile(Spot s, vec3 from_lens) {
    vec3 axis = s.direction_inv_scale.xyz;
    float theta = atan(length(cross(from_lens, axis)), dot(from_lens, axis));
    float g = exp2(-pow(max(theta * s.direction_inv_scale.w, 0.0), s.color_exponent.w));
    return max(1.0 - s.frame.w * (1.0 - g), 0.0);
}
