#!/usr/bin/env python3
"""Writes the small test meshes of tests/core/scene/mesh_loader_test.cpp (run it from anywhere;
the files are committed, so tests never run it).

Every coordinate is a binary fraction, exact in float, so a loaded mesh can be compared
to the expected one exactly. The shared shape is an irregular octahedron (6 vertices,
8 triangles wound outwards); each format holds it, and the COLLADA file holds it behind
node transforms, a Z_UP axis and a <unit>, with file coordinates derived by hand in
octahedron.dae's comment and in OctahedronFileCoordinatesForDae below.
"""
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))

# The octahedron as it must load: apexes along +x, -x, +y, -y, +z, -z.
V = [
    (2.5, 0.25, 0.75),     # 0  +x
    (-1.5, 0.5, 0.25),     # 1  -x
    (0.5, 3.0, 0.5),       # 2  +y
    (0.25, -2.0, 1.0),     # 3  -y
    (0.75, 0.5, 4.0),      # 4  +z
    (0.125, 0.25, -3.5),   # 5  -z
]
# Outward winding (checked below with the signed volume about the centre).
F = [(0, 2, 4), (2, 1, 4), (1, 3, 4), (3, 0, 4), (2, 0, 5), (1, 2, 5), (3, 1, 5), (0, 3, 5)]


def sub(a, b): return tuple(x - y for x, y in zip(a, b))
def cross(a, b): return (a[1]*b[2]-a[2]*b[1], a[2]*b[0]-a[0]*b[2], a[0]*b[1]-a[1]*b[0])
def dot(a, b): return sum(x * y for x, y in zip(a, b))


centre = tuple(sum(v[i] for v in V) / len(V) for i in range(3))
for f in F:
    a, b, c = (V[i] for i in f)
    assert dot(cross(sub(b, a), sub(c, a)), sub(a, centre)) > 0, f


def fmt(x):
    return repr(float(x))


def write(name, text):
    with open(os.path.join(HERE, name), 'w', newline='\n') as out:
        out.write(text)


def write_bytes(name, data):
    with open(os.path.join(HERE, name), 'wb') as out:
        out.write(data)


def normal(f):
    a, b, c = (V[i] for i in f)
    return cross(sub(b, a), sub(c, a))


def coords(v):
    """A vertex as text: a tuple of numbers, or already a string such as "nan 0 0"."""
    return v if isinstance(v, str) else ' '.join(fmt(x) for x in v)


def ascii_stl(name, verts, faces):
    lines = ['solid ' + name]
    for f in faces:
        lines.append('  facet normal 0 0 0')
        lines.append('    outer loop')
        lines += ['      vertex ' + coords(verts[i]) for i in f]
        lines.append('    endloop')
        lines.append('  endfacet')
    lines.append('endsolid ' + name)
    return '\n'.join(lines) + '\n'


def binary_stl(tris, count=None):
    data = bytearray(b'nudge test mesh'.ljust(80, b' '))
    data += struct.pack('<I', len(tris) if count is None else count)
    for t in tris:
        data += struct.pack('<3f', 0.0, 0.0, 0.0)
        for p in t:
            data += struct.pack('<3f', *p)
        data += struct.pack('<H', 0)
    return bytes(data)


def obj(verts, faces):
    out = ['# nudge test mesh']
    out += ['v ' + coords(v) for v in verts]
    out += ['f ' + ' '.join(str(i + 1) for i in f) for f in faces]
    return '\n'.join(out) + '\n'


# --- the shared shape in every format -------------------------------------------------
write('octahedron_ascii.stl', ascii_stl('octahedron', V, F))
write_bytes('octahedron_binary.stl', binary_stl([[V[i] for i in f] for f in F]))
write('octahedron.obj', obj(V, F))
ply = ['ply', 'format ascii 1.0', 'comment nudge test mesh', 'element vertex 6',
       'property float x', 'property float y', 'property float z', 'element face 8',
       'property list uchar int vertex_indices', 'end_header']
ply += [' '.join(fmt(x) for x in v) for v in V]
ply += ['3 ' + ' '.join(str(i) for i in f) for f in F]
write('octahedron.ply', '\n'.join(ply) + '\n')


def OctahedronFileCoordinatesForDae(p):
    # Loaded = Zup(Translate(10, 20, 30) * 2 * Rz90 * file), with the unit undone:
    #   2 * Rz90 (x, y, z)       = (-2y, 2x, 2z)
    #   + (10, 20, 30)           = (10 - 2y, 20 + 2x, 30 + 2z)
    #   Z_UP -> Y_UP (X, Y, Z)   -> (X, Z, -Y) = (10 - 2y, 30 + 2z, -20 - 2x)
    # so a loaded point (a, b, c) comes from the file point
    #   x = (-20 - c) / 2,  y = (10 - a) / 2,  z = (b - 30) / 2.
    a, b, c = p
    return ((-20.0 - c) / 2, (10.0 - a) / 2, (b - 30.0) / 2)


def dae(positions, triangles, lines, unit, up_axis, nodes_open, nodes_close, comment):
    pos = ' '.join(fmt(x) for p in positions for x in p)
    tri_p = ' '.join(str(i) for f in triangles for i in f)
    line_p = ' '.join(str(i) for l in lines for i in l)
    lines_xml = ''
    if lines:
        lines_xml = f'''
        <lines count="{len(lines)}">
          <input semantic="VERTEX" source="#shape-vertices" offset="0"/>
          <p>{line_p}</p>
        </lines>'''
    return f'''<?xml version="1.0" encoding="utf-8"?>
<!-- {comment} -->
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset>
    <unit name="unit" meter="{unit}"/>
    <up_axis>{up_axis}</up_axis>
  </asset>
  <library_geometries>
    <geometry id="shape" name="shape">
      <mesh>
        <source id="shape-positions">
          <float_array id="shape-positions-array" count="{3 * len(positions)}">{pos}</float_array>
          <technique_common>
            <accessor source="#shape-positions-array" count="{len(positions)}" stride="3">
              <param name="X" type="float"/>
              <param name="Y" type="float"/>
              <param name="Z" type="float"/>
            </accessor>
          </technique_common>
        </source>
        <vertices id="shape-vertices">
          <input semantic="POSITION" source="#shape-positions"/>
        </vertices>
        <triangles count="{len(triangles)}">
          <input semantic="VERTEX" source="#shape-vertices" offset="0"/>
          <p>{tri_p}</p>
        </triangles>{lines_xml}
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene" name="scene">
{nodes_open}
            <instance_geometry url="#shape"/>
{nodes_close}
    </visual_scene>
  </library_visual_scenes>
  <scene>
    <instance_visual_scene url="#scene"/>
  </scene>
</COLLADA>
'''


write('octahedron.dae', dae(
    [OctahedronFileCoordinatesForDae(p) for p in V], F, [(0, 1), (1, 2)], '0.01', 'Z_UP',
    '''      <node id="outer" name="outer">
        <translate>10 20 30</translate>
        <node id="inner" name="inner">
          <matrix>0 -2 0 0 2 0 0 0 0 0 2 0 0 0 0 1</matrix>''',
    '''        </node>
      </node>''',
    'The octahedron of make_meshes.py behind node transforms, Z_UP and a centimetre unit: '
    'a loaded point (a, b, c) is the file point ((-20 - c) / 2, (10 - a) / 2, (b - 30) / 2).'))

write('unit_only.dae', dae(
    V, F, [], '0.0254', 'Y_UP',
    '''      <node id="only" name="only">''',
    '''      </node>''',
    'The octahedron of make_meshes.py, coordinates as they must load, in inches, Y_UP.'))

# A mirroring node transform (x -> -x): the loaded octahedron is the mirror image, still
# wound outwards.
write('mirrored.dae', dae(
    V, F, [], '1', 'Y_UP',
    '''      <node id="mirror" name="mirror">
        <matrix>-1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1</matrix>''',
    '''      </node>''',
    'The octahedron of make_meshes.py mirrored by its node: x becomes -x.'))

# Ten nested nodes scaling by 1e35 each: finite in the file, 1e350 (infinite in double)
# once the transforms are applied.
write('nested_overflow.dae', dae(
    V, F, [], '1', 'Y_UP',
    '\n'.join(f'      <node id="n{i}" name="n{i}"><scale>1e35 1e35 1e35</scale>' for i in range(10)),
    '\n'.join('      </node>' for _ in range(10)),
    'The octahedron of make_meshes.py scaled by 1e350 through ten nested nodes.'))

# --- cleaning -----------------------------------------------------------------------
# A quad (one polygon face, area 2) that assimp triangulates.
write('quad.obj', '# one planar quad of area 2\nv 0 0 0\nv 2 0 0\nv 2 1 0\nv 0 1 0\nf 1 2 3 4\n')

# Two good triangles (one a thin sliver, kept) and three degenerate ones.
write('degenerate.obj', '''# 2 good triangles, 3 degenerate ones
v 0 0 0
v 1 0 0
v 0 1 0
v 1 2 3
v 2 4 6
v 1 0 0
v 2 0.000001 0
# good
f 1 2 3
# repeated vertex index
f 1 1 2
# repeated position (vertices 2 and 6 are equal)
f 2 6 3
# exactly collinear corners: (0,0,0), (1,2,3), (2,4,6)
f 1 4 5
# a sliver 1e-6 high over a base of 2: relative area 2.5e-7, kept
f 1 2 7
''')

# The octahedron, then every face again reversed (as SketchUp exports), then two faces a
# third time with their first winding.
dup_faces = F + [(f[0], f[2], f[1]) for f in F] + [F[0], (F[3][1], F[3][2], F[3][0])]
write('duplicates.obj', obj(V, dup_faces))

# Vertices 1 and 4 differ only in the sign of zero: they are one vertex.
write('signed_zero.obj', '''# two triangles sharing the origin, once written as -0
v 0 0 0
v 1 0 0
v 0 1 0
v -0 0 -0
v -1 0 0
f 1 2 3
f 4 3 5
''')

# --- solids of several shells -----------------------------------------------------------
def box_triangles(lo, hi):
    """An axis-aligned box as 12 corner triples wound outwards; each face is split along
    the diagonal through its smallest corner, so two boxes sharing a face split it alike."""
    tris = []
    for axis in range(3):
        u, v = [a for a in range(3) if a != axis]
        for side, outward in ((lo[axis], -1), (hi[axis], 1)):
            quad = []
            for cu, cv in ((0, 0), (1, 0), (1, 1), (0, 1)):
                p = [0.0, 0.0, 0.0]
                p[axis] = side
                p[u] = (lo[u], hi[u])[cu]
                p[v] = (lo[v], hi[v])[cv]
                quad.append(tuple(p))
            for a, b, c in ((0, 1, 2), (0, 2, 3)):
                t = (quad[a], quad[b], quad[c])
                if cross(sub(t[1], t[0]), sub(t[2], t[0]))[axis] * outward < 0:
                    t = (t[0], t[2], t[1])
                tris.append(t)
    return tris


# Three unit boxes in an L, written one after another as exporters write a multi-body part:
# a at the origin, b beside it along +x, c along +y. a shares a face with b and one with
# c, so those two faces appear once with each winding.
write_bytes('touching_boxes.stl', binary_stl(box_triangles((0, 0, 0), (1, 1, 1)) +
                                             box_triangles((1, 0, 0), (2, 1, 1)) +
                                             box_triangles((0, 1, 0), (1, 2, 1))))

# A closed unit box and an open square sheet across it at z = 0.5 (no vertex shared): one
# solid and one surface in one file.
box_sheet = box_triangles((0, 0, 0), (1, 1, 1)) + [
    ((-1, -1, 0.5), (2, -1, 0.5), (2, 2, 0.5)), ((-1, -1, 0.5), (2, 2, 0.5), (-1, 2, 0.5))]
write_bytes('box_and_sheet.stl', binary_stl(box_sheet))

# --- errors -------------------------------------------------------------------------
write('nan_ascii.stl', ascii_stl('nan', [V[0], V[1], 'nan 0 0', V[3]],
                                 [(0, 1, 3), (0, 2, 3)]))
write('nan.obj', obj([V[0], V[1], 'nan 0.5 0.5', V[3]], [(0, 1, 3), (0, 2, 3)]))
write('inf.obj', obj([V[0], V[1], '0.5 inf 0.5', V[3]], [(0, 1, 3), (0, 2, 3)]))
write_bytes('nan_binary.stl', binary_stl([[V[0], V[1], V[2]], [V[0], (float('nan'), 0.0, 0.0), V[3]]]))
write('empty.stl', '')
# 300 bytes of deterministic noise (no "solid" header, no consistent facet count).
state = 12345
noise = bytearray()
for _ in range(300):
    state = (1103515245 * state + 12345) % 2**31
    noise.append((state >> 16) & 0xFF)
write_bytes('garbage.stl', bytes(noise))
# A binary STL whose header promises 8 facets but that holds 5.
write_bytes('truncated.stl', binary_stl([[V[i] for i in f] for f in F[:5]], count=8))
write('no_faces.obj', '# vertices and no face\nv 0 0 0\nv 1 0 0\nv 0 1 0\n')
write('lines_only.obj', '# a polyline and no face\nv 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2 3\n')
