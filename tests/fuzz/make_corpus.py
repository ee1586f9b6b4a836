#!/usr/bin/env python3
"""Writes the fuzz targets' seed corpora (tests/fuzz/corpus/<target>/): small valid and
nearly valid inputs generated here, never copied from elsewhere. Scenes and .cfg files
reference box.obj / box.stl, which the fuzz targets put next to them (fuzz_support.h).
Run from anywhere: python3 tests/fuzz/make_corpus.py"""
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
CORPUS = os.path.join(HERE, "corpus")

V = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]
F = [(1, 3, 2), (1, 4, 3), (5, 6, 7), (5, 7, 8), (1, 2, 6), (1, 6, 5),
     (2, 3, 7), (2, 7, 6), (3, 4, 8), (3, 8, 7), (4, 1, 5), (4, 5, 8)]


def write(target, name, data):
    folder = os.path.join(CORPUS, target)
    os.makedirs(folder, exist_ok=True)
    mode = "wb" if isinstance(data, bytes) else "w"
    with open(os.path.join(folder, name), mode) as f:
        f.write(data)


def scenes():
    base = """format: 1
name: fuzz
units: mm
robot:
  name: peg
  mesh: box.obj
  start:
    position: [0, 0, -5]
    rotation: {rpy_deg: [0, 0, 0]}
  goal:
    position: [0, 0, 5]
parts:
  - name: frame
    mesh: box.stl
    pose: {position: [3, 0, 0]}
  - name: tab
    mesh: [box.obj, box.stl]
    play: 0.5
bounds:
  min: [-10, -10, -10]
  max: [10, 10, 10]
planner:
  time_limit_s: 1
  seed: 1
"""
    write("scene_file_fuzz", "full.yaml", base)
    write("scene_file_fuzz", "quaternion.yaml", base.replace(
        "rotation: {rpy_deg: [0, 0, 0]}", "rotation: {quaternion: [1, 0, 0, 0]}"))
    write("scene_file_fuzz", "axis_angle.yaml", base.replace(
        "rotation: {rpy_deg: [0, 0, 0]}", "rotation: {axis_angle: {axis: [0, 0, 1], angle_deg: 30}}"))
    write("scene_file_fuzz", "minimal.yaml", """format: 1
units: m
robot: {name: r, mesh: box.obj, start: {position: [0, 0, 0]}, goal: {position: [1, 1, 1]}}
parts: [{name: p, mesh: box.stl, pose: {position: [5, 5, 5]}}]
""")
    write("scene_file_fuzz", "flow_and_anchors.yaml", """format: 1
units: in
robot: &r {name: r, mesh: box.obj, start: {}, goal: {position: [0, 0, 2]}}
parts:
  - {name: a, mesh: box.obj, play: 1e-3}
  - {name: b, mesh: box.obj, pose: {position: [0.5, -.5, 1e1], rotation: {quaternion: [0, 0, 0, 1]}}}
""")
    write("scene_file_fuzz", "bad_types.yaml", "format: one\nunits: [mm]\nrobot: 3\nparts: {}\n")
    # The ranges of core/scene/input_ranges.h: numbers at and beyond their edges, and what yaml-cpp
    # cannot read as it is (CR-only line ends, nesting deeper than the reader's limit).
    write("scene_file_fuzz", "range_edges.yaml", base.replace("play: 0.5", "play: 1e-400").replace(
        "position: [0, 0, 5]", "position: [0, 1.7e9, 1e200]").replace(
        "  seed: 1", "  seed: 18446744073709551615\n  threads: 256\n  obstacle_weight: 1e9\n"
        "  resolution: 1e30\n  max_nodes: 18446744073709551616"))
    write("scene_file_fuzz", "scale_edges.yaml", base.replace(
        "    play: 0.5", "    play: 0.5\n    scale: [1e-6, -1e6, 25.4]").replace(
        "rotation: {rpy_deg: [0, 0, 0]}", "rotation: {rpy_deg: [1e6, -1e-310, 0]}"))
    write("scene_file_fuzz", "cr_line_ends.yaml", base.replace("\n", "\r"))
    write("scene_file_fuzz", "nested_deep.yaml", "format: 1\nunits: mm\nrobot: " + "[" * 150 + "]" * 150 +
          "\nparts:\n" + "- " * 120 + "x\n")
    write("scene_file_fuzz", "empty.yaml", "")


def cfgs():
    base = """[problem]
name = fuzz
robot = box.obj
world = box.stl
start.x = 0
start.y = 0
start.z = -5
start.theta = 0
start.axis.x = 0
start.axis.y = 0
start.axis.z = 1
goal.x = 0
goal.y = 0
goal.z = 5
goal.theta = 1.5707963267948966
goal.axis.x = 1
goal.axis.y = 0
goal.axis.z = 0
volume.min.x = -10
volume.min.y = -10
volume.min.z = -10
volume.max.x = 10
volume.max.y = 10
volume.max.z = 10
"""
    write("ompl_cfg_fuzz", "full.cfg", base)
    write("ompl_cfg_fuzz", "sections.cfg", "# comment\n[benchmark]\ntime_limit=5\n" + base +
          "sampler = obstacle_based # trailing\n[planner]\nrrt=\n")
    write("ompl_cfg_fuzz", "range_edges.cfg", base.replace("start.z = -5", "start.z = -5e300").replace(
        "goal.theta = 1.5707963267948966", "goal.theta = 2e4").replace("goal.axis.x = 1", "goal.axis.x = 1e200"))
    write("ompl_cfg_fuzz", "cr_line_ends.cfg", base.replace("\n", "\r"))
    write("ompl_cfg_fuzz", "broken.cfg", "[problem\nrobot box.obj\n=\n[problem]\nstart.x = 1e999\n")


def meshes():
    obj = "".join("v %g %g %g\n" % v for v in V) + "".join("f %d %d %d\n" % f for f in F)
    write("mesh_loader_fuzz", "cube.obj", obj)
    write("mesh_loader_fuzz", "quads.obj", "o q\n" + "".join("v %g %g %g\n" % v for v in V) +
          "vn 0 0 1\nvt 0 0\nf 1/1/1 2/1/1 3/1/1 4/1/1\nf -1 -2 -3\nl 1 2\np 3\ng g\nusemtl m\n")
    ascii_stl = "solid c\n"
    binary = b"\0" * 80 + struct.pack("<I", len(F))
    for f in F:
        ascii_stl += " facet normal 0 0 0\n  outer loop\n"
        for i in f:
            ascii_stl += "   vertex %g %g %g\n" % V[i - 1]
        ascii_stl += "  endloop\n endfacet\n"
        binary += struct.pack("<3f", 0, 0, 0)
        for i in f:
            binary += struct.pack("<3f", *V[i - 1])
        binary += struct.pack("<H", 0)
    ascii_stl += "endsolid c\n"
    write("mesh_loader_fuzz", "cube_ascii.stl", ascii_stl)
    write("mesh_loader_fuzz", "cube_binary.stl", binary)
    ply = ("ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\n"
           "property float z\nelement face 12\nproperty list uchar int vertex_indices\nend_header\n")
    ply += "".join("%g %g %g\n" % v for v in V) + "".join("3 %d %d %d\n" % tuple(i - 1 for i in f) for f in F)
    write("mesh_loader_fuzz", "cube_ascii.ply", ply)
    bply = ("ply\nformat binary_little_endian 1.0\nelement vertex 8\nproperty float x\n"
            "property float y\nproperty float z\nelement face 12\n"
            "property list uchar int vertex_indices\nend_header\n").encode()
    for v in V:
        bply += struct.pack("<3f", *v)
    for f in F:
        bply += struct.pack("<B3i", 3, *(i - 1 for i in f))
    write("mesh_loader_fuzz", "cube_binary.ply", bply)
    off = "OFF\n8 12 0\n" + "".join("%g %g %g\n" % v for v in V) + \
        "".join("3 %d %d %d\n" % tuple(i - 1 for i in f) for f in F)
    write("mesh_loader_fuzz", "cube.off", off)
    # Two cubes sharing the face x = 1, each splitting it along the other diagonal.
    shifted = [(x + 1, y, z) for (x, y, z) in V]
    write("mesh_loader_fuzz", "touching_cubes.obj",
          "".join("v %g %g %g\n" % v for v in V + shifted) +
          "".join("f %d %d %d\n" % f for f in F) +
          "".join("f %d %d %d\n" % tuple(i + 8 for i in f) for f in F))
    write("mesh_loader_fuzz", "quad.off", "OFF\n# a quad\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n")
    # Damaged files the raw-file checks refuse (core/scene/mesh_file_checks.h; the bad-input
    # corpus has them as cases): a start for the fuzzer inside those checks.
    facet_lines = ascii_stl.split("\n")
    write("mesh_loader_fuzz", "damaged_facet_of_four.stl",
          "\n".join(facet_lines[:6] + ["   vertex 0.5 0.5 0.5"] + facet_lines[6:]))
    write("mesh_loader_fuzz", "damaged_no_endsolid.stl", ascii_stl.replace("endsolid c\n", ""))
    write("mesh_loader_fuzz", "damaged_binary_size.stl", binary[:-25])
    write("mesh_loader_fuzz", "damaged_index_past_count.off", off.replace("3 0 2 1\n", "3 0 2 9\n", 1))
    write("mesh_loader_fuzz", "damaged_face_of_ten.off",
          off.replace("8 12 0", "8 13 0") + "10 0 1 2 3 4 5 6 7 0 1\n")
    write("mesh_loader_fuzz", "damaged_list_count.ply", ply.replace("\n3 0 2 1\n", "\n255 0 2 1\n", 1))
    write("mesh_loader_fuzz", "damaged_four_billion.ply",
          ply.replace("element vertex 8", "element vertex 4000000000"))
    write("mesh_loader_fuzz", "damaged_binary_count.ply",
          bply[:bply.index(b"end_header\n") + 11 + 96] + b"\xff" + bply[bply.index(b"end_header\n") + 12 + 96:])


if __name__ == "__main__":
    import shutil
    shutil.rmtree(CORPUS, ignore_errors=True)
    scenes()
    cfgs()
    meshes()
