// Where a ray runs inside a spot's cone: the one nappe in front of the lens, whose half-angle has
// the cosine cos_half. Shared by the air's tile culling (cull.comp) and the air pass (haze.frag).

// The interval [x, y] of t at which origin + t * dir (dir a unit vector) is inside the cone of
// apex `apex`, unit axis `axis`, clipped to [t_min, t_max]; empty (x >= y) where it never is.
// Inside: dot(p - apex, axis) >= cos_half * |p - apex|, a convex set for a half-angle below 90
// degrees, so the ray meets it in one interval. Squared, that is f(t) = a t^2 + b t + c >= 0 on
// the double cone; the nappe in front of the lens is the side where dot(p - apex, axis) >= 0.
vec2 cone_interval(vec3 origin, vec3 dir, vec3 apex, vec3 axis, float cos_half, float t_min, float t_max) {
    const vec2 none = vec2(1.0, 0.0);
    vec3 w = origin - apex;
    float vd = dot(dir, axis), wd = dot(w, axis), c2 = cos_half * cos_half;
    float a = vd * vd - c2;
    float b = 2.0 * (vd * wd - c2 * dot(dir, w));
    float c = wd * wd - c2 * dot(w, w);
    // Nearly parallel to the cone's side (a about 0): tilt it a hair, the interval barely moves.
    if (abs(a) < 1e-7) a = a < 0.0 ? -1e-7 : 1e-7;
    float disc = b * b - 4.0 * a * c;
    float lo, hi;
    if (disc < 0.0) {
        // f keeps a's sign: a > 0 means inside the double cone all along (only through the apex
        // is that possible, in rounding), a < 0 outside everywhere.
        if (a < 0.0) return none;
        lo = -1e30; hi = 1e30;
    } else {
        float q = sqrt(disc);
        float t1 = (-b - sign(a) * q) / (2.0 * a), t2 = (-b + sign(a) * q) / (2.0 * a);
        float r1 = min(t1, t2), r2 = max(t1, t2);
        if (a < 0.0) {
            lo = r1; hi = r2;           // between the roots, on one nappe
        } else if (vd > 0.0) {
            lo = r2; hi = 1e30;         // heading along the axis: in for good after the last root
        } else {
            lo = -1e30; hi = r1;        // heading back towards the lens: in until the first root
        }
    }
    // The piece found may lie on the nappe behind the lens: test its middle (clipped).
    lo = max(lo, t_min);
    hi = min(hi, t_max);
    if (lo >= hi) return none;
    float mid = 0.5 * (lo + hi);
    if (dot(w + mid * dir, axis) < 0.0) return none;
    return vec2(lo, hi);
}
