#!/usr/bin/env python3
"""Writes nudge's bundled scenes (models/), each with its ground truth.

Usage:
  python3 tools/generate_models.py OUTPUT_DIR   writes every scene into OUTPUT_DIR/<scene>/
  python3 tools/generate_models.py --check      verifies every scene's ground truth numerically

The committed copy is models/ (OUTPUT_DIR=models); tests/tools/models_test.cpp runs this
script and checks that it reproduces models/ byte for byte. Python 3 standard library only;
the output depends on nothing but this file.

Each scene folder holds scene.yaml (format 1, ../shared/SCENE-FORMAT.md), meshes/*.stl and
README.md (ground truth, derivation, and a witness path that achieves it). Meshes are ASCII
STL with '%.6f' coordinates, closed and outward-facing:
  - a union of axis-aligned boxes minus boxes (walls, plates, tabs) is written as the
    boundary of its cells on the grid of all box coordinates, so faces meet edge to edge and
    every edge is shared by exactly two triangles with opposite directions;
  - screws are solids of revolution with a regular 16-gon section (shaft and head in one
    closed surface), the pentagon an extruded convex polygon.
Every mesh is checked closed and outward before it is written.

--check verifies the numbers each README states, with exact convex-polytope overlap depths
(the separating axis theorem over face normals and edge cross products): the witness path
is free of passive parts and of the active parts at their witness offsets; at the cut the
lower bound uses (the robot's reference point in the part's mid-plane), random and locally
optimised robot poses, rotations included, never need less than the stated minimal play;
and in rotate-slot, no pose at the cut has the robot turned less than stated.
"""

import math
import os
import random
import sys

# ---------------------------------------------------------------- numbers and text


def clean(v):
    """The value the files hold: rounded to 6 decimals, without a negative zero."""
    r = round(v, 6)
    return 0.0 if r == 0.0 else r


def f6(v):
    return '%.6f' % clean(v)


def fnum(v):
    """Shortest fixed-point text of a number, at most 6 decimals ('0.5', '110')."""
    s = ('%.6f' % clean(v)).rstrip('0').rstrip('.')
    return '0' if s in ('', '-0') else s


def fvec(v):
    return ', '.join(fnum(x) for x in v)


# ---------------------------------------------------------------- vectors and rotations


def add(a, b):
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2])


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def scale(a, s):
    return (a[0] * s, a[1] * s, a[2] * s)


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def norm(a):
    return math.sqrt(dot(a, a))


def unit(a):
    n = norm(a)
    return (a[0] / n, a[1] / n, a[2] / n)


def quat_mul(p, q):
    pw, px, py, pz = p
    qw, qx, qy, qz = q
    return (pw * qw - px * qx - py * qy - pz * qz, pw * qx + px * qw + py * qz - pz * qy,
            pw * qy - px * qz + py * qw + pz * qx, pw * qz + px * qy - py * qx + pz * qw)


def quat_axis_angle(axis, angle_rad):
    a = unit(axis)
    s = math.sin(angle_rad / 2)
    return (math.cos(angle_rad / 2), a[0] * s, a[1] * s, a[2] * s)


def quat_rpy_deg(rpy):
    """R = Rz(yaw) Ry(pitch) Rx(roll), as the scene format's rpy_deg."""
    r, p, y = (math.radians(v) for v in rpy)
    return quat_mul(quat_axis_angle((0, 0, 1), y),
                    quat_mul(quat_axis_angle((0, 1, 0), p), quat_axis_angle((1, 0, 0), r)))


def quat_slerp(p, q, t):
    d = sum(a * b for a, b in zip(p, q))
    if d < 0:
        q, d = tuple(-c for c in q), -d
    if d > 0.9999999:
        r = tuple(a + t * (b - a) for a, b in zip(p, q))
    else:
        th = math.acos(d)
        s0, s1 = math.sin((1 - t) * th) / math.sin(th), math.sin(t * th) / math.sin(th)
        r = tuple(s0 * a + s1 * b for a, b in zip(p, q))
    n = math.sqrt(sum(c * c for c in r))
    return tuple(c / n for c in r)


def quat_angle(p, q):
    d = abs(sum(a * b for a, b in zip(p, q)))
    return 2 * math.acos(min(1.0, d))


def quat_matrix(q):
    w, x, y, z = q
    return ((1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)),
            (2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)),
            (2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)))


def rotate(m, v):
    return (dot(m[0], v), dot(m[1], v), dot(m[2], v))


# ---------------------------------------------------------------- meshes


def box_solid(add_boxes, sub_boxes=()):
    """Closed outward triangles of (union of add_boxes) minus (union of sub_boxes).

    A box is ((x0, y0, z0), (x1, y1, z1)). The solid is cut into the cells of the grid of
    all box coordinates; a cell is solid when its centre is inside an added box and inside
    no subtracted one. Faces between a solid and an empty cell are emitted, two triangles
    each, so faces meet edge to edge. Returns (triangles, solid cells as boxes)."""
    boxes = list(add_boxes) + list(sub_boxes)
    coords = [sorted({clean(b[side][a]) for b in boxes for side in (0, 1)}) for a in range(3)]

    def inside(box, p):
        return all(box[0][a] < p[a] < box[1][a] for a in range(3))

    solid = set()
    for i in range(len(coords[0]) - 1):
        for j in range(len(coords[1]) - 1):
            for k in range(len(coords[2]) - 1):
                idx = (i, j, k)
                c = tuple((coords[a][idx[a]] + coords[a][idx[a] + 1]) / 2 for a in range(3))
                if any(inside(b, c) for b in add_boxes) and not any(inside(b, c) for b in sub_boxes):
                    solid.add(idx)
    triangles, cells = [], []
    for idx in sorted(solid):
        lo = tuple(coords[a][idx[a]] for a in range(3))
        hi = tuple(coords[a][idx[a] + 1] for a in range(3))
        cells.append((lo, hi))
        for a in range(3):
            for s in (-1, 1):
                nb = list(idx)
                nb[a] += s
                if tuple(nb) not in solid:
                    triangles.extend(_cell_face(lo, hi, a, s))
    return triangles, cells


def _cell_face(lo, hi, a, s):
    b, c = (a + 1) % 3, (a + 2) % 3  # e_b x e_c = e_a

    def pt(u, v):
        p = [0.0, 0.0, 0.0]
        p[a], p[b], p[c] = (hi[a] if s > 0 else lo[a]), u, v
        return tuple(p)

    q = [pt(lo[b], lo[c]), pt(hi[b], lo[c]), pt(hi[b], hi[c]), pt(lo[b], hi[c])]
    if s < 0:
        q.reverse()
    return [(q[0], q[1], q[2]), (q[0], q[2], q[3])]


def lathe(centre, axis, profile, sides=16):
    """Closed solid of revolution about the line through centre along axis (0, 1 or 2).

    profile is a list of (radius, t) from one end of the axis to the other (first and last
    radius 0); each radius > 0 becomes a regular `sides`-gon with a vertex at angle 0, so the
    section's extremes along both other axes are vertices at exactly that radius."""
    w = axis
    u, v = (w + 1) % 3, (w + 2) % 3

    def pt(pu, pv, t):
        p = list(centre)
        p[u] += pu
        p[v] += pv
        p[w] += t
        return tuple(clean(x) for x in p)

    rings = []
    for r, t in profile:
        if r == 0:
            rings.append([pt(0, 0, t)])
        else:
            rings.append([pt(r * math.cos(2 * math.pi * k / sides), r * math.sin(2 * math.pi * k / sides), t)
                          for k in range(sides)])
    tris = []
    for lo, hi in zip(rings, rings[1:]):
        for k in range(sides):
            k1 = (k + 1) % sides
            if len(lo) == 1:
                tris.append((lo[0], hi[k1], hi[k]))
            elif len(hi) == 1:
                tris.append((lo[k], lo[k1], hi[0]))
            else:
                tris.append((lo[k], lo[k1], hi[k1]))
                tris.append((lo[k], hi[k1], hi[k]))
    if signed_volume(tris) < 0:
        tris = [(a, c, b) for a, b, c in tris]
    return tris


def prism_z(polygon, z0, z1):
    """Closed extrusion along z of a convex polygon given counter-clockwise seen from +z."""
    bot = [(clean(x), clean(y), clean(z0)) for x, y in polygon]
    top = [(clean(x), clean(y), clean(z1)) for x, y in polygon]
    n = len(polygon)
    tris = []
    for i in range(1, n - 1):
        tris.append((top[0], top[i], top[i + 1]))
        tris.append((bot[0], bot[i + 1], bot[i]))
    for i in range(n):
        j = (i + 1) % n
        tris.append((bot[i], bot[j], top[j]))
        tris.append((bot[i], top[j], top[i]))
    return tris


def signed_volume(tris):
    return sum(dot(a, cross(b, c)) for a, b, c in tris) / 6.0


def check_closed(tris, name):
    """Every directed edge once, its reverse once; every connected component of positive
    volume (outward); no degenerate triangle."""
    edges = {}
    for t in tris:
        if norm(cross(sub(t[1], t[0]), sub(t[2], t[0]))) <= 1e-12:
            raise AssertionError('%s: degenerate triangle %r' % (name, t))
        for i in range(3):
            e = (t[i], t[(i + 1) % 3])
            edges[e] = edges.get(e, 0) + 1
    for (a, b), count in edges.items():
        if count != 1 or edges.get((b, a)) != 1:
            raise AssertionError('%s: edge %r-%r not shared by exactly two opposite triangles' % (name, a, b))
    parent = {}

    def find(x):
        while parent.setdefault(x, x) != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    for a, b, c in tris:
        parent[find(b)] = find(a)
        parent[find(c)] = find(a)
    volume = {}
    for t in tris:
        r = find(t[0])
        volume[r] = volume.get(r, 0.0) + dot(t[0], cross(t[1], t[2])) / 6.0
    if min(volume.values()) <= 0:
        raise AssertionError('%s: a component is inward-facing' % name)


def stl_text(name, tris):
    check_closed(tris, name)
    out = ['solid ' + name]
    for a, b, c in tris:
        n = unit(cross(sub(b, a), sub(c, a)))
        out.append('  facet normal %s %s %s' % (f6(n[0]), f6(n[1]), f6(n[2])))
        out.append('    outer loop')
        for p in (a, b, c):
            out.append('      vertex %s %s %s' % (f6(p[0]), f6(p[1]), f6(p[2])))
        out.append('    endloop')
        out.append('  endfacet')
    out.append('endsolid ' + name)
    return '\n'.join(out) + '\n'


# ---------------------------------------------------------------- convex pieces (--check)


class Convex:
    """A convex polytope with the directions the separating axis theorem needs."""

    def __init__(self, vertices, normals, edges):
        self.vertices, self.normals, self.edges = list(vertices), list(normals), list(edges)
        xs = [p[0] for p in self.vertices]
        ys = [p[1] for p in self.vertices]
        zs = [p[2] for p in self.vertices]
        self.lo, self.hi = (min(xs), min(ys), min(zs)), (max(xs), max(ys), max(zs))

    def moved(self, m, t):
        return Convex([add(rotate(m, p), t) for p in self.vertices],
                      [rotate(m, n) for n in self.normals], [rotate(m, e) for e in self.edges])

    def translated(self, d):
        return Convex([add(p, d) for p in self.vertices], self.normals, self.edges)


def box_convex(lo, hi):
    vs = [(x, y, z) for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])]
    axes = [(1, 0, 0), (0, 1, 0), (0, 0, 1)]
    return Convex(vs, axes, axes)


def prism_convex(section, axis_dir):
    """Convex prism from its vertices (two equal rings, section[0] and section[1]) and axis."""
    bottom, top = section
    n = len(bottom)
    edges = [sub(bottom[(i + 1) % n], bottom[i]) for i in range(n)]
    normals = [unit(cross(e, axis_dir)) for e in edges] + [axis_dir]
    return Convex(bottom + top, normals, edges + [axis_dir])


def lathe_convex(centre, axis, radius, t0, t1, sides=16):
    w = axis
    u, v = (w + 1) % 3, (w + 2) % 3
    rings = []
    for t in (t0, t1):
        ring = []
        for k in range(sides):
            p = list(centre)
            p[u] += radius * math.cos(2 * math.pi * k / sides)
            p[v] += radius * math.sin(2 * math.pi * k / sides)
            p[w] += t
            ring.append(tuple(clean(x) for x in p))
        rings.append(ring)
    d = [0.0, 0.0, 0.0]
    d[w] = 1.0
    return prism_convex(rings, tuple(d))


def depth(a, b):
    """Smallest translation of b that separates it from a when positive (the translational
    penetration depth); when <= 0, minus a lower bound on their distance. Exact for convex
    polytopes: the minimum of the interval overlaps over every candidate separating axis."""
    axes = list(a.normals) + list(b.normals)
    for e in a.edges:
        for f in b.edges:
            c = cross(e, f)
            if norm(c) > 1e-9:
                axes.append(c)
    best = float('inf')
    for n in axes:
        n = unit(n)
        pa = [dot(p, n) for p in a.vertices]
        pb = [dot(p, n) for p in b.vertices]
        best = min(best, max(pa) - min(pb), max(pb) - min(pa))
    return best


def boxes_overlap(lo1, hi1, lo2, hi2, margin=0.0):
    return all(lo1[i] < hi2[i] + margin and lo2[i] < hi1[i] + margin for i in range(3))


# ---------------------------------------------------------------- scenes


class Part:
    def __init__(self, name, tris, pieces, play=0.0):
        self.name, self.tris, self.pieces, self.play = name, tris, pieces, play


class Scene:
    """Everything one scene folder holds, plus what --check needs."""

    def __init__(self, name):
        self.name = name
        self.parts = []
        self.witness = []         # [(position, rpy_deg)]
        self.offsets = {}         # active part name -> witness offset
        self.truth = []           # [(part name, must move, minimal play)]
        self.binding = []         # [(part, robot position, rpy, escape direction, needed there)]
        self.cuts = []            # lower-bound checks: dicts, see check_lower_bound
        self.readme = ''
        self.time_limit_s = 30

    def passive(self):
        return [p for p in self.parts if p.play == 0]

    def active(self):
        return [p for p in self.parts if p.play > 0]

    def part(self, name):
        return next(p for p in self.parts if p.name == name)


def robot_radius(tris):
    return max(norm(p) for t in tris for p in t)


def box_part(name, lo, hi, play=0.0):
    tris, _ = box_solid([(lo, hi)])
    return Part(name, tris, [box_convex(lo, hi)], play)


def truth_table(scene):
    rows = ['| part | must move | minimal play (mm) | play (mm) |', '| --- | --- | --- | --- |']
    for name, must, minimal in scene.truth:
        rows.append('| %s | %s | %s | %s |' % (name, 'yes' if must else 'no',
                                               f6(minimal) if must else '0', fnum(scene.part(name).play)))
    return '\n'.join(rows)


def witness_tables(scene):
    rows = ['| step | robot position (mm) | robot rpy (deg) |', '| --- | --- | --- |']
    for i, (pos, rpy) in enumerate(scene.witness):
        rows.append('| %d | %s | %s |' % (i, fvec(pos), fvec(rpy)))
    rows += ['', '| part | witness offset (mm) |', '| --- | --- |']
    for p in scene.active():
        rows.append('| %s | %s |' % (p.name, fvec(scene.offsets[p.name])))
    rows += ['', '| part | binding robot position (mm) | binding robot rpy (deg) | escape direction | needed there (mm) |',
             '| --- | --- | --- | --- | --- |']
    for part, pos, rpy, direction, needed in scene.binding:
        rows.append('| %s | %s | %s | %s | %s |' % (part, fvec(pos), fvec(rpy), fvec(direction), f6(needed)))
    return '\n'.join(rows)


WITNESS_TEXT = """\
## Witness path

A path that needs each part to move only a little more than its minimal play: the robot's
reference point moves in straight lines between these poses (rotations interpolated by
slerp) while every active part stays at its witness offset; the robot keeps 0.1 mm from
the walls where it binds, and each offset adds 0.1 mm more, so the robot keeps about 0.1 mm
from everything. At each binding pose (on the path, at the cut the lower bound
uses) the part must move `needed there` = minimal play + 0.1 mm along the escape
direction, and a shorter offset in any direction leaves it touching the robot.
tests/tools/models_test.cpp checks all of this against the committed meshes.
"""

COMMON_SEMANTICS = """\
Semantics (nudge's scene format, version 1): the robot must not touch any
part; an active part may be displaced by any offset d with |d| <= play, chosen afresh at
every configuration of the path (teleportation); active parts are checked against the
robot only, so an offset may push a part into a wall. The minimal play of a part is the
infimum of the plays, every other part keeping its own, with which a path exists.
"""


def yaml_pose(pos, rpy, indent):
    pad = ' ' * indent
    out = pad + 'position: [%s]\n' % fvec(pos)
    if any(clean(v) != 0 for v in rpy):
        out += pad + 'rotation: {rpy_deg: [%s]}\n' % fvec(rpy)
    return out


def scene_yaml(scene):
    y = '# Generated by tools/generate_models.py; edit the generator, not this file.\n'
    y += 'format: 1\nname: %s\nunits: mm\n' % scene.name
    y += 'robot:\n  name: %s\n  mesh: meshes/%s.stl\n' % (scene.robot_name, scene.robot_name)
    y += '  start:\n' + yaml_pose(scene.start[0], scene.start[1], 4)
    y += '  goal:\n' + yaml_pose(scene.goal[0], scene.goal[1], 4)
    y += 'parts:\n'
    for p in scene.parts:
        y += '  - name: %s\n    mesh: meshes/%s.stl\n' % (p.name, p.name)
        if p.play > 0:
            y += '    play: %s\n' % fnum(p.play)
    y += 'bounds:\n  min: [%s]\n  max: [%s]\n' % (fvec(scene.bounds[0]), fvec(scene.bounds[1]))
    y += 'planner:\n  time_limit_s: %s\n  seed: 1\n' % fnum(scene.time_limit_s)
    return y


# ---- fig1-screws -------------------------------------------------------------------------

def fig1_screws():
    s = Scene('fig1-screws')
    s.time_limit_s = 60
    R, half_len = 10.0, 30.0
    angles = [36, 108, 180, 252, 324]   # counter-clockwise; the vertex at 180 deg points to -x
    poly = [(clean(R * math.cos(math.radians(a))), clean(R * math.sin(math.radians(a)))) for a in angles]
    s.robot_name = 'pentagon'
    s.robot_tris = prism_z(poly, -half_len, half_len)
    s.robot_convex = prism_convex(([(x, y, -half_len) for x, y in poly], [(x, y, half_len) for x, y in poly]),
                                  (0.0, 0.0, 1.0))
    x_face = poly[0][0]                      # the side facing +x, between 324 and 36 deg
    width_min = x_face - poly[2][0]          # vertex to opposite side: R (1 + cos 36)
    width_max = poly[1][1] - poly[3][1]      # the diagonal, 2 R sin 72
    side = poly[0][1] - poly[4][1]

    # Housing: outer box with a closed cavity, a neck on top holding the only exit channel.
    W, Wy = 10.0, 11.0
    z_cavity, z_exit = 40.0, 70.0
    outer = [((-22, -22, -44), (22, 22, 44)), ((-14, -15, 44), (14, 15, z_exit))]
    cavity = ((-18, -18, -40), (18, 18, z_cavity))
    channel = ((-W, -Wy, z_cavity), (W, Wy, z_exit))
    xa, za, xb, zb, r_shaft, r_head = -13.0, 36.0, 8.0, 60.0, 1.5, 3.0
    hole_a = ((xa - 2, -23, za - 2), (xa + 2, 23, za + 2))
    hole_b = ((xb - 2, -16, zb - 2), (xb + 2, 16, zb + 2))
    tris, cells = box_solid(outer, [cavity, channel, hole_a, hole_b])
    s.parts.append(Part('housing', tris, [box_convex(*c) for c in cells]))

    def screw(name, x, z, y_tip, y_head, y_end):
        tris = lathe((x, 0.0, z), 1, [(0, y_tip), (r_shaft, y_tip), (r_shaft, y_head), (r_head, y_head),
                                      (r_head, y_end), (0, y_end)])
        pieces = [lathe_convex((x, 0.0, z), 1, r_shaft, y_tip, y_head),
                  lathe_convex((x, 0.0, z), 1, r_head, y_head, y_end)]
        return Part(name, tris, pieces, play=5.0)

    s.parts.append(screw('screw-A', xa, za, -24.0, 22.5, 25.0))
    s.parts.append(screw('screw-B', xb, zb, -17.0, 15.5, 18.0))
    s.start = ((0.5, 0.0, 0.0), (0, 0, 0))
    s.goal = ((0.5, 0.0, 110.0), (0, 0, 0))
    s.bounds = ((-8, -8, -10), (8, 8, 120))

    h = W - (xb - r_shaft)
    gap = 2 * W - width_min
    p_b = h - gap
    s.truth = [('screw-A', False, 0.0), ('screw-B', True, p_b)]
    x_bind = -W + 0.1 - poly[2][0]          # vertex 0.1 mm from the -x wall
    s.witness = [(s.start[0], (0, 0, 0)), ((x_bind, 0, 0), (0, 0, 0)), ((x_bind, 0, 110), (0, 0, 0)),
                 (s.goal[0], (0, 0, 0))]
    s.offsets = {'screw-A': (0, 0, 0), 'screw-B': (p_b + 0.2, 0, 0)}
    s.binding = [('screw-B', (x_bind, 0, zb), (0, 0, 0), (1, 0, 0), p_b + 0.1)]
    s.cuts = [dict(part='screw-B', piece=0, z=zb, minimal=p_b, x=(-2.0, 2.0), y=(-2.0, 2.0),
                   free_yaw=True, tilt_deg=6.0, samples=2500)]

    s.readme = """\
# fig1-screws

The paper's Fig. 1: a pentagonal part (the robot, `pentagon`) leaves a housing past two
screws. Screw B crosses the exit channel and must move; screw A sits in the housing next
to the path and need not. This is the default demo scene.

## Expected outcome

{truth}

`housing` is passive. Minimal plays are infima: a path exists at any play above them and
none below.

## Geometry (mm)

- `pentagon` (robot): a regular pentagon of circumradius R = 10, vertices at 36, 108, 180,
  252 and 324 deg about +z, extruded over z in [-30, 30]; reference point (mesh origin) at
  its centre, bounding radius {radius}. At identity rotation it spans x in [-10, {x_face}]
  (a vertex points to -x, a side of length {side} faces +x) and y in [{ny}, {py}].
  Its width across a side, vertex to opposite side, is R (1 + cos 36 deg) = {wmin}: the
  smallest width in any direction (at angle phi in [0, 36] deg from a symmetry axis the
  width is 2 R cos 18 cos(phi - 18), between {wmin} and the diagonal 2 R sin 72 = {wmax}).
- `housing` (passive): the box [-22, 22]^2 x [-44, 44] around a closed cavity
  [-18, 18]^2 x [-40, 40], with a neck [-14, 14] x [-15, 15] x [44, 70] on top. The only
  way out is the exit channel x in [-10, 10], y in [-11, 11], z in [40, 70], open at z = 70.
  Square 4 x 4 holes through the side walls carry the screws.
- `screw-B` (active, play 5): a 16-gon shaft of radius 1.5 along y, axis at x = 8, z = 60,
  from y = -17 through both side walls of the neck to its head (radius 3, y in
  [15.5, 18]) outside. Inside the channel the shaft spans x in [6.5, 9.5]: it intrudes
  h = 10 - 6.5 = 3.5 from the +x wall, across the whole channel width.
- `screw-A` (active, play 5): the same screw along y at x = -13, z = 36 inside the cavity
  (shaft from y = -24, head y in [22.5, 25]). Its shaft reaches x = -11.5, 1.5 mm outside
  the channel's footprint x in [-10, 10].
- start (0.5, 0, 0) in the cavity, goal (0.5, 0, 110) above the exit, both at identity;
  bounds [-8, -8, -10] to [8, 8, 120]. The cavity is closed: every path leaves it through
  the channel.

## Derivation

{semantics}
screw-B: the channel is 2W = 20 wide in x, the pentagon at least m = {wmin} wide in any
direction, so the clearance is g = 20 - m = {gap}; B intrudes h = 3.5, so
p_B = h - g = {pb}.

- Upper bound: keep the pentagon at identity rotation with its vertex against the -x wall
  (reference x down to 0) and translate it along z. Its side facing +x is then at
  x = {x_face}, so B offset by p_B (plus any margin) along +x, into the wall, clears it at
  every pose; nothing else comes near.
- Lower bound: the reference point goes continuously from z = 0 in the cavity to z = 110
  outside and can only leave through the channel, so some pose has it in the channel at
  z = 60, B's axis. Take any offset d of B with |d| < p_B. The plane z = 60 + d_z passes
  through B's displaced axis, inside the neck, and cuts the prism in a full cross-section
  S (the prism reaches 30 mm either side of its centre and can tilt only a few degrees).
  Plane sections of a prism are translates of each other, so S lies in the channel,
  x in [-10, 10], y in [-11, 11]. Whatever the rotation, S is at least m wide along x (a
  plane section projects along the axis onto the pentagon, and projection never widens),
  so S covers every x from some x_min >= -10 to x_max >= x_min + m >= {x_face}. B's section
  there covers x in [6.5 + d_x, 9.5 + d_x] over y in [-17 + d_y, 15.5 + d_y], which holds
  all of y in [-11, 11]; as 6.5 + d_x < {x_face} <= x_max and 9.5 + d_x > x_min, some
  point of S is inside B. So every path needs |d| >= p_B somewhere.
- Loopholes, none of them lower p_B: turning the pentagon about its axis only widens it
  (m is the minimum over all directions, and it fits the 20 mm channel in any turn, its
  circumradius being 10); tilting widens the section; B jumping over the pentagon along
  the travel needs more than 30 mm; moving B along y cannot clear a shaft longer than the
  channel is wide; and offsets into the wall are what the upper bound uses.
- screw-A need not move: the path above never comes within 1.5 mm of it, with B at any
  offset.

{witness_text}
{witness}
""".format(truth=truth_table(s), radius=f6(robot_radius(s.robot_tris)), x_face=f6(x_face), side=f6(side),
           ny=f6(poly[3][1]), py=f6(poly[1][1]), wmin=f6(width_min), wmax=f6(width_max), gap=f6(gap),
           pb=f6(p_b), semantics=COMMON_SEMANTICS, witness_text=WITNESS_TEXT, witness=witness_tables(s))
    return s


# ---- slot-tab ----------------------------------------------------------------------------

def slot_tab():
    s = Scene('slot-tab')
    s.time_limit_s = 30
    w, half_len = 10.0, 40.0
    W, T, P = 10.5, 10.0, 65.0
    h = 2.5
    s.robot_name = 'peg'
    s.robot_tris, _ = box_solid([((-w, -w, -half_len), (w, w, half_len))])
    s.robot_convex = box_convex((-w, -w, -half_len), (w, w, half_len))
    tris, cells = box_solid([((-P, -P, -T / 2), (P, P, T / 2))], [((-W, -W, -T), (W, W, T))])
    s.parts.append(Part('plate', tris, [box_convex(*c) for c in cells]))
    s.parts.append(box_part('tab', (W - h, -W, -T / 2), (W, W, T / 2), play=3.0))
    s.start = ((0, 0, -60), (0, 0, 0))
    s.goal = ((0, 0, 60), (0, 0, 0))
    s.bounds = ((-15, -15, -70), (15, 15, 70))
    radius = robot_radius(s.robot_tris)
    assert P > 15 + radius + 2, 'the plate must reach beyond the bounds by the robot radius'
    g = 2 * W - 2 * w
    p = h - g
    s.truth = [('tab', True, p)]
    xb = -W + 0.1 + w
    s.witness = [(s.start[0], (0, 0, 0)), ((xb, 0, -60), (0, 0, 0)), ((xb, 0, 60), (0, 0, 0)),
                 (s.goal[0], (0, 0, 0))]
    s.offsets = {'tab': (p + 0.2, 0, 0)}
    s.binding = [('tab', (xb, 0, 0), (0, 0, 0), (1, 0, 0), p + 0.1)]
    s.cuts = [dict(part='tab', piece=0, z=0.0, minimal=p, x=(-0.6, 0.6), y=(-0.6, 0.6),
                   yaw_deg=0.0, yaw_spread=3.0, tilt_deg=5.0, samples=2000)]
    s.readme = """\
# slot-tab

A square peg goes through a square hole in a plate; a tab fixed in the hole intrudes from
one side. The tab must move by its intrusion minus the clearance: the peg is pushed against
the opposite side of the hole.

## Expected outcome

{truth}

`plate` is passive.

## Geometry (mm)

- `peg` (robot): the box [-10, 10]^2 x [-40, 40], reference point at its centre, bounding
  radius {radius}.
- `plate` (passive): [-65, 65]^2 x [-5, 5] with the square hole [-10.5, 10.5]^2 through it.
  It reaches 65 > 15 + {radius} (bounds plus the robot's radius) on every side, so no
  path goes around it.
- `tab` (active, play 3): the box x in [8, 10.5], y in [-10.5, 10.5], z in [-5, 5] against
  the hole's +x face: it intrudes h = 2.5 across the hole's whole width and thickness.
- start (0, 0, -60), goal (0, 0, 60), both at identity; bounds [-15, -15, -70] to
  [15, 15, 70].

## Derivation

{semantics}
The hole is 21 wide, the peg 20, so the clearance is g = 1; the minimal play of the tab is
p = h - g = 2.5 - 1 = {p}.

- Upper bound: push the peg against the hole's -x face (reference x down to -0.5) and
  translate it along z: its +x face is at x = 9.5, so the tab offset by p (plus any margin)
  along +x, into the plate, clears it at every pose.
- Lower bound: the reference point goes from z = -60 to z = 60, so some pose has it at
  z = 0. It is then within the bounds, |x|, |y| <= 15, so the peg's section by any plane
  z = c with |c| < 5 lies in the hole (the plate extends beyond the peg's reach). Take an
  offset d of the tab with |d| < p, and the plane z = d_z through the displaced tab. The
  peg contains the cylinder of radius 10 about its axis, whose plane section is an
  ellipse with semi-minor axis 10, so the peg's section contains a disc of radius 10;
  the disc lies in the hole, so its centre c has c_x >= -0.5 and |c_y| <= 0.5. The disc's
  diameter along x, [c_x - 10, c_x + 10] at y = c_y, meets the displaced tab's span
  [8 + d_x, 10.5 + d_x] (c_x + 10 >= 9.5 > 8 + d_x, c_x - 10 <= -9.5 < 10.5 + d_x) at a y
  the tab covers (|d_y| < 10). So every path needs |d| >= p somewhere, whatever the peg's
  rotation (turning it widens it; 45 deg would need 28.3 of the 21 mm hole).
- Loopholes, none of them lower p: the tab jumping over the peg along z needs more than
  40 mm; moving it along y cannot clear a tab as wide as the hole; offsets into the plate
  are what the upper bound uses.

{witness_text}
{witness}
""".format(truth=truth_table(s), radius=f6(radius), p=f6(p), semantics=COMMON_SEMANTICS,
           witness_text=WITNESS_TEXT, witness=witness_tables(s))
    return s


# ---- pins-k ------------------------------------------------------------------------------

PIN_SIDES = [((1, 0, 0), '+x'), ((-1, 0, 0), '-x'), ((0, 1, 0), '+y'), ((0, -1, 0), '-y')]


def pins(k):
    s = Scene('pins-%d' % k)
    s.time_limit_s = 30 + 15 * k
    w, half_len = 10.0, 30.0
    W, wall, t_pin, spacing, z_first = 11.0, 4.0, 4.0, 100.0, 100.0
    g = 2 * W - 2 * w
    s.robot_name = 'block'
    s.robot_tris, _ = box_solid([((-w, -w, -half_len), (w, w, half_len))])
    s.robot_convex = box_convex((-w, -w, -half_len), (w, w, half_len))
    z_pins = [z_first + spacing * i for i in range(k)]
    z_end = z_pins[-1] + 70.0
    tris, cells = box_solid([((-W - wall, -W - wall, -wall), (W + wall, W + wall, z_end))],
                            [((-W, -W, 0.0), (W, W, z_end + 1.0))])
    s.parts.append(Part('channel', tris, [box_convex(*c) for c in cells]))
    needs, rows, offsets, binding, cuts = [], [], {}, [], []
    waypoints = [((0, 0, 40.0), (0, 0, 0))]
    for i, z in enumerate(z_pins):
        need = 0.5 + 0.25 * i
        h = g + need
        n, side_name = PIN_SIDES[i % 4]
        a = 0 if n[0] else 1
        sgn = n[a]
        lo, hi = [-W, -W, z - t_pin / 2], [W, W, z + t_pin / 2]
        if sgn > 0:
            lo[a] = W - h
        else:
            hi[a] = -W + h
        name = 'pin-%d' % (i + 1)
        s.parts.append(box_part(name, tuple(lo), tuple(hi), play=3.0))
        needs.append((name, need))
        rows.append('| %s | %s | %s | %s | %s |' % (name, fnum(z), side_name, fnum(h), f6(need)))
        # the robot keeps to the opposite wall, 0.1 mm from it
        ref = [0.0, 0.0]
        ref[a] = -sgn * (g / 2 - 0.1)
        offsets[name] = scale(n, need + 0.2)
        waypoints.append(((ref[0], ref[1], waypoints[-1][0][2]), (0, 0, 0)))
        waypoints.append(((ref[0], ref[1], z + 50.0), (0, 0, 0)))
        binding.append((name, (ref[0], ref[1], z), (0, 0, 0), n, need + 0.1))
        cuts.append(dict(part=name, piece=0, z=z, minimal=need, x=(-1.05, 1.05), y=(-1.05, 1.05),
                         yaw_deg=0.0, yaw_spread=3.0, tilt_deg=2.0, samples=1500))
    goal_z = z_end + 40.0
    waypoints.append(((waypoints[-1][0][0], waypoints[-1][0][1], goal_z), (0, 0, 0)))
    waypoints.append(((0, 0, goal_z), (0, 0, 0)))
    s.start = ((0, 0, 40.0), (0, 0, 0))
    s.goal = ((0, 0, goal_z), (0, 0, 0))
    s.bounds = ((-3, -3, 30), (3, 3, goal_z + 10))
    s.truth = [(name, True, need) for name, need in needs]
    s.witness, s.offsets, s.binding = waypoints, offsets, binding
    # pins-8 checks only the first and last pins' cuts: the others repeat pins-4's.
    s.cuts = cuts if k < 8 else [cuts[0], cuts[-1]]
    pin_table = '\n'.join(['| pin | centre z | wall | intrusion h | minimal play |',
                           '| --- | --- | --- | --- | --- |'] + rows)
    s.readme = """\
# pins-{k}

{k} active pin{plural} along a closed square channel, each intruding from one wall so that
it needs a known displacement; the pins are far apart compared with the robot, so each
binds alone and the robot can keep to the wall opposite each pin in turn. The pins-k
scenes differ only in k and the channel's length (same cross-section, same robot).

## Expected outcome

{truth}

`channel` is passive. Every pin must move; pin i (1-based) needs 0.5 + 0.25 (i - 1) mm.

## Geometry (mm)

- `block` (robot): the box [-10, 10]^2 x [-30, 30], reference point at its centre,
  bounding radius {radius}.
- `channel` (passive): a square tube with the inner section [-11, 11]^2 and 4 mm walls,
  closed by a cap at z in [-4, 0] and open at z = {z_end}.
- pins (active, play 3 each): boxes 4 mm long in z, spanning the channel's whole width
  and standing on one wall, intruding h into the channel:

{pin_table}

- start (0, 0, 40) next to the cap, goal (0, 0, {goal_z}) beyond the open end, both at
  identity; bounds [-3, -3, 30] to [3, 3, {bz}].

## Derivation

{semantics}
The channel is 22 wide, the block 20, so the clearance is g = 2; a pin intruding h needs
h - g. Each pin is 96 mm of free channel from the next, longer than the 60 mm block, so the
block never reaches two pins at once: the pins are independent.

- Upper bound: before each pin, move the block against the wall opposite the pin
  (reference 1 mm off the axis) and translate it along z past the pin; the pin offset by
  h - g (plus a margin) towards its own wall clears it at every pose. Between pins the
  block has room to cross over to the next opposite wall.
- Lower bound, for each pin: the reference point goes from z = 40 to z = {goal_z} inside
  the closed channel, so some pose has it at the pin's centre z. Take an offset d of the
  pin with |d| < h - g and the plane z = z_pin + d_z through the displaced pin: the block's
  section there is a full cross-section in the channel and contains a disc of radius 10
  (the block contains the cylinder of radius 10 about its axis). The disc's centre is at
  least 10 from each wall, so its diameter across the pin's wall reaches within g of that
  wall, inside the pin's span, at a position across the channel the pin covers
  (|d| < 10). So the pin must move h - g, whatever the rotation (the block can hardly
  turn in the channel, and turning only widens it).
- Loopholes, none of them lower the bounds: a pin jumping over the block along z needs
  more than 30 mm; moving it sideways cannot clear a pin as wide as the channel; offsets
  into the wall are what the upper bound uses; other pins, kept at their play of 3, are
  never near the block while it passes this one.

{witness_text}
{witness}
""".format(k=k, plural='' if k == 1 else 's', truth=truth_table(s), radius=f6(robot_radius(s.robot_tris)),
           z_end=fnum(z_end), pin_table=pin_table, goal_z=fnum(goal_z), bz=fnum(goal_z + 10),
           semantics=COMMON_SEMANTICS, witness_text=WITNESS_TEXT, witness=witness_tables(s))
    return s


# ---- rotate-slot -------------------------------------------------------------------------

def rotate_slot():
    s = Scene('rotate-slot')
    s.time_limit_s = 60
    a, b, half_len = 20.0, 3.0, 30.0           # half sizes: 40 wide (x), 6 thick (y), 60 long (z)
    sx, sy, T, P = 4.0, 22.0, 10.0, 55.0        # slot half sizes, wall thickness, wall half size
    h = 3.0
    s.robot_name = 'plate'
    s.robot_tris, _ = box_solid([((-a, -b, -half_len), (a, b, half_len))])
    s.robot_convex = box_convex((-a, -b, -half_len), (a, b, half_len))
    tris, cells = box_solid([((-P, -P, -T / 2), (P, P, T / 2))], [((-sx, -sy, -T), (sx, sy, T))])
    s.parts.append(Part('wall', tris, [box_convex(*c) for c in cells]))
    s.parts.append(box_part('tab', (sx - h, -5.0, -T / 2), (sx, 5.0, T / 2), play=2.0))
    s.parts.append(box_part('clip', (6.0, -6.0, -T / 2 - 4), (14.0, 6.0, -T / 2), play=2.0))
    s.start = ((0, 0, -60), (0, 0, 0))
    s.goal = ((0, 0, 60), (0, 0, 0))
    s.bounds = ((-10, -10, -70), (10, 10, 70))
    radius = robot_radius(s.robot_tris)
    assert P > 10 + radius + 2, 'the wall must reach beyond the bounds by the robot radius'
    g = 2 * sx - 2 * b
    p = h - g
    # largest turn away from 90 deg at zero tilt: 2b cos(psi) + 2a sin(psi) = 2 sx
    alpha = math.atan2(2 * b, 2 * a)
    psi = math.asin(2 * sx / math.hypot(2 * a, 2 * b)) - alpha
    s.truth = [('clip', False, 0.0), ('tab', True, p)]
    xb = -sx + 0.1 + b
    turned = (0, 0, 90)
    s.witness = [(s.start[0], (0, 0, 0)), (s.start[0], turned), ((xb, 0, -60), turned), ((xb, 0, 60), turned),
                 (s.goal[0], turned), (s.goal[0], (0, 0, 0))]
    s.offsets = {'tab': (p + 0.2, 0, 0), 'clip': (0, 0, 0)}
    s.binding = [('tab', (xb, 0, 0), turned, (1, 0, 0), p + 0.1)]
    s.cuts = [dict(part='tab', piece=0, z=0.0, minimal=p, x=(-1.5, 1.5), y=(-2.5, 2.5),
                   yaw_deg=90.0, yaw_spread=4.0, tilt_deg=8.0, samples=2500)]
    s.turn = dict(z=0.0, max_dev_deg=math.degrees(psi), samples=4000)
    s.readme = """\
# rotate-slot

A flat plate (the robot) meets a narrow, tall slot with its wide side across the slot: it
must turn 90 deg about the travel axis (z) to pass, and turn back at the goal. A small tab
in the slot must move; a clip on the wall next to the slot need not.

## Expected outcome

{truth}

`wall` is passive. Rotation needed: while its reference point crosses the wall's
mid-plane the plate must be turned 90 deg about z from its start orientation (modulo
180 deg), to within {psi} deg at zero tilt (its 40 mm side within that angle of the slot's
long direction, y).

## Geometry (mm)

- `plate` (robot): the box [-20, 20] x [-3, 3] x [-30, 30] (40 wide, 6 thick, 60 long
  along the travel), reference point at its centre, bounding radius {radius}.
- `wall` (passive): [-55, 55]^2 x [-5, 5] with the slot x in [-4, 4], y in [-22, 22]
  through it. It reaches 55 > 10 + {radius} (bounds plus the robot's radius) on every
  side, so no path goes around it.
- `tab` (active, play 2): the box x in [1, 4], y in [-5, 5], z in [-5, 5] against the
  slot's +x face: it intrudes h = 3 over the middle 10 mm of the slot's height.
- `clip` (active, play 2): the box x in [6, 14], y in [-6, 6], z in [-9, -5] on the
  wall's start side, 2 mm beside the slot.
- start (0, 0, -60) and goal (0, 0, 60), both at identity (the 40 mm side along x, across
  the 8 mm slot); bounds [-10, -10, -70] to [10, 10, 70].

## Derivation

{semantics}
Rotation: the plate's section by the wall's mid-plane must fit the 8 x 44 slot. Its 60 mm
length cannot lie in the wall plane (60 > 44), and the 40 mm side cannot lie across the
slot; at zero tilt a turn psi away from 90 deg makes the section 6 cos psi + 40 sin psi
wide, at most 8 for psi <= {psi} deg (sin(psi + atan(6/40)) = 8 / sqrt(40^2 + 6^2)); tilting
only widens the section.

tab: turned, the plate is 6 thick in a slot 8 wide, so the clearance is g = 2 and the tab
needs p = h - g = {p}.

- Upper bound: turn the plate 90 deg before the wall, push it against the slot's -x face
  (reference x down to -1), translate it along z, and turn it back at the goal: its +x
  face is at x = 2, so the tab offset by p (plus any margin) along +x clears it.
- Lower bound: the reference point goes from z = -60 to z = 60, so some pose has it at
  z = 0, within the bounds, so the plate's section by any plane z = c with |c| < 5 lies in
  the slot. Take an offset d of the tab with |d| < p and the plane z = d_z. The plate
  contains the cylinders of radius 3 about the lines parallel to its long axis through
  its mid-plane, at up to 17 mm either side of its centre along its 40 mm side; their
  sections are ellipses with semi-minor axis 3, so the plate's section contains discs of
  radius 3 whose centres fill a segment of length at least 33 across the slot's height,
  within y in [-19, 19]. So there is such a disc centred at y = d_y, inside the displaced
  tab's height range. The disc lies in the slot, so its centre has c_x >= -1 and its
  diameter along x, [c_x - 3, c_x + 3], meets the tab's span [1 + d_x, 4 + d_x]
  (c_x + 3 >= 2 > 1 + d_x, c_x - 3 <= -2 < 4 + d_x). So every path needs |d| >= p.
- Loopholes, none of them lower p: the tab jumping over the plate along z needs more
  than 30 mm, moving it along y more than 13 mm; offsets into the wall are what the upper
  bound uses.
- clip need not move: the path above keeps 3.9 mm from it (it only reaches z = -9 and
  x >= 6 while the turned plate passes at x <= 2.1).

{witness_text}
{witness}
""".format(truth=truth_table(s), psi='%.2f' % math.degrees(psi), radius=f6(radius), p=f6(p),
           semantics=COMMON_SEMANTICS, witness_text=WITNESS_TEXT, witness=witness_tables(s))
    return s


def all_scenes():
    return [fig1_screws(), slot_tab()] + [pins(k) for k in (1, 2, 4, 8)] + [rotate_slot()]


def index_readme(scenes):
    rows = ['| scene | robot | active parts | must move (minimal play, mm) |', '| --- | --- | --- | --- |']
    for s in scenes:
        must = ', '.join('%s (%s)' % (n, f6(m)) for n, mm, m in s.truth if mm) or '-'
        rows.append('| [%s](%s/README.md) | %s | %d | %s |' % (s.name, s.name, s.robot_name, len(s.active()), must))
    return """\
# Bundled scenes

Generated by `python3 tools/generate_models.py models`; edit the generator, not these
files (tests/tools/models_test.cpp checks they match it byte for byte).
`python3 tools/generate_models.py --check` verifies each scene's ground truth numerically.
Each folder's README gives the geometry, the expected outcome (which active parts must
move and their minimal plays), its derivation, and a witness path. Units are mm.

{rows}

`fig1-screws` is the default demo scene.
""".format(rows='\n'.join(rows))


# ---------------------------------------------------------------- writing


def write_scenes(out_dir):
    scenes = all_scenes()
    files = {'README.md': index_readme(scenes)}
    for s in scenes:
        files[s.name + '/scene.yaml'] = scene_yaml(s)
        files[s.name + '/README.md'] = s.readme
        files[s.name + '/meshes/%s.stl' % s.robot_name] = stl_text(s.robot_name, s.robot_tris)
        for p in s.parts:
            files[s.name + '/meshes/%s.stl' % p.name] = stl_text(p.name, p.tris)
    for rel, text in sorted(files.items()):
        path = os.path.join(out_dir, *rel.split('/'))
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, 'w', encoding='utf-8', newline='\n') as f:
            f.write(text)
    return len(files)


# ---------------------------------------------------------------- --check


def robot_at(s, pos, q):
    return s.robot_convex.moved(quat_matrix(q), pos)


def free_of_passive(s, robot, margin=0.0):
    """True when the robot overlaps no passive cell by more than -margin (margin > 0 asks
    for at least that SAT gap)."""
    for p in s.passive():
        for c in p.pieces:
            if boxes_overlap(robot.lo, robot.hi, c.lo, c.hi, margin) and depth(c, robot) > -margin:
                return False
    return True


def part_depth(s, name, robot, offset, piece=None):
    pieces = s.part(name).pieces if piece is None else [s.part(name).pieces[piece]]
    worst = -float('inf')
    for c in pieces:
        c = c.translated(offset)
        if boxes_overlap(robot.lo, robot.hi, c.lo, c.hi, 1.0):
            worst = max(worst, depth(c, robot))
        else:
            worst = max(worst, -1.0)
    return worst


def check_witness(s):
    """The witness path is free of passive parts, and of active parts at their offsets, with
    at least 0.05 mm of SAT gap; offsets within minimal play + 0.2."""
    for name, must, minimal in s.truth:
        n = norm(s.offsets[name])
        assert (n <= minimal + 0.2 + 1e-9 and n >= minimal) if must else n == 0, (s.name, name, n)
    radius = robot_radius(s.robot_tris)
    samples = 0
    for (p0, r0), (p1, r1) in zip(s.witness, s.witness[1:]):
        q0, q1 = quat_rpy_deg(r0), quat_rpy_deg(r1)
        motion = norm(sub(p1, p0)) + radius * quat_angle(q0, q1)
        steps = max(1, int(math.ceil(motion / 0.25)))
        for i in range(steps + 1):
            t = i / steps
            robot = robot_at(s, add(p0, scale(sub(p1, p0), t)), quat_slerp(q0, q1, t))
            samples += 1
            assert free_of_passive(s, robot, margin=0.05), (s.name, 'witness hits a passive part', t, p0, p1)
            for p in s.active():
                d = part_depth(s, p.name, robot, s.offsets[p.name])
                assert d < -0.05, (s.name, 'witness hits', p.name, t, p0, p1, d)
    for part, pos, rpy, direction, needed in s.binding:
        robot = robot_at(s, pos, quat_rpy_deg(rpy))
        assert free_of_passive(s, robot, margin=0.05)
        d = part_depth(s, part, robot, (0, 0, 0))
        assert abs(d - needed) < 1e-6, (s.name, part, 'needed at the binding pose', d, needed)
    return samples


def random_rotation(rng, max_deg):
    while True:
        axis = (rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1))
        if 0.1 < norm(axis) <= 1:
            break
    return quat_axis_angle(axis, math.radians(rng.uniform(0, max_deg)))


def cut_pose(rng, cut):
    x = rng.uniform(*cut['x'])
    y = rng.uniform(*cut['y'])
    if cut.get('free_yaw'):
        yaw = rng.uniform(0, 360)
    else:
        yaw = cut['yaw_deg'] + rng.uniform(-cut['yaw_spread'], cut['yaw_spread'])
    q = quat_mul(random_rotation(rng, cut['tilt_deg']), quat_axis_angle((0, 0, 1), math.radians(yaw)))
    return (x, y, cut['z']), q


def check_lower_bound(s, cut, rng):
    """Poses with the reference point in the cut plane: random ones, then the best few
    improved by a shrinking random search; none may need less than the minimal play."""
    feasible = []
    for _ in range(cut['samples']):
        pos, q = cut_pose(rng, cut)
        robot = robot_at(s, pos, q)
        if free_of_passive(s, robot):
            feasible.append((part_depth(s, cut['part'], robot, (0, 0, 0), cut['piece']), pos, q))
    assert len(feasible) >= 50, (s.name, cut['part'], 'too few feasible cut poses', len(feasible))
    feasible.sort(key=lambda e: e[0])
    best = feasible[0][0]
    for d0, pos, q in feasible[:8]:
        step, step_deg = 0.3, 2.0
        for _ in range(150):
            p2 = (pos[0] + rng.uniform(-step, step), pos[1] + rng.uniform(-step, step), pos[2])
            q2 = quat_mul(random_rotation(rng, step_deg), q)
            robot = robot_at(s, p2, q2)
            if free_of_passive(s, robot):
                d = part_depth(s, cut['part'], robot, (0, 0, 0), cut['piece'])
                if d < d0:
                    d0, pos, q = d, p2, q2
                    continue
            step *= 0.97
            step_deg *= 0.97
        best = min(best, d0)
    assert best >= cut['minimal'] - 1e-9, (s.name, cut['part'], 'a cut pose needs less', best, cut['minimal'])
    assert best <= cut['minimal'] + 0.1, (s.name, cut['part'], 'the search never came near the bound', best)
    return len(feasible), best


def check_turn(s, rng):
    """rotate-slot: every free pose at the cut has the 40 mm side (local x) turned within
    the stated angle of y."""
    worst, count = 0.0, 0
    for i in range(s.turn['samples']):
        # half of the turns anywhere, half near 90 deg, where the free poses are
        yaw = rng.uniform(0, 180) if i % 2 else rng.uniform(84, 96)
        q = quat_mul(random_rotation(rng, 6.0), quat_axis_angle((0, 0, 1), math.radians(yaw)))
        pos = (rng.uniform(-1.5, 1.5), rng.uniform(-3, 3), s.turn['z'])
        if not free_of_passive(s, robot_at(s, pos, q)):
            continue
        count += 1
        side = rotate(quat_matrix(q), (1, 0, 0))
        dev = 90 - math.degrees(math.acos(min(1.0, abs(side[0]) / math.hypot(side[0], side[1]))))
        worst = max(worst, dev)
    assert count >= 20, ('rotate-slot: too few free poses at the cut', count)
    assert worst <= s.turn['max_dev_deg'] + 1e-6, ('rotate-slot: a free pose is turned less', worst)
    return count, worst


def check_start_goal(s):
    for pos, rpy in (s.start, s.goal):
        robot = robot_at(s, pos, quat_rpy_deg(rpy))
        assert free_of_passive(s, robot, margin=0.05), (s.name, 'start or goal touches a passive part')
        for p in s.active():
            assert part_depth(s, p.name, robot, (0, 0, 0)) < 0, (s.name, 'start or goal touches', p.name)
        for i in range(3):
            assert s.bounds[0][i] <= pos[i] <= s.bounds[1][i], (s.name, 'start or goal out of bounds')


def run_checks():
    rng = random.Random(1)
    for s in all_scenes():
        check_start_goal(s)
        samples = check_witness(s)
        print('%s: witness path free at %d poses' % (s.name, samples))
        for cut in s.cuts:
            n, best = check_lower_bound(s, cut, rng)
            print('%s: %s at the cut z = %s: %d free poses, least overlap depth %.6f >= minimal play %.6f'
                  % (s.name, cut['part'], fnum(cut['z']), n, best, cut['minimal']))
        if hasattr(s, 'turn'):
            n, worst = check_turn(s, rng)
            print('%s: %d free poses at the cut, turned at most %.3f deg from 90 (stated %.3f)'
                  % (s.name, n, worst, s.turn['max_dev_deg']))
        sys.stdout.flush()
    print('all checks passed')


def main(argv):
    if len(argv) == 2 and argv[1] == '--check':
        run_checks()
        return 0
    if len(argv) != 2 or argv[1].startswith('-'):
        sys.stderr.write(__doc__)
        return 2
    count = write_scenes(argv[1])
    print('wrote %d files under %s' % (count, argv[1]))
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
