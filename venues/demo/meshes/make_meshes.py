#!/usr/bin/env python3
"""Regenerate the demo-venue meshes (standard library only).

    python3 make_meshes.py        # writes figure.obj and flightcase.gltf next to this file

figure.obj      : 1.80 m human figure, metres, Z up, standing on z = 0, centred on
                  x = y = 0, facing -Y. Built from closed convex pieces (ellipsoids,
                  capsules, boxes); CCW front faces, outward vertex normals.
flightcase.gltf : glTF 2.0 road case, 1.2 x 0.7 x 0.6 m (x, y-up, z) in glTF's own
                  Y-up convention, standing on y = 0, front facing +Z (becomes -Y after
                  the venue's +90 deg rotation about X). Embedded base64 buffer.
"""
import base64
import json
import math
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))


# ---------------------------------------------------------------- vector helpers
def sub(a, b): return (a[0] - b[0], a[1] - b[1], a[2] - b[2])
def add(a, b): return (a[0] + b[0], a[1] + b[1], a[2] + b[2])
def mul(a, s): return (a[0] * s, a[1] * s, a[2] * s)
def dot(a, b): return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
def norm(a):
    l = math.sqrt(dot(a, a))
    return (a[0] / l, a[1] / l, a[2] / l)


class Piece:
    """A closed convex piece: vertices, vertex normals, triangles (CCW from outside)."""

    def __init__(self, name, centre):
        self.name = name
        self.centre = centre
        self.v, self.n, self.t = [], [], []

    def vert(self, p, nrm):
        self.v.append(p)
        self.n.append(norm(nrm))
        return len(self.v) - 1

    def tri(self, a, b, c):
        # Orient so the geometric normal points away from the piece centre (valid for
        # convex pieces), i.e. counter-clockwise seen from outside.
        pa, pb, pc = self.v[a], self.v[b], self.v[c]
        fn = cross(sub(pb, pa), sub(pc, pa))
        cen = mul(add(add(pa, pb), pc), 1.0 / 3.0)
        if dot(fn, sub(cen, self.centre)) < 0:
            b, c = c, b
        self.t.append((a, b, c))

    def check(self):
        for a, b, c in self.t:
            pa, pb, pc = self.v[a], self.v[b], self.v[c]
            fn = cross(sub(pb, pa), sub(pc, pa))
            cen = mul(add(add(pa, pb), pc), 1.0 / 3.0)
            assert dot(fn, sub(cen, self.centre)) > 0, self.name
            avg = add(add(self.n[a], self.n[b]), self.n[c])
            assert dot(fn, avg) > 0, self.name


def sphere_grid(piece, point_normal, rings, segs):
    """UV-sphere topology; point_normal(theta, phi) -> (position, normal).
    theta = 0 at the +axis pole, pi at the -axis pole; single pole vertices."""
    top = piece.vert(*point_normal(0.0, 0.0))
    grid = []
    for i in range(1, rings):
        th = math.pi * i / rings
        grid.append([piece.vert(*point_normal(th, 2 * math.pi * j / segs)) for j in range(segs)])
    bot = piece.vert(*point_normal(math.pi, 0.0))
    for j in range(segs):
        k = (j + 1) % segs
        piece.tri(top, grid[0][j], grid[0][k])
        piece.tri(bot, grid[-1][k], grid[-1][j])
    for i in range(len(grid) - 1):
        for j in range(segs):
            k = (j + 1) % segs
            piece.tri(grid[i][j], grid[i + 1][j], grid[i + 1][k])
            piece.tri(grid[i][j], grid[i + 1][k], grid[i][k])


def ellipsoid(name, c, r, rings=12, segs=16):
    p = Piece(name, c)

    def pn(th, ph):
        d = (math.sin(th) * math.cos(ph), math.sin(th) * math.sin(ph), math.cos(th))
        pos = (c[0] + r[0] * d[0], c[1] + r[1] * d[1], c[2] + r[2] * d[2])
        return pos, (d[0] / r[0], d[1] / r[1], d[2] / r[2])

    sphere_grid(p, pn, rings, segs)
    return p


def capsule(name, a, b, radius, rings=10, segs=12):
    """Capsule between centres a (bottom) and b (top); rings must be even."""
    axis = norm(sub(b, a))
    helper = (1.0, 0.0, 0.0) if abs(axis[0]) < 0.9 else (0.0, 1.0, 0.0)
    u = norm(cross(helper, axis))
    w = cross(axis, u)
    p = Piece(name, mul(add(a, b), 0.5))
    half = rings // 2

    def pn(th, ph):
        d = add(add(mul(u, math.sin(th) * math.cos(ph)), mul(w, math.sin(th) * math.sin(ph))),
                mul(axis, math.cos(th)))
        base = b if th < math.pi / 2 - 1e-9 else a
        return add(base, mul(d, radius)), d

    # Duplicate the equator ring so there is a cylindrical band between hemispheres.
    top = p.vert(*pn(0.0, 0.0))
    grid = []
    for i in range(1, rings):
        th = math.pi * i / rings
        if i == half:
            for base in (b, a):
                ring = []
                for j in range(segs):
                    ph = 2 * math.pi * j / segs
                    d = add(mul(u, math.cos(ph)), mul(w, math.sin(ph)))
                    ring.append(p.vert(add(base, mul(d, radius)), d))
                grid.append(ring)
        else:
            grid.append([p.vert(*pn(th, 2 * math.pi * j / segs)) for j in range(segs)])
    bot = p.vert(*pn(math.pi, 0.0))
    for j in range(segs):
        k = (j + 1) % segs
        p.tri(top, grid[0][j], grid[0][k])
        p.tri(bot, grid[-1][k], grid[-1][j])
    for i in range(len(grid) - 1):
        for j in range(segs):
            k = (j + 1) % segs
            p.tri(grid[i][j], grid[i + 1][j], grid[i + 1][k])
            p.tri(grid[i][j], grid[i + 1][k], grid[i][k])
    return p


def box(name, lo, hi):
    """Axis-aligned box with flat (per-face) normals: 24 vertices, 12 triangles."""
    c = mul(add(lo, hi), 0.5)
    p = Piece(name, c)
    for ax in range(3):
        for s in (-1, 1):
            nrm = [0.0, 0.0, 0.0]
            nrm[ax] = float(s)
            a1, a2 = [x for x in range(3) if x != ax]
            idx = []
            for e1, e2 in ((0, 0), (1, 0), (1, 1), (0, 1)):
                q = [0.0, 0.0, 0.0]
                q[ax] = hi[ax] if s > 0 else lo[ax]
                q[a1] = hi[a1] if e1 else lo[a1]
                q[a2] = hi[a2] if e2 else lo[a2]
                idx.append(p.vert(tuple(q), tuple(nrm)))
            p.tri(idx[0], idx[1], idx[2])
            p.tri(idx[0], idx[2], idx[3])
    return p


# ---------------------------------------------------------------- figure.obj
def figure_pieces():
    P = []
    P.append(ellipsoid("head", (0.0, -0.005, 1.685), (0.082, 0.095, 0.115), rings=12, segs=16))
    P.append(capsule("neck", (0.0, 0.0, 1.47), (0.0, 0.0, 1.56), 0.048, rings=8, segs=12))
    P.append(ellipsoid("torso", (0.0, 0.0, 1.24), (0.185, 0.11, 0.26), rings=14, segs=16))
    P.append(ellipsoid("hips", (0.0, 0.0, 0.95), (0.165, 0.105, 0.13), rings=10, segs=16))
    for s, side in ((-1, "right"), (1, "left")):  # figure's right arm is at -x (faces -Y)
        P.append(capsule("upper_arm_" + side, (s * 0.235, 0.0, 1.14), (s * 0.205, 0.0, 1.42),
                         0.048, rings=8, segs=12))
        P.append(capsule("forearm_" + side, (s * 0.262, -0.01, 0.86), (s * 0.237, 0.0, 1.13),
                         0.040, rings=8, segs=12))
        P.append(ellipsoid("hand_" + side, (s * 0.268, -0.012, 0.77), (0.028, 0.045, 0.075),
                           rings=8, segs=12))
        P.append(capsule("thigh_" + side, (s * 0.095, 0.0, 0.50), (s * 0.09, 0.0, 0.90),
                         0.072, rings=8, segs=12))
        P.append(capsule("shin_" + side, (s * 0.10, 0.005, 0.12), (s * 0.096, 0.0, 0.50),
                         0.052, rings=8, segs=12))
        P.append(box("foot_" + side, (s * 0.10 - 0.048, -0.185, 0.0), (s * 0.10 + 0.048, 0.06, 0.075)))
    return P


def write_obj(path, pieces):
    lines = ["# previs demo venue: human figure, 1.80 m, metres, Z up, faces -Y",
             "# generated by make_meshes.py - do not edit by hand"]
    base = 1
    ntri = 0
    for p in pieces:
        p.check()
        lines.append("o " + p.name)
        lines += ["v %.5f %.5f %.5f" % v for v in p.v]
        lines += ["vn %.5f %.5f %.5f" % n for n in p.n]
        for a, b, c in p.t:
            lines.append("f %d//%d %d//%d %d//%d" % (a + base, a + base, b + base, b + base,
                                                     c + base, c + base))
        base += len(p.v)
        ntri += len(p.t)
    with open(path, "w", newline="\n") as f:
        f.write("\n".join(lines) + "\n")
    return base - 1, ntri


# ---------------------------------------------------------------- flightcase.gltf
def flightcase_parts():
    """Returns {material_name: [pieces]} in glTF Y-up coordinates (metres)."""
    X, Y, Z = 0.6, 0.7, 0.3          # outer half-width, height, half-depth
    t = 0.022                        # trim thickness
    seam_lo, seam_hi = 0.495, 0.505  # lid seam gap
    inset = 0.008                    # panels sit this far inside the trims' outer faces
    shell = []
    shell.append(box("body", (-X + inset, 0.0, -Z + inset), (X - inset, seam_lo, Z - inset)))
    shell.append(box("lid", (-X + inset, seam_hi, -Z + inset), (X - inset, Y, Z - inset)))
    metal = []
    # vertical corner extrusions, split at the seam
    for sx in (-1, 1):
        for sz in (-1, 1):
            xl, xh = sorted((sx * X, sx * (X - t)))
            zl, zh = sorted((sz * Z, sz * (Z - t)))
            metal.append(box("corner_low", (xl, 0.0, zl), (xh, seam_lo, zh)))
            metal.append(box("corner_high", (xl, seam_hi, zl), (xh, Y, zh)))
    # horizontal edge rims: bottom, both sides of the seam, top (front/back and ends)
    for y0, y1 in ((0.0, t), (seam_lo - t, seam_lo), (seam_hi, seam_hi + t), (Y - t, Y)):
        for sz in (-1, 1):
            zl, zh = sorted((sz * Z, sz * (Z - t)))
            metal.append(box("rim_x", (-X + t, y0, zl), (X - t, y1, zh)))
        for sx in (-1, 1):
            xl, xh = sorted((sx * X, sx * (X - t)))
            metal.append(box("rim_z", (xl, y0, -Z + t), (xh, y1, Z - t)))
    # two butterfly latches across the front seam (front is +Z)
    for lx in (-0.35, 0.35):
        metal.append(box("latch", (lx - 0.045, seam_lo - 0.045, Z - inset), (lx + 0.045, seam_hi + 0.03, Z)))
    # recessed-dish handle plates on both ends (flush, just proud of the end panel)
    for sx in (-1, 1):
        xl, xh = sorted((sx * (X - inset), sx * (X - 0.002)))
        metal.append(box("handle_plate", (xl, 0.30, -0.10), (xh, 0.40, 0.10)))
    return [("panel_black", (0.03, 0.03, 0.035, 1.0), 0.0, 0.7, shell),
            ("trim_aluminium", (0.75, 0.76, 0.78, 1.0), 1.0, 0.35, metal)]


def f32(x):
    return struct.unpack("<f", struct.pack("<f", x))[0]


def write_gltf(path, parts):
    blob = bytearray()
    buffer_views, accessors, primitives, materials = [], [], [], []
    totals = [0, 0]

    def add_view(data, target):
        while len(blob) % 4:
            blob.append(0)
        buffer_views.append({"buffer": 0, "byteOffset": len(blob), "byteLength": len(data),
                             "target": target})
        blob.extend(data)
        return len(buffer_views) - 1

    for mi, (mname, colour, metallic, rough, pieces) in enumerate(parts):
        materials.append({"name": mname, "pbrMetallicRoughness": {
            "baseColorFactor": list(colour), "metallicFactor": metallic, "roughnessFactor": rough}})
        pos, nrm, idx = [], [], []
        for p in pieces:
            p.check()
            b = len(pos)
            pos += p.v
            nrm += p.n
            idx += [(a + b, c2 + b, d + b) for a, c2, d in p.t]
        assert len(pos) < 65536
        pos_bytes = b"".join(struct.pack("<3f", *v) for v in pos)
        nrm_bytes = b"".join(struct.pack("<3f", *n) for n in nrm)
        idx_bytes = b"".join(struct.pack("<3H", *t) for t in idx)
        fp = [tuple(f32(c) for c in v) for v in pos]
        mn = [min(v[k] for v in fp) for k in range(3)]
        mx = [max(v[k] for v in fp) for k in range(3)]
        pv = add_view(pos_bytes, 34962)
        nv = add_view(nrm_bytes, 34962)
        iv = add_view(idx_bytes, 34963)
        accessors.append({"bufferView": pv, "componentType": 5126, "count": len(pos),
                          "type": "VEC3", "min": mn, "max": mx})
        accessors.append({"bufferView": nv, "componentType": 5126, "count": len(nrm),
                          "type": "VEC3"})
        accessors.append({"bufferView": iv, "componentType": 5123, "count": 3 * len(idx),
                          "type": "SCALAR"})
        primitives.append({"attributes": {"POSITION": len(accessors) - 3,
                                          "NORMAL": len(accessors) - 2},
                           "indices": len(accessors) - 1, "material": mi, "mode": 4})
        totals[0] += len(pos)
        totals[1] += len(idx)
    while len(blob) % 4:
        blob.append(0)
    doc = {
        "asset": {"version": "2.0", "generator": "previs make_meshes.py"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"name": "flightcase", "mesh": 0}],
        "meshes": [{"name": "flightcase", "primitives": primitives}],
        "materials": materials,
        "accessors": accessors,
        "bufferViews": buffer_views,
        "buffers": [{"byteLength": len(blob),
                     "uri": "data:application/octet-stream;base64," +
                            base64.b64encode(bytes(blob)).decode("ascii")}],
    }
    with open(path, "w", newline="\n") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")
    return totals


def main():
    nv, nt = write_obj(os.path.join(HERE, "figure.obj"), figure_pieces())
    print("figure.obj: %d vertices, %d triangles" % (nv, nt))
    nv, nt = write_gltf(os.path.join(HERE, "flightcase.gltf"), flightcase_parts())
    print("flightcase.gltf: %d vertices, %d triangles" % (nv, nt))


if __name__ == "__main__":
    main()
