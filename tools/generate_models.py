#!/usr/bin/env python3
"""Writes nudge's bundled scenes (models/), each with its ground truth.

Usage:
  python3 tools/generate_models.py OUTPUT_DIR   writes every scene into OUTPUT_DIR/<scene>/
  python3 tools/generate_models.py --check [SCENE...]
                                                verifies every scene's ground truth numerically
                                                (or the named scenes')

The committed copy is models/ (OUTPUT_DIR=models); tests/tools/models_test.cpp runs this
script and checks that it reproduces models/ byte for byte. Python 3 standard library only;
the output depends on nothing but this file.

Each scene folder holds scene.yaml (format 1, ../shared/SCENE-FORMAT.md), meshes/*.stl,
README.md (ground truth, derivation, and a witness path that achieves it) and witness.csv
(the witness path in path.csv's format, core/path/path_csv.h). Meshes are ASCII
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
and in rotate-slot and key-turn, no pose at the cut has the robot turned less than stated.
The cut is a plane z = const, or x = const where a part stands in a leg along x.
"""

import math
import os
import random
import sys
import textwrap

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
`witness.csv` next to this README is the same path in nudge's `path.csv` format (one row
per step, every active part at its witness offset), which tools and tests can load.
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


# ---- search-needed scenes: shared pieces --------------------------------------------------

CUBE = 10.0       # half side of the block robot of channel-bends and decoys-16
CHANNEL = 10.5    # half width of their square channels: 1 mm of clearance across


def cube_robot(s):
    s.robot_name = 'block'
    s.robot_tris, _ = box_solid([((-CUBE, -CUBE, -CUBE), (CUBE, CUBE, CUBE))])
    s.robot_convex = box_convex((-CUBE, -CUBE, -CUBE), (CUBE, CUBE, CUBE))


def wall_part(name, axis, sign, wall_at, h, centre, half, play):
    """A box standing on the wall at coordinate wall_at of axis `axis`, whose inside is on
    the -sign side, intruding h into the channel; elsewhere centre +- half."""
    lo = [centre[i] - half[i] for i in range(3)]
    hi = [centre[i] + half[i] for i in range(3)]
    if sign > 0:
        lo[axis], hi[axis] = wall_at - h, wall_at
    else:
        lo[axis], hi[axis] = wall_at, wall_at + h
    return box_part(name, tuple(lo), tuple(hi), play)


CUBE_BALL = """\
The block contains the ball of radius 10 about its centre, whatever its rotation, so its
section by any plane through its centre contains a disc of radius 10 about the centre; a
disc of radius 10 inside a 21 x 21 square has its centre within 0.5 of the square's centre
along both axes. So wherever the block's centre crosses a pin's mid-plane inside a leg, the
block covers the whole segment from the centre to within 10 of each wall, that is to within
g = 1 of each wall, in that plane.
"""


def cube_pin_bullet(name, p, upper, crossing, plane, leg, wall, h):
    """The derivation of a pin across a channel of the cube robot, as one wrapped bullet."""
    text = ('%s, p = h - g = %s. Upper bound: %s Lower bound: %s, so the centre crosses the '
            'plane %s inside %s, whose section there is a 21 x 21 square walled all round. Take an offset d of the pin with |d| < p: '
            'the pin is 4 thick across the plane and p < 2, so the displaced pin still meets the plane, '
            'over the whole width of the channel (|d| < 10.5 along it), with its face more than '
            'h - p = 1 from its wall (h = %s). The disc in that plane reaches to within 1 of the %s '
            'wall beside its centre, where the pin is: the block touches it. So every path needs '
            '|d| >= p there.' % (name, f6(p), upper, crossing, plane, leg, fnum(h), wall))
    return textwrap.fill(text, width=90, initial_indent='- ', subsequent_indent='  ')


# ---- channel-bends -----------------------------------------------------------------------

def channel_bends():
    s = Scene('channel-bends')
    s.time_limit_s = 30
    W, wall, ZB, XC = CHANNEL, 5.0, 80.0, 100.0
    g = 2 * W - 2 * CUBE
    cube_robot(s)
    legs = [((-W, -W, 0.0), (W, W, ZB + W)),                  # A: up from the dead end
            ((-W, -W, ZB - W), (XC + W, W, ZB + W)),          # B: across
            ((XC - W, -W, -wall - 1), (XC + W, W, ZB + W))]   # C: down and out
    outer = ((-W - wall, -W - wall, -wall), (XC + W + wall, W + wall, ZB + W + wall))
    tris, cells = box_solid([outer], legs)
    s.parts.append(Part('manifold', tris, [box_convex(*c) for c in cells]))
    h1, h2, h3, h4 = 1.5, 1.75, 0.6, 0.6
    p1, p2 = h1 - g, h2 - g
    s.parts.append(wall_part('pin-1', 0, 1, W, h1, (0, 0, 45), (0, W, 2), 2.0))
    s.parts.append(wall_part('pin-2', 2, 1, ZB + W, h2, (50, 0, 0), (2, W, 0), 2.0))
    s.parts.append(wall_part('pin-3', 2, -1, ZB - W, h3, (78, 0, 0), (2, 4, 0), 2.0))
    s.parts.append(wall_part('pin-4', 0, -1, XC - W, h4, (0, 0, 30), (0, W, 2), 2.0))
    s.start = ((0, 0, 12.0), (0, 0, 0))
    s.goal = ((XC, 0, -40.0), (0, 0, 0))
    s.bounds = ((-15, -15, -50), (XC + 15, 15, 85))
    s.truth = [('pin-1', True, p1), ('pin-2', True, p2), ('pin-3', False, 0.0), ('pin-4', False, 0.0)]
    xa = -(g / 2 - 0.1)           # against A's -x wall, 0.1 mm off it
    zb = ZB - (g / 2 - 0.1)       # against B's floor
    zb_up = ZB + (g / 2 - 0.3)    # 0.2 mm under B's ceiling, 0.2 mm over pin-3
    xc = XC + (g / 2 - 0.2)       # 0.2 mm from C's +x wall, 0.2 mm from pin-4
    s.witness = [(s.start[0], (0, 0, 0)), ((xa, 0, 12), (0, 0, 0)), ((xa, 0, zb), (0, 0, 0)),
                 ((63, 0, zb), (0, 0, 0)), ((64, 0, zb_up), (0, 0, 0)), ((xc, 0, zb_up), (0, 0, 0)),
                 ((xc, 0, -40), (0, 0, 0)), (s.goal[0], (0, 0, 0))]
    s.offsets = {'pin-1': (p1 + 0.2, 0, 0), 'pin-2': (0, 0, p2 + 0.2), 'pin-3': (0, 0, 0), 'pin-4': (0, 0, 0)}
    s.binding = [('pin-1', (xa, 0, 45), (0, 0, 0), (1, 0, 0), p1 + 0.1),
                 ('pin-2', (50, 0, zb), (0, 0, 0), (0, 0, 1), p2 + 0.1)]
    s.cuts = [dict(part='pin-1', piece=0, z=45.0, minimal=p1, x=(-0.6, 0.6), y=(-0.6, 0.6),
                   yaw_deg=0.0, yaw_spread=3.0, tilt_deg=2.0, samples=1500),
              dict(part='pin-2', piece=0, axis=0, at=50.0, minimal=p2, u=(-0.6, 0.6), v=(ZB - 0.6, ZB + 0.6),
                   yaw_deg=0.0, yaw_spread=3.0, tilt_deg=2.0, samples=1500)]
    s.readme = """\
# channel-bends

A block (the robot) sits at the dead end of a square channel bored through a manifold: up
from the dead end (leg A), across (leg B), and down to the exit (leg C), two bends. The
goal is below the exit, beside the start: the straight line between them runs through
the manifold, so no straight push solves the scene. Four pins stand in the legs: two of
them must move, two are decoys that a path through the middle of the channel would touch
but that no path needs to move.

## Expected outcome

{truth}

`manifold` is passive. pin-3 and pin-4 intrude less than the clearance: never needed.

## Geometry (mm)

- `block` (robot): the cube [-10, 10]^3, reference point at its centre, bounding radius
  {radius}.
- `manifold` (passive): the box [-15.5, 115.5] x [-15.5, 15.5] x [-5, 95.5] with the
  channel of square section 21 x 21 (half width 10.5) inside it: leg A, x, y in
  [-10.5, 10.5], z from the dead end at 0 up to 90.5; leg B, y in [-10.5, 10.5], z in
  [69.5, 90.5], x from -10.5 to 110.5; leg C, x in [89.5, 110.5], y in [-10.5, 10.5], from
  z = 90.5 down through the bottom face z = -5. Nothing else is open: every path leaves
  through C's exit.
- pins (active, play 2 each), boxes standing on a wall:

| pin | leg | wall | where | intrusion h | across the channel |
| --- | --- | --- | --- | --- | --- |
| pin-1 | A | +x (x = 10.5) | z in [43, 47] | {h1} | whole width (y) |
| pin-2 | B | ceiling (z = 90.5) | x in [48, 52] | {h2} | whole width (y) |
| pin-3 | B | floor (z = 69.5) | x in [76, 80] | {h3} | y in [-4, 4] |
| pin-4 | C | -x (x = 89.5) | z in [28, 32] | {h4} | whole width (y) |

- start (0, 0, 12) at the dead end, goal (100, 0, -40) below the exit, both at identity;
  bounds [-15, -15, -50] to [115, 15, 85].

## Derivation

{semantics}
The channel is 21 wide, the block 20: the clearance is g = 1 across every leg. The block
turns each bend by translation alone (a cube fits the 21 x 21 x 21 junction).

{ball}

{b1}
{b2}
- pin-3 and pin-4 are not needed: each intrudes 0.6 < g, and the witness path passes
  them 0.2 mm away with both at zero offset. A path down the middle of a leg (0.5 mm from
  every wall) touches them; so does one that stays on B's floor, as the least
  displacement of pin-2 invites, beyond pin-2.
- Loopholes, none of them lower the bounds: turning the block only widens its section
  (the ball argument holds for every rotation); a pin jumping over the block needs more
  than 10 mm, moving it sideways cannot clear a pin as wide as the channel; offsets into
  the wall are what the upper bounds use; pin-1 and pin-2 are more than 20 mm along the
  path from the other pins and from the bends, so the witness passes each on its own.

{witness_text}
{witness}
""".format(truth=truth_table(s), radius=f6(robot_radius(s.robot_tris)),
           h1=fnum(h1), h2=fnum(h2), h3=fnum(h3), h4=fnum(h4), p1=f6(p1), p2=f6(p2), semantics=COMMON_SEMANTICS,
           ball=CUBE_BALL.strip(),
           b1=cube_pin_bullet('pin-1', p1, 'the witness below keeps the block against A\'s -x wall (reference '
                              'x = -0.4) past pin-1; the pin offset by p plus 0.1 mm along +x clears it.',
                              'the centre starts below pin-1 in leg A, which only opens upwards', 'z = 45',
                              'leg A', '+x', h1),
           b2=cube_pin_bullet('pin-2', p2, 'along B the block keeps to the floor (reference z = 79.6) past '
                              'pin-2; the pin offset by p plus 0.1 mm upwards clears it.',
                              'the centre starts in leg A (x within 0.5 of 0) and reaches leg C (x within 0.5 '
                              'of 100) only along leg B', 'x = 50', 'leg B', 'ceiling', h2),
           witness_text=WITNESS_TEXT, witness=witness_tables(s))
    return s


# ---- key-turn ----------------------------------------------------------------------------

def key_turn():
    s = Scene('key-turn')
    s.time_limit_s = 30
    a, b, half_len = 10.0, 1.5, 20.0          # key half sizes: 20 wide (x), 3 thick (y), 40 long (z)
    C, z_top, T = 10.5, 42.0, 6.0              # chamber half width and height, top wall thickness
    sx, sy = 2.0, 10.5                         # slot half sizes
    h = 1.6
    s.robot_name = 'key'
    s.robot_tris, _ = box_solid([((-a, -b, -half_len), (a, b, half_len))])
    s.robot_convex = box_convex((-a, -b, -half_len), (a, b, half_len))
    outer = ((-C - 5, -C - 5, -5.0), (C + 5, C + 5, z_top + T))
    tris, cells = box_solid([outer], [((-C, -C, 0.0), (C, C, z_top)), ((-sx, -sy, z_top), (sx, sy, z_top + T + 1))])
    s.parts.append(Part('housing', tris, [box_convex(*c) for c in cells]))
    s.parts.append(box_part('tab', (sx - h, -4.0, z_top), (sx, 4.0, z_top + T), play=1.5))
    s.parts.append(box_part('detent', (7.4, 7.4, 16.0), (C, C, 26.0), play=1.0))
    s.start = ((0, 0, 21.0), (0, 0, 0))
    s.goal = ((0, 0, 80.0), (0, 0, 0))
    s.bounds = ((-8, -8, 15), (8, 8, 90))
    zm = z_top + T / 2
    g = 2 * sx - 2 * b
    p = h - g
    alpha = math.atan2(2 * b, 2 * a)
    psi = math.asin(2 * sx / math.hypot(2 * a, 2 * b)) - alpha
    corner = math.hypot(a, b)
    s.truth = [('tab', True, p), ('detent', False, 0.0)]
    xb = -sx + 0.1 + b
    turned = (0, 0, 90)
    s.witness = [(s.start[0], (0, 0, 0)), (s.start[0], turned), ((xb, 0, 21), turned), ((xb, 0, 80), turned),
                 (s.goal[0], turned), (s.goal[0], (0, 0, 0))]
    s.offsets = {'tab': (p + 0.2, 0, 0), 'detent': (0, 0, 0)}
    s.binding = [('tab', (xb, 0, zm), turned, (1, 0, 0), p + 0.1)]
    s.cuts = [dict(part='tab', piece=0, z=zm, minimal=p, x=(-0.6, 0.6), y=(-0.6, 0.6),
                   yaw_deg=90.0, yaw_spread=3.0, tilt_deg=4.0, samples=2500)]
    s.turn = dict(z=zm, max_dev_deg=math.degrees(psi), samples=4000, x=(-0.6, 0.6), y=(-0.6, 0.6))
    s.readme = """\
# key-turn

A flat key (the robot) lies in a closed chamber with its wide side across the only exit,
a slot in the chamber's ceiling: it must turn 90 deg about its long axis inside the
chamber, where it just has room to, and leave through the slot turned. A tab in the slot
must move; a detent in a corner of the chamber, which a turn off the chamber's axis
sweeps over, need not.

## Expected outcome

{truth}

`housing` is passive. Rotation needed: while its reference point crosses the slot's
mid-plane z = {zm} the key is turned 90 deg about z from its start orientation (modulo
180 deg), to within {psi} deg at zero tilt. Moved straight up, the key hits the ceiling.

## Geometry (mm)

- `key` (robot): the box [-10, 10] x [-1.5, 1.5] x [-20, 20] (20 wide, 3 thick, 40 long),
  reference point at its centre, bounding radius {radius}.
- `housing` (passive): the box [-15.5, 15.5]^2 x [-5, 48] around the closed chamber
  [-10.5, 10.5]^2 x [0, 42]; the ceiling, z in [42, 48], has the slot x in [-2, 2],
  y in [-10.5, 10.5] through it, the only opening.
- `tab` (active, play 1.5): the box x in [0.4, 2], y in [-4, 4], z in [42, 48] on the
  slot's +x face: it intrudes h = 1.6 over the middle 8 mm of the slot's length, through
  the ceiling's whole thickness.
- `detent` (active, play 1): the box x, y in [7.4, 10.5], z in [16, 26] in the chamber's
  (+x, +y) corner.
- start (0, 0, 21) in the chamber (the key 1 mm off its floor and ceiling), goal (0, 0, 80)
  above the housing, both at identity (the 20 mm side along x, across the 4 mm slot);
  bounds [-8, -8, 15] to [8, 8, 90].

## Derivation

{semantics}
Room to turn: turned by phi about z at the chamber's axis the key's section is the
20 x 3 rectangle turned by phi, whose corners are {corner} from the axis: inside the
21 x 21 chamber (0.388 mm to spare at phi = 8.53 deg) at every phi, and more than
0.35 mm from the detent, whose nearest edge is 10.465 from the axis.

Rotation: at heights in [42, 48] only the slot is free within the bounds, so while the
reference point is at z = {zm} the key's part in the ceiling lies in the slot. Its 40 mm
length cannot lie in the ceiling's plane (the slot's diagonal is 21.4), and at zero tilt
a turn psi away from 90 deg makes the section 3 cos psi + 20 sin psi wide, at most 4 for
psi <= {psi} deg (sin(psi + atan(3/20)) = 4 / sqrt(20^2 + 3^2)).

tab: turned, the key is 3 thick in a slot 4 wide, so g = 1 and p = h - g = {p}.

- Upper bound: turn the key 90 deg at the chamber's centre, push it against the slot's
  -x face (reference x = -0.4, its +x face at 1.1), raise it through the slot and turn it
  back above; the tab offset by p plus 0.1 mm along +x clears it.
- Lower bound, for every rotation: the reference point goes from z = 21 to z = 80 and at
  z = {zm} it is in the slot (within the bounds, the only free space at that height);
  every point of the key at a height in [42, 48] is joined to it by a segment of the key
  within those heights, so the key's part there lies in the slot. The key contains the
  ball of radius 1.5 about each point m of its mid-plane rectangle shrunk by 1.5 (M,
  17 x 37 about the centre); the plane z = {zm} meets M in a chord through the centre
  (M cannot lie in the plane: 17 x 37 does not fit the slot) whose halves are at least
  8.5 long, and every point m of the chord carries a disc of radius 1.5 inside the slot,
  so m_x is in [-0.5, 0.5] and m_y in [-9, 9]. The chord therefore runs nearly along y
  (|e_x| <= 1/17 for its direction e) and covers y in [-7.97, 7.97]. Take an offset d of
  the tab with |d| < p: the displaced tab still meets the plane (it spans the ceiling's
  thickness, |d_z| < 3), and at m on the chord with m_y = d_y the disc reaches
  x >= m_x + 1.5 >= 1 > 0.4 + d_x, and x <= -1 < 2 + d_x: the key touches the tab. So
  every path needs |d| >= p.
- Loopholes, none of them lower p: the tab jumping over the key along z needs more than
  20 mm, moving it along y more than 14 mm; offsets into the housing are what the upper
  bound uses.
- detent need not move: the path above turns the key on the chamber's axis, 0.35 mm from
  it, and never comes nearer. A turn with the key's centre 0.4 mm towards the detent's
  corner touches it.

{witness_text}
{witness}
""".format(truth=truth_table(s), zm=fnum(zm), psi='%.2f' % math.degrees(psi),
           radius=f6(robot_radius(s.robot_tris)), corner='%.3f' % corner, p=f6(p), semantics=COMMON_SEMANTICS,
           witness_text=WITNESS_TEXT, witness=witness_tables(s))
    return s


# ---- decoys-16 ---------------------------------------------------------------------------

def decoys_16():
    s = Scene('decoys-16')
    s.time_limit_s = 30
    W, wall, ZB, XC, YD, ZT = CHANNEL, 5.0, 80.0, 100.0, 100.0, 160.0
    g = 2 * W - 2 * CUBE
    cube_robot(s)
    legs = [((-W, -W, 0.0), (W, W, ZB + W)),                             # A: up from the dead end
            ((-W, -W, ZB - W), (XC + W, W, ZB + W)),                     # B: along +x
            ((XC - W, -W, ZB - W), (XC + W, YD + W, ZB + W)),            # C: along +y
            ((XC - W, YD - W, ZB - W), (XC + W, YD + W, ZT + 1))]        # D: up and out
    outer = ((-W - wall, -W - wall, -wall), (XC + W + wall, YD + W + wall, ZT))
    tris, cells = box_solid([outer], legs)
    s.parts.append(Part('manifold', tris, [box_convex(*c) for c in cells]))
    # (leg, wall text, axis, sign, wall coordinate, h, centre, half extents); two are pins
    # across the whole channel, the others studs 6 mm wide.
    rows = [('A', '+x', 0, 1, W, 0.6, (0, 0, 32), (0, 3, 2)),
            ('A', '+y', 1, 1, W, 0.7, (0, 0, 32), (3, 0, 2)),
            ('A', '-x', 0, -1, -W, 0.55, (0, 0, 62), (0, 3, 2)),
            ('A/B bend', 'ceiling', 2, 1, ZB + W, 0.6, (0, 0, 0), (3, 3, 0)),
            ('B', '-y', 1, -1, -W, 0.6, (24, 0, ZB), (2, 0, 3)),
            ('B', '+y', 1, 1, W, 1.5, (50, 0, ZB), (2, 0, W)),
            ('B', 'floor', 2, -1, ZB - W, 0.7, (50, 0, 0), (3, 3, 0)),
            ('B', 'ceiling', 2, 1, ZB + W, 0.65, (78, 0, 0), (2, 3, 0)),
            ('B/C bend', '+x', 0, 1, XC + W, 0.6, (0, 0, ZB), (0, 3, 3)),
            ('C', '+x', 0, 1, XC + W, 0.7, (0, 30, ZB), (0, 2, 3)),
            ('C', 'floor', 2, -1, ZB - W, 0.6, (XC, 30, 0), (3, 2, 0)),
            ('C', '-x', 0, -1, XC - W, 0.7, (0, 66, ZB), (0, 2, 3)),
            ('C', 'ceiling', 2, 1, ZB + W, 0.55, (XC, 66, 0), (3, 2, 0)),
            ('C/D bend', 'floor', 2, -1, ZB - W, 0.6, (XC, YD, 0), (3, 3, 0)),
            ('D', '-x', 0, -1, XC - W, 1.75, (0, YD, 125), (0, W, 2)),
            ('D', '+y', 1, 1, YD + W, 0.8, (XC, 0, 125), (3, 0, 2))]
    table = ['| part | leg | wall | box | intrusion h | minimal play |', '| --- | --- | --- | --- | --- | --- |']
    for i, (leg, wall_name, axis, sign, at, h, centre, half) in enumerate(rows):
        name = 'stud-%02d' % (i + 1)
        part = wall_part(name, axis, sign, at, h, centre, half, 2.0)
        s.parts.append(part)
        lo, hi = part.pieces[0].lo, part.pieces[0].hi
        box = ' x '.join('[%s, %s]' % (fnum(lo[k]), fnum(hi[k])) for k in range(3))
        s.truth.append((name, h > g, h - g if h > g else 0.0))
        table.append('| %s | %s | %s | %s | %s | %s |' % (name, leg, wall_name, box, fnum(h),
                                                          f6(h - g) if h > g else 'not needed'))
    needed = [(n, m) for n, must, m in s.truth if must]
    assert len(needed) == 2
    (n6, p6), (n15, p15) = needed
    s.start = ((0, 0, 12.0), (0, 0, 0))
    s.goal = ((XC, YD, 190.0), (0, 0, 0))
    s.bounds = ((-15, -15, 5), (XC + 15, YD + 15, 195))
    O = (0, 0, 0)
    path = [(0, 0, 12), (-0.3, -0.4, 12), (-0.3, -0.4, 47), (0.3, -0.4, 47), (0.3, -0.4, 79.7),
            (0.3, 0.3, 79.7), (20, 0.3, 79.7), (21, 0.3, 80.4), (37, 0.3, 80.4), (37.5, -0.4, 80.4),
            (64, -0.4, 80.4), (65, -0.4, 79.6), (99.6, -0.4, 79.6), (99.6, -0.4, 80.3), (99.6, 43, 80.3),
            (100.4, 48, 79.75), (100.4, 80, 79.75), (100.4, 82, 80.3), (100.4, 99.6, 80.3),
            (100.4, 99.6, 190), (XC, YD, 190)]
    s.witness = [(p, O) for p in path]
    s.offsets = {n: (0, 0, 0) for n, _, _ in s.truth}
    s.offsets[n6] = (0, p6 + 0.2, 0)
    s.offsets[n15] = (-(p15 + 0.2), 0, 0)
    s.binding = [(n6, (50, -0.4, 80.4), O, (0, 1, 0), p6 + 0.1),
                 (n15, (100.4, 99.6, 125), O, (-1, 0, 0), p15 + 0.1)]
    s.cuts = [dict(part=n6, piece=0, axis=0, at=50.0, minimal=p6, u=(-0.6, 0.6), v=(ZB - 0.6, ZB + 0.6),
                   yaw_deg=0.0, yaw_spread=3.0, tilt_deg=2.0, samples=1500),
              dict(part=n15, piece=0, z=125.0, minimal=p15, x=(XC - 0.6, XC + 0.6), y=(YD - 0.6, YD + 0.6),
                   yaw_deg=0.0, yaw_spread=3.0, tilt_deg=2.0, samples=1500)]
    s.readme = """\
# decoys-16

The block of channel-bends in a longer channel with three bends in three directions (up,
along +x, along +y, up again and out) and 16 active parts along it, of which exactly 2
must move: two pins across the whole channel. The other 14 are studs that each intrude
more than half the clearance, so that a path down the middle of the channel touches every
one of them, but less than the whole clearance, and placed so that one path clears them
all. The straight line from start to goal runs through the manifold.

## Expected outcome

{truth}

`manifold` is passive.

## Geometry (mm)

- `block` (robot): the cube [-10, 10]^3, reference point at its centre, bounding radius
  {radius}.
- `manifold` (passive): the box [-15.5, 115.5]^2 x [-5, 160] with a channel of square
  section 21 x 21 inside it: leg A, x, y in [-10.5, 10.5], z from the dead end at 0 up to
  90.5; leg B, y in [-10.5, 10.5], z in [69.5, 90.5], x from -10.5 to 110.5; leg C, x in
  [89.5, 110.5], z in [69.5, 90.5], y from -10.5 to 110.5; leg D, x, y in [89.5, 110.5],
  from z = 69.5 up through the top face z = 160. Nothing else is open.
- the 16 active parts (play 2 each), in the order the path meets them:

{table}

- start (0, 0, 12) at the dead end, goal (100, 100, 190) above the exit, both at identity;
  bounds [-15, -15, 5] to [115, 115, 195].

## Derivation

{semantics}
The clearance is g = 1 across every leg, as in channel-bends, and the block turns each
bend by translation alone.

{ball}

{b6}
{b15}
- The 14 studs are not needed: each intrudes h < g = 1, and the witness path passes every
  one of them at least 0.2 mm away with all of them at zero offset. Where two studs
  stand at the same place along a leg they are on perpendicular walls, which the block
  avoids at once by moving along two axes; studs on opposite walls are more than the
  block's 20 mm apart along the path, with room between them to cross over. Each
  intrudes more than g / 2 = 0.5: a path down the middle of the channel touches it.
- Loopholes, none of them lower the bounds: turning the block only widens its section;
  a pin jumping over the block needs more than 10 mm, moving it sideways cannot clear a
  pin as wide as the channel; offsets into the wall are what the upper bounds use.

{witness_text}
{witness}
""".format(truth=truth_table(s), radius=f6(robot_radius(s.robot_tris)),
           table='\n'.join(table), semantics=COMMON_SEMANTICS, ball=CUBE_BALL.strip(), n6=n6, p6=f6(p6),
           
           b6=cube_pin_bullet(n6, p6, 'the witness keeps the block 0.1 mm from B\'s -y wall past it.',
                              'the centre starts in leg A (x within 0.5 of 0) and reaches leg C (x within 0.5 '
                              'of 100) only along leg B', 'x = 50', 'leg B', '+y', 1.5),
           b15=cube_pin_bullet(n15, p15, 'the witness keeps the block 0.1 mm from D\'s +x wall past it.',
                               'the centre leaves the channel only up leg D, from z = 80 to above its top '
                               'at 160', 'z = 125', 'leg D', '-x', 1.75),
           witness_text=WITNESS_TEXT, witness=witness_tables(s))
    return s


# ---- bugtrap-flap ------------------------------------------------------------------------

def bugtrap_flap():
    s = Scene('bugtrap-flap')
    s.time_limit_s = 30
    a, half_len = 5.0, 15.0                  # the robot: 10 x 10 x 30
    Cv, Ht, T = 30.0, 90.0, 5.0              # cavity half width and height, wall thickness
    ti, to, zm = 5.5, 8.5, 40.0              # tube inner and outer half widths, its mouth's height
    zf, h = 70.0, 5.5                        # the flap's height and intrusion
    s.robot_name = 'bug'
    s.robot_tris, _ = box_solid([((-a, -a, -half_len), (a, a, half_len))])
    s.robot_convex = box_convex((-a, -a, -half_len), (a, a, half_len))
    outer = ((-Cv - T, -Cv - T, -T), (Cv + T, Cv + T, Ht + T))
    cavity = [((-Cv, -Cv, 0.0), (Cv, Cv, zm)),
              ((-Cv, -Cv, zm), (-to, Cv, Ht)), ((to, -Cv, zm), (Cv, Cv, Ht)),
              ((-to, -Cv, zm), (to, -to, Ht)), ((-to, to, zm), (to, Cv, Ht)),
              ((-ti, -ti, zm), (ti, ti, Ht + T + 1))]
    tris, cells = box_solid([outer], cavity)
    s.parts.append(Part('trap', tris, [box_convex(*c) for c in cells]))
    s.parts.append(box_part('flap', (ti - h, -ti, zf - 1), (ti, ti, zf + 1), play=6.0))
    s.start = ((-19, 0, 70.0), (0, 0, 0))
    s.goal = ((0, 0, 125.0), (0, 0, 0))
    s.bounds = ((-25, -25, 15), (25, 25, 130))
    p = (2 * a - ti) - (ti - h)              # against the -x wall the robot's +x face is at 4.5, the flap's at 0
    s.truth = [('flap', True, p)]
    xb = -ti + 0.1 + a
    s.witness = [(s.start[0], (0, 0, 0)), ((-19, 0, 20), (0, 0, 0)), ((xb, 0, 20), (0, 0, 0)),
                 ((xb, 0, 125), (0, 0, 0)), (s.goal[0], (0, 0, 0))]
    s.offsets = {'flap': (p + 0.2, 0, 0)}
    s.binding = [('flap', (xb, 0, zf), (0, 0, 0), (1, 0, 0), p + 0.1)]
    s.cuts = [dict(part='flap', piece=0, z=zf, minimal=p, x=(-0.6, 0.6), y=(-0.6, 0.6),
                   yaw_deg=0.0, yaw_spread=3.0, tilt_deg=2.0, samples=1500)]
    radius = robot_radius(s.robot_tris)
    s.readme = """\
# bugtrap-flap

A bug trap: a closed box whose only exit is a narrow square tube that reaches down into
the box from its lid, like the neck of a lobster pot. The robot (a 10 x 10 x 30 bar)
stands in the box beside the tube; to leave, it must first go down, away from the goal,
below the tube's mouth, line up with it and climb the tube, with 0.5 mm to spare on
each side. Halfway up, an active flap closes half of the tube and must move. The
straight line from start to goal runs through the lid.

## Expected outcome

{truth}

`trap` is passive.

## Geometry (mm)

- `bug` (robot): the box [-5, 5]^2 x [-15, 15], reference point at its centre, bounding
  radius {radius}.
- `trap` (passive): the box [-35, 35]^2 x [-5, 95] around the cavity [-30, 30]^2 x [0, 90]
  (5 mm walls, lid z in [90, 95]); the tube, outer section [-8.5, 8.5]^2 (3 mm walls),
  hangs from the lid down to its mouth at z = 40 and is open at both ends: its inside,
  [-5.5, 5.5]^2 from z = 40 up through the lid, is the only way out.
- `flap` (active, play 6): the plate x in [0, 5.5], y in [-5.5, 5.5], z in [69, 71] on
  the tube's +x wall: it closes the +x half of the tube.
- start (-19, 0, 70) beside the tube (the bar upright, 5 mm under the lid), goal
  (0, 0, 125) above the tube, both at identity; bounds [-25, -25, 15] to [25, 25, 130].

## Derivation

{semantics}
The tube is 11 wide, the bar 10 thick: 0.5 mm of clearance on each side. Standing, the
bar's centre can be at most 25 high to be clear below the mouth (z = 40), and the cavity
leaves it 15 to 25 there; the cavity is 60 wide, so the bar can also turn in it.

flap: the bar against the tube's -x wall has its +x face at x = 4.5, the flap's face is
at x = 0, so p = {p}.

- Upper bound: the witness takes the bar straight down beside the tube to z = 20, under
  the mouth, across to reference x = -0.4 and up the tube and out; the flap offset by
  p plus 0.1 mm along +x (into the tube's wall) clears it.
- Lower bound, for every path and rotation. Let X be the inside of the tube,
  [-5.5, 5.5]^2 x [40, 95]; at heights in [90, 95] (the lid) X is the only free space
  within the bounds (|x|, |y| <= 25 < 35).
  The reference point starts outside X and ends above the lid: the first time it is at
  z = 92.5 it is in X, and it entered X last before then through the mouth (not through
  the top, being lower all the while); so it passed z = 70 inside X. Then every point of
  the bar is within {radius} of it, at a height in [40, 95], and joined to it by a
  segment of the bar within those heights, which cannot cross the tube's walls: the
  whole bar is in X. Its width along x, 10 |v_x| + 10 |w_x| + 30 |u_x| (u its long axis,
  v, w the others), is at most 11, and so along y: |u_x|, |u_y| <= 11/30 and
  |u_z| >= 0.855. The bar contains the ball of radius 5 about every point c + t u,
  |t| <= 10, of its axis. Take an offset d of the flap with |d| < p: the plane
  z = 70 + d_z through the displaced flap meets the axis at |t| <= 4.5 / 0.855 < 10, at
  a point m whose disc of radius 5 in that plane lies in the tube, so m_x, m_y are in
  [-0.5, 0.5]. The disc reaches x >= m_x + 5 >= 4.5 > d_x and x <= -4.5 < 5.5 + d_x, at
  y = m_y, which the displaced flap covers (|d_y| < 4.5): the bar touches the flap. So
  every path needs |d| >= p.
- Loopholes, none of them lower p: the flap jumping over the bar along z needs more than
  15 mm, moving it along y more than 10.5 mm; offsets into the tube's wall are what the
  upper bound uses.

{witness_text}
{witness}
""".format(truth=truth_table(s), radius=f6(radius), p=f6(p),
           semantics=COMMON_SEMANTICS, witness_text=WITNESS_TEXT, witness=witness_tables(s))
    return s


def all_scenes():
    return ([fig1_screws(), slot_tab()] + [pins(k) for k in (1, 2, 4, 8)] + [rotate_slot()] +
            [channel_bends(), key_turn(), decoys_16(), bugtrap_flap()])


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
move and their minimal plays), its derivation, and a witness path, which witness.csv
holds in path.csv's format. Units are mm.

{rows}

`fig1-screws` is the default demo scene. channel-bends, key-turn, decoys-16 and
bugtrap-flap need a search: the straight line from start to goal runs through material.
The decoys among their active parts (parts no path needs to move) stand where a careless
path touches them.
""".format(rows='\n'.join(rows))


# ---------------------------------------------------------------- writing


def qnum(v):
    """A quaternion component: 12 decimals, shortest text ('0.707106781187', '1')."""
    t = ('%.12f' % v).rstrip('0').rstrip('.')
    return '0' if t in ('', '-0') else t


def witness_csv(scene):
    """The witness path in path.csv's format (core/path/path_csv.h): index, position,
    rotation quaternion (w, x, y, z), then each active part's offset, in scene order."""
    active = scene.active()
    header = ['index', 'x', 'y', 'z', 'qw', 'qx', 'qy', 'qz']
    for p in active:
        header += [p.name + '.dx', p.name + '.dy', p.name + '.dz']
    rows = [','.join(header)]
    for i, (pos, rpy) in enumerate(scene.witness):
        q = quat_rpy_deg(rpy)
        if q[0] < 0:
            q = tuple(-c for c in q)
        fields = [str(i)] + [fnum(v) for v in pos] + [qnum(c) for c in q]
        for p in active:
            fields += [fnum(v) for v in scene.offsets[p.name]]
        rows.append(','.join(fields))
    return '\n'.join(rows) + '\n'


def write_scenes(out_dir):
    scenes = all_scenes()
    files = {'README.md': index_readme(scenes)}
    for s in scenes:
        files[s.name + '/scene.yaml'] = scene_yaml(s)
        files[s.name + '/README.md'] = s.readme
        files[s.name + '/witness.csv'] = witness_csv(s)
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
    """A pose with the reference point in the cut plane: coordinate `axis` (default z) at
    cut['at'] (or cut['z']), the other two drawn from cut['x'] and cut['y'] (axis z) or
    from cut['u'] and cut['v'] (the next axes after `axis`, cyclically)."""
    axis = cut.get('axis', 2)
    if axis != 2:
        pos = [0.0, 0.0, 0.0]
        pos[axis] = cut['at']
        pos[(axis + 1) % 3] = rng.uniform(*cut['u'])
        pos[(axis + 2) % 3] = rng.uniform(*cut['v'])
        yaw = cut['yaw_deg'] + rng.uniform(-cut['yaw_spread'], cut['yaw_spread'])
        q = quat_mul(random_rotation(rng, cut['tilt_deg']), quat_axis_angle((0, 0, 1), math.radians(yaw)))
        return tuple(pos), q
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
        axis = cut.get('axis', 2)
        for _ in range(150):
            p2 = tuple(pos[i] if i == axis else pos[i] + rng.uniform(-step, step) for i in range(3))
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
    """rotate-slot and key-turn: every free pose at the cut has the robot's wide side (local
    x) turned within the stated angle of y."""
    worst, count = 0.0, 0
    for i in range(s.turn['samples']):
        # half of the turns anywhere, half near 90 deg, where the free poses are
        yaw = rng.uniform(0, 180) if i % 2 else rng.uniform(84, 96)
        q = quat_mul(random_rotation(rng, 6.0), quat_axis_angle((0, 0, 1), math.radians(yaw)))
        pos = (rng.uniform(*s.turn.get('x', (-1.5, 1.5))), rng.uniform(*s.turn.get('y', (-3, 3))), s.turn['z'])
        if not free_of_passive(s, robot_at(s, pos, q)):
            continue
        count += 1
        side = rotate(quat_matrix(q), (1, 0, 0))
        dev = 90 - math.degrees(math.acos(min(1.0, abs(side[0]) / math.hypot(side[0], side[1]))))
        worst = max(worst, dev)
    assert count >= 20, (s.name, 'too few free poses at the cut', count)
    assert worst <= s.turn['max_dev_deg'] + 1e-6, (s.name, 'a free pose is turned less', worst)
    return count, worst


def check_start_goal(s):
    for pos, rpy in (s.start, s.goal):
        robot = robot_at(s, pos, quat_rpy_deg(rpy))
        assert free_of_passive(s, robot, margin=0.05), (s.name, 'start or goal touches a passive part')
        for p in s.active():
            assert part_depth(s, p.name, robot, (0, 0, 0)) < 0, (s.name, 'start or goal touches', p.name)
        for i in range(3):
            assert s.bounds[0][i] <= pos[i] <= s.bounds[1][i], (s.name, 'start or goal out of bounds')


def run_checks(names=()):
    """Checks every scene, or those named; each draws from its own RNG seeded by its name,
    so a scene's check is the same whichever others run."""
    scenes = all_scenes()
    unknown = sorted(set(names) - {s.name for s in scenes})
    if unknown:
        sys.stderr.write('generate_models.py --check: no scene %s (scenes: %s)\n'
                         % (', '.join(unknown), ', '.join(s.name for s in scenes)))
        return 2
    for s in scenes:
        if names and s.name not in names:
            continue
        rng = random.Random(s.name)
        check_start_goal(s)
        samples = check_witness(s)
        print('%s: witness path free at %d poses; at its %d binding poses each part needs minimal play + 0.1 '
              '(to 1e-6)' % (s.name, samples, len(s.binding)))
        for cut in s.cuts:
            n, best = check_lower_bound(s, cut, rng)
            plane = '%s = %s' % ('xyz'[cut.get('axis', 2)], fnum(cut.get('at', cut.get('z'))))
            print('%s: %s at the cut %s: %d free poses, least overlap depth %.6f >= minimal play %.6f'
                  % (s.name, cut['part'], plane, n, best, cut['minimal']))
        if hasattr(s, 'turn'):
            n, worst = check_turn(s, rng)
            print('%s: %d free poses at the cut, turned at most %.3f deg from 90 (stated %.3f)'
                  % (s.name, n, worst, s.turn['max_dev_deg']))
        sys.stdout.flush()
    print('all checks passed')
    return 0


def main(argv):
    if len(argv) >= 2 and argv[1] == '--check':
        return run_checks(argv[2:])
    if len(argv) != 2 or argv[1].startswith('-'):
        sys.stderr.write(__doc__)
        return 2
    count = write_scenes(argv[1])
    print('wrote %d files under %s' % (count, argv[1]))
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
