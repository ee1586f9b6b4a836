#!/usr/bin/env python3
"""Writes the bad-input corpus that tests/tools/bad_input_test.cpp runs `nudge` on.

Each case is a folder tests/data/bad/<case>/ holding the input files and case.txt:

    # one line saying what is wrong
    run: check {dir}/scene.yaml            (one or more: arguments after `nudge`)
    run: plan {dir}/scene.yaml -o {out}
    exit: 2                                 (every run must exit with this code)
    message: {dir}/scene.yaml:7: parts[1].play:   (one or more: every run's output must
                                                    contain each)
    requires: study                         (optional: a subcommand that must exist)

{dir} is the case folder, {out} an output folder (the test checks it is not created, and
that an existing one is left byte for byte as it was), {meshes} the shared valid meshes in
_meshes/, {models} the repo's models/. The messages name the file, and the line, key or
part where there is one. Run: python3 tests/data/bad/make_cases.py (rewrites every case).
"""
import os
import shutil
import struct

HERE = os.path.dirname(os.path.abspath(__file__))

V = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]
F = [(1, 3, 2), (1, 4, 3), (5, 6, 7), (5, 7, 8), (1, 2, 6), (1, 6, 5),
     (2, 3, 7), (2, 7, 6), (3, 4, 8), (3, 8, 7), (4, 1, 5), (4, 5, 8)]


def box_obj(scale=1.0):
    return ("".join("v %r %r %r\n" % tuple(c * scale for c in v) for v in V) +
            "".join("f %d %d %d\n" % f for f in F))


def box_binary_stl(triangles=None, declared=None):
    tris = F if triangles is None else triangles
    data = b"nudge test cube".ljust(80, b" ") + struct.pack("<I", len(tris) if declared is None else declared)
    for f in tris:
        data += struct.pack("<3f", 0, 0, 0)
        for i in f:
            data += struct.pack("<3f", *V[i - 1])
        data += struct.pack("<H", 0)
    return data


# A valid scene: a unit-cube peg passes between a passive frame cube and an active tab.
SCENE = """format: 1
name: bad-input-base
units: mm
robot:
  name: peg
  mesh: ../_meshes/box.obj
  start:
    position: [0, 0, -5]
    rotation: {rpy_deg: [0, 0, 0]}
  goal:
    position: [0, 0, 5]
parts:
  - name: frame
    mesh: ../_meshes/box.stl
    pose: {position: [3, 0, 0]}
  - name: tab
    mesh: ../_meshes/box.obj
    pose: {position: [-3, 0, 0]}
    play: 0.5
bounds:
  min: [-10, -10, -10]
  max: [10, 10, 10]
planner:
  time_limit_s: 1
  seed: 1
"""

CFG = """[problem]
name = bad-cfg
robot = ../_meshes/box.obj
world = ../_meshes/box.stl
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
goal.theta = 0
goal.axis.x = 0
goal.axis.y = 0
goal.axis.z = 1
volume.min.x = -10
volume.min.y = -10
volume.min.z = -10
volume.max.x = 10
volume.max.y = 10
volume.max.z = 10
"""

CASES = []


class Symlink:
    """A case file that is a symbolic link to `target` (git stores it as one)."""

    def __init__(self, target):
        self.target = target


def case(name, what, files, runs, message, exit_code=2, requires=None):
    CASES.append((name, what, files, runs, message, exit_code, requires))


def scene_runs(file="scene.yaml", extra=""):
    return ["check {dir}/%s%s" % (file, extra), "plan {dir}/%s%s -o {out}" % (file, extra)]


def edit(old, new, count=1):
    assert SCENE.count(old) >= 1, old
    return SCENE.replace(old, new, count)


def scene_case(name, what, text, message, **kw):
    case(name, what, {"scene.yaml": text}, scene_runs(), message, **kw)


# --- the scene file: YAML syntax -------------------------------------------------------
scene_case("yaml_unclosed_list", "a flow list that never closes",
           edit("position: [0, 0, -5]", "position: [0, 0, -5"), "{dir}/scene.yaml:")
scene_case("yaml_tab_indent", "a tab used for indentation",
           edit("  name: peg\n", "\tname: peg\n"), "{dir}/scene.yaml:")
scene_case("yaml_bad_indent", "a key indented deeper than its siblings",
           edit("  mesh: ../_meshes/box.obj\n  start:", "  mesh: ../_meshes/box.obj\n    start:"),
           "{dir}/scene.yaml:")
scene_case("yaml_duplicate_key", "the same key twice in one map",
           edit("units: mm\n", "units: mm\nunits: cm\n"), "{dir}/scene.yaml:4: units:")
scene_case("yaml_empty_file", "an empty file", "", "{dir}/scene.yaml")
scene_case("yaml_list_at_top", "a list where the scene map belongs", "- format: 1\n- units: mm\n",
           "{dir}/scene.yaml:1:")
case("yaml_binary_garbage", "random bytes in a .yaml file",
     {"scene.yaml": bytes((i * 151 + 7) % 256 for i in range(600))}, scene_runs(),
     "{dir}/scene.yaml")
# yaml-cpp reads an unclosed double-quoted string to the end of the file (the whole rest
# of the scene becomes the name), so the keys that follow go missing: the message says
# which value swallowed them.
scene_case("yaml_unterminated_string", "a quoted string that never ends",
           edit("name: bad-input-base", 'name: "bad-input-base'),
           'is a closing quote missing?')

# --- the scene file: missing, unknown and mistyped keys -------------------------------
scene_case("format_missing", "no format key", edit("format: 1\n", ""), "{dir}/scene.yaml:1: format:")
scene_case("format_capitalised", "the format key written Format", edit("format: 1", "Format: 1"),
           '{dir}/scene.yaml:1: format: required key is missing (there is "Format" at line 1: keys are '
           'case-sensitive)')
scene_case("format_wrong_version", "format 2", edit("format: 1", "format: 2"),
           "{dir}/scene.yaml:1: format: must be 1")
scene_case("format_text", "format given as a word", edit("format: 1", "format: one"),
           "{dir}/scene.yaml:1: format: must be 1")
scene_case("units_missing", "no units key", edit("units: mm\n", ""), "{dir}/scene.yaml:1: units:")
scene_case("units_unknown", "an unknown unit", edit("units: mm", "units: furlongs"),
           "{dir}/scene.yaml:3: units: must be one of mm | cm | m | in")
scene_case("unknown_top_key", "a top-level key the format does not have",
           edit("units: mm\n", "units: mm\ncolour: red\n"), "{dir}/scene.yaml:4: colour:")
scene_case("unknown_robot_key", "a misspelt robot key",
           edit("  name: peg\n", "  name: peg\n  mass: 3\n"), "{dir}/scene.yaml:6: robot.mass:")
scene_case("unknown_part_key", "a misspelt play key",
           edit("    play: 0.5", "    plya: 0.5"), "{dir}/scene.yaml:19: parts[1].plya:")
scene_case("robot_missing", "no robot", SCENE.split("robot:")[0] + "parts:" + SCENE.split("parts:")[1],
           "{dir}/scene.yaml:1: robot:")
scene_case("robot_not_a_map", "robot given as a number",
           SCENE.split("robot:")[0] + "robot: 3\nparts:" + SCENE.split("parts:")[1],
           "{dir}/scene.yaml:4: robot:")
scene_case("robot_mesh_missing", "a robot without a mesh",
           edit("  mesh: ../_meshes/box.obj\n  start:", "  start:"), "{dir}/scene.yaml:5: robot.mesh: required key is missing")
scene_case("robot_start_missing", "a robot without a start pose",
           edit("  start:\n    position: [0, 0, -5]\n    rotation: {rpy_deg: [0, 0, 0]}\n", ""),
           "{dir}/scene.yaml:5: robot.start: required key is missing")
scene_case("parts_missing", "no parts", SCENE.split("parts:")[0] + "bounds:" + SCENE.split("bounds:")[1],
           "{dir}/scene.yaml:1: parts:")
scene_case("parts_empty", "an empty parts list",
           SCENE.split("parts:")[0] + "parts: []\nbounds:" + SCENE.split("bounds:")[1],
           "{dir}/scene.yaml:12: parts: must be a non-empty list of parts")
scene_case("part_name_missing", "a part without a name", edit("  - name: frame\n    mesh", "  - mesh"),
           "{dir}/scene.yaml:13: parts[0].name:")
scene_case("part_name_empty", "a part with an empty name", edit("  - name: frame", '  - name: ""'),
           "{dir}/scene.yaml:13: parts[0].name: must be a non-empty name")
scene_case("duplicate_part_names", "two parts named frame", edit("  - name: tab", "  - name: frame"),
           "{dir}/scene.yaml:16: parts[1].name:")
scene_case("part_named_like_robot", "a part with the robot's name", edit("  - name: tab", "  - name: peg"),
           "{dir}/scene.yaml:16: parts[1].name:")
scene_case("position_too_short", "a position of two numbers",
           edit("position: [0, 0, -5]", "position: [0, 0]"),
           "{dir}/scene.yaml:8: robot.start.position: must be a list of 3 numbers [x, y, z], got a list of 2 items")
scene_case("position_text", "a position given as a word", edit("position: [0, 0, -5]", "position: here"),
           "{dir}/scene.yaml:8: robot.start.position: must be a list of 3 numbers")
scene_case("position_nan", "NaN in a position", edit("position: [0, 0, -5]", "position: [.nan, 0, -5]"),
           "{dir}/scene.yaml:8: robot.start.position[0]: must be a finite number")
scene_case("position_infinity", "infinity in a position",
           edit("position: [3, 0, 0]", "position: [3, .inf, 0]"),
           "{dir}/scene.yaml:15: parts[0].pose.position[1]: must be a finite number")
scene_case("position_negative_infinity", "minus infinity in the goal",
           edit("position: [0, 0, 5]", "position: [0, 0, -.inf]"),
           "{dir}/scene.yaml:11: robot.goal.position[2]: must be a finite number")
scene_case("play_negative", "a negative play", edit("play: 0.5", "play: -2"),
           '{dir}/scene.yaml:19: parts[1].play: must be a non-negative number, got "-2"')
scene_case("play_nan", "a NaN play", edit("play: 0.5", "play: .nan"),
           "{dir}/scene.yaml:19: parts[1].play:")
scene_case("play_infinity", "an infinite play", edit("play: 0.5", "play: .inf"),
           "{dir}/scene.yaml:19: parts[1].play:")
scene_case("play_text", "a play given as a word", edit("play: 0.5", "play: lots"),
           "{dir}/scene.yaml:19: parts[1].play: must be a non-negative number")
scene_case("zero_quaternion", "the zero quaternion",
           edit("rotation: {rpy_deg: [0, 0, 0]}", "rotation: {quaternion: [0, 0, 0, 0]}"),
           "{dir}/scene.yaml:9: robot.start.rotation.quaternion: must not be the zero quaternion")
scene_case("quaternion_nan", "NaN in a quaternion",
           edit("rotation: {rpy_deg: [0, 0, 0]}", "rotation: {quaternion: [1, 0, .nan, 0]}"),
           "{dir}/scene.yaml:9: robot.start.rotation.quaternion[2]: must be a finite number")
scene_case("two_rotation_keys", "a pose with both quaternion and rpy_deg",
           edit("rotation: {rpy_deg: [0, 0, 0]}", "rotation: {quaternion: [1, 0, 0, 0], rpy_deg: [0, 0, 0]}"),
           "{dir}/scene.yaml:9: robot.start.rotation: must have exactly one of quaternion, rpy_deg, axis_angle")
scene_case("rpy_too_short", "rpy_deg of two numbers",
           edit("rotation: {rpy_deg: [0, 0, 0]}", "rotation: {rpy_deg: [0, 0]}"),
           "{dir}/scene.yaml:9: robot.start.rotation.rpy_deg: must be a list of 3 numbers")
scene_case("axis_angle_zero_axis", "axis_angle about the zero vector",
           edit("rotation: {rpy_deg: [0, 0, 0]}", "rotation: {axis_angle: {axis: [0, 0, 0], angle_deg: 10}}"),
           "{dir}/scene.yaml:9: robot.start.rotation.axis_angle.axis: must be a non-zero vector")
scene_case("axis_angle_no_angle", "axis_angle without angle_deg",
           edit("rotation: {rpy_deg: [0, 0, 0]}", "rotation: {axis_angle: {axis: [0, 0, 1]}}"),
           "{dir}/scene.yaml:9: robot.start.rotation.axis_angle.angle_deg:")
scene_case("bounds_min_above_max", "bounds with min > max on y",
           edit("  min: [-10, -10, -10]\n  max: [10, 10, 10]", "  min: [-10, 5, -10]\n  max: [10, -5, 10]"),
           "{dir}/scene.yaml:21: bounds: min must be less than max on every axis")
scene_case("bounds_max_missing", "bounds without max", edit("  max: [10, 10, 10]\n", ""),
           "{dir}/scene.yaml:21: bounds.max:")
scene_case("bounds_nan", "NaN in the bounds", edit("min: [-10, -10, -10]", "min: [-10, .nan, -10]"),
           "{dir}/scene.yaml:21: bounds.min[1]: must be a finite number")
scene_case("scale_zero", "a zero mesh scale",
           edit("    pose: {position: [3, 0, 0]}", "    pose: {position: [3, 0, 0]}\n    scale: 0"),
           "{dir}/scene.yaml:16: parts[0].scale: must be a non-zero number")
scene_case("planner_unknown_key", "a misspelt planner key",
           edit("  seed: 1", "  seed: 1\n  sead: 2"), "{dir}/scene.yaml:26: planner.sead:")
scene_case("planner_threads_zero", "zero planner threads",
           edit("  seed: 1", "  seed: 1\n  threads: 0"),
           "{dir}/scene.yaml:26: planner.threads: must be an integer >= 1")
scene_case("planner_time_limit_negative", "a negative time limit",
           edit("time_limit_s: 1", "time_limit_s: -1"),
           "{dir}/scene.yaml:24: planner.time_limit_s: must be a positive number of seconds")
scene_case("planner_seed_negative", "a negative seed", edit("seed: 1", "seed: -1"),
           "{dir}/scene.yaml:25: planner.seed: must be a non-negative integer")

# --- meshes ---------------------------------------------------------------------------
def mesh_case(name, what, mesh_name, mesh_data, message):
    text = edit("mesh: ../_meshes/box.stl", "mesh: " + mesh_name)
    files = {"scene.yaml": text}
    if mesh_data is not None:
        files[mesh_name] = mesh_data
    case(name, what, files, scene_runs(), message)


mesh_case("mesh_missing_file", "a part mesh that does not exist", "absent.stl", None,
          "{dir}/absent.stl: cannot read mesh: no such file")
mesh_case("mesh_empty_file", "an empty .stl", "empty.stl", b"", "{dir}/empty.stl:")
mesh_case("mesh_garbage_stl", "random bytes named .stl", "garbage.stl",
          bytes((i * 89 + 13) % 256 for i in range(1000)), "{dir}/garbage.stl:")
mesh_case("mesh_truncated_binary_stl", "a binary STL declaring 12 triangles holding 3",
          "truncated.stl", box_binary_stl(F[:3], declared=12), "{dir}/truncated.stl:")
mesh_case("mesh_obj_no_faces", "an OBJ with vertices and no faces", "vertices.obj",
          "".join("v %d %d %d\n" % v for v in V), "{dir}/vertices.obj:")
mesh_case("mesh_all_degenerate", "an OBJ whose every triangle has collinear corners",
          "degenerate.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 3 0 0\nf 1 2 3\nf 2 3 4\nf 1 3 4\nf 1 1 2\n",
          "{dir}/degenerate.obj: mesh holds no triangle")
mesh_case("mesh_nan_vertex", "an OBJ with a NaN coordinate", "nan.obj",
          box_obj().replace("v 1 1 1", "v 1 nan 1").replace("v 1.0 1.0 1.0", "v 1.0 nan 1.0"),
          "{dir}/nan.obj: non-finite vertex coordinate")
mesh_case("mesh_is_a_folder", "a mesh path naming a folder", "folder.stl", None,
          "{dir}/folder.stl: cannot read mesh: not a regular file")
mesh_case("mesh_unknown_format", "a file whose extension assimp does not know", "part.nudge",
          "this is not a mesh\n", "{dir}/part.nudge:")
mesh_case("mesh_obj_index_out_of_range", "an OBJ face naming vertex 99 of 3", "oor.obj",
          "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99\n", "{dir}/oor.obj: assimp cannot read this mesh")
# Truncated ASCII PLY and OFF: assimp's readers leave faces it never read, flagged as
# polygons, and its Triangulate step then aborted the process on an internal assertion
# (fixed in core/scene/mesh_loader.cpp: such faces are an error naming mesh and face).
mesh_case("mesh_truncated_ascii_ply", "an ASCII PLY cut off inside its vertex list", "cut.ply",
          "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\n"
          "property float z\nelement face 12\nproperty list uchar int vertex_indices\nend_header\n"
          "0 0 0\n1 0 0\n1 1 0\n", "{dir}/cut.ply:")
mesh_case("mesh_truncated_off", "an OFF file declaring 8 vertices and 12 faces holding 1 vertex",
          "cut.off", "OFF\n8 12 0\n0 0 0\n", "{dir}/cut.off:")
# assimp's PLY reader spun forever on a PLY header without end_header (found by fuzzing;
# core/scene/mesh_loader.cpp now checks for the line first).
mesh_case("mesh_ply_without_end_header", "a PLY whose header never ends", "noend.ply",
          "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\npropert\n3 0 1 2\n",
          "{dir}/noend.ply: PLY header has no end_header line")
mesh_case("mesh_text_named_obj", "prose in a file named .obj", "notes.obj",
          "These are my notes about the part.\nIt has 3 holes.\n", "{dir}/notes.obj:")
# A robot of 1e12 mm: the scene reads, but half a turn moves it 5e12 mm, 1e15 poses at the
# resolution (the tab's play / 10) checked 10x finer: refused (cases_motion.py).
case("mesh_coordinates_1e12", "a robot mesh with coordinates of 1e12 (a unit mix-up)",
     {"scene.yaml": edit("  mesh: ../_meshes/box.obj\n  start:", "  mesh: huge.obj\n  start:"),
      "huge.obj": box_obj(1e12)},
     ["check {dir}/scene.yaml", "plan {dir}/scene.yaml -o {out}"],
     ["{dir}/scene.yaml:19: parts[1].play:", "pi x the robot's radius 1.73e+12"])

# --- OMPL.app .cfg --------------------------------------------------------------------
def cfg_case(name, what, text, message, exit_code=2):
    case(name, what, {"problem.cfg": text},
         ["check {dir}/problem.cfg", "plan {dir}/problem.cfg -o {out}"], message, exit_code)


def cfg_edit(old, new):
    assert CFG.count(old) == 1, old
    return CFG.replace(old, new)


cfg_case("cfg_missing_key", "no goal.z", cfg_edit("goal.z = 5\n", ""), "{dir}/problem.cfg")
cfg_case("cfg_unknown_key", "a misspelt key", cfg_edit("start.x = 0", "strat.x = 0"),
         "{dir}/problem.cfg:5: strat.x:")
cfg_case("cfg_bad_number", "a number that is not one", cfg_edit("start.y = 0", "start.y = zero"),
         "{dir}/problem.cfg:6: start.y:")
cfg_case("cfg_duplicate_key", "start.x twice", cfg_edit("start.x = 0", "start.x = 0\nstart.x = 1"),
         "{dir}/problem.cfg:6: start.x:")
cfg_case("cfg_nan", "NaN as a coordinate", cfg_edit("goal.x = 0", "goal.x = nan"),
         "{dir}/problem.cfg:12: goal.x: expected a finite number")
cfg_case("cfg_inverted_volume", "volume.min.x above volume.max.x",
         cfg_edit("volume.min.x = -10", "volume.min.x = 20"), "{dir}/problem.cfg")
cfg_case("cfg_missing_mesh", "a robot mesh that does not exist",
         cfg_edit("robot = ../_meshes/box.obj", "robot = absent.obj"), "{dir}/absent.obj")
cfg_case("cfg_no_problem_section", "keys outside any section",
         CFG.replace("[problem]\n", ""), "{dir}/problem.cfg")
cfg_case("cfg_zero_axis", "a rotation about the zero axis",
         cfg_edit("start.theta = 0\nstart.axis.x = 0\nstart.axis.y = 0\nstart.axis.z = 1",
                  "start.theta = 1\nstart.axis.x = 0\nstart.axis.y = 0\nstart.axis.z = 0"),
         "{dir}/problem.cfg")
case("cfg_empty", "an empty .cfg", {"problem.cfg": ""},
     ["check {dir}/problem.cfg", "plan {dir}/problem.cfg -o {out}"], "{dir}/problem.cfg")

# --- the command line -----------------------------------------------------------------
GOOD = "{models}/slot-tab/scene.yaml"
case("cli_unknown_option", "an option nudge does not have", {},
     ["check %s --frobnicate" % GOOD, "plan %s -o {out} --frobnicate" % GOOD], "--frobnicate")
case("cli_unknown_command", "a subcommand nudge does not have", {}, ["frobnicate %s" % GOOD],
     'unknown command "frobnicate" (commands: check, plan')
case("cli_active_without_play", "--active NAME without :PLAY", {},
     ["check %s --active tab" % GOOD, "plan %s -o {out} --active tab" % GOOD],
     "--active: expected NAME:PLAY")
case("cli_active_negative", "--active with a negative play", {},
     ["check %s --active tab:-1" % GOOD, "plan %s -o {out} --active tab:-1" % GOOD], "--active")
case("cli_active_nan", "--active with a NaN play", {},
     ["check %s --active tab:nan" % GOOD, "plan %s -o {out} --active tab:nan" % GOOD], "--active")
case("cli_active_unknown_part", "--active naming no part", {},
     ["check %s --active nosuchpart:1" % GOOD, "plan %s -o {out} --active nosuchpart:1" % GOOD],
     'no part named "nosuchpart"')
case("cli_plan_without_output", "plan without -o", {}, ["plan %s" % GOOD], "--output")
case("cli_time_limit_negative", "a negative --time-limit", {},
     ["plan %s -o {out} --time-limit -1" % GOOD], "--time-limit")
case("cli_threads_zero", "--threads 0", {}, ["plan %s -o {out} --threads 0" % GOOD], "--threads")
case("cli_scene_missing", "a scene file that does not exist", {},
     ["check {dir}/absent.yaml", "plan {dir}/absent.yaml -o {out}"], "{dir}/absent.yaml")
case("cli_output_is_a_file", "-o naming an existing file", {"not-a-folder": "keep me\n"},
     ["plan %s -o {dir}/not-a-folder" % GOOD], "{dir}/not-a-folder exists and is not a folder")
STUDY = "study %s --plays 1,0.5 --runs 1 --time-limit 1 -o {out}" % GOOD
for name, value, what in [("zero", "0/2", "shard 0 of 2 (shards count from 1)"),
                          ("beyond", "3/2", "shard 3 of 2"),
                          ("no_shards", "1/0", "shard 1 of 0"),
                          ("text", "a/b", "a shard that is not a number"),
                          ("no_slash", "1", "a shard without /N")]:
    case("cli_shard_" + name, "--shard " + value + ": " + what, {},
         [STUDY + " --shard " + value], "--shard", requires="study")


# More cases, one file a topic: tests/data/bad/cases_<topic>.py, run here in name order with
# this module's names (case, scene_case, edit, SCENE, GOOD, ...) in scope. A topic whose
# inputs git cannot hold (a FIFO, a symlink loop) has the test make them at run time.
for _topic in sorted(f for f in os.listdir(HERE) if f.startswith("cases_") and f.endswith(".py")):
    with open(os.path.join(HERE, _topic)) as _f:
        exec(compile(_f.read(), os.path.join(HERE, _topic), "exec"))


def main():
    for entry in os.listdir(HERE):
        path = os.path.join(HERE, entry)
        if os.path.isdir(path):
            shutil.rmtree(path)
    meshes = os.path.join(HERE, "_meshes")
    os.makedirs(meshes)
    with open(os.path.join(meshes, "box.obj"), "w") as f:
        f.write(box_obj())
    with open(os.path.join(meshes, "box.stl"), "wb") as f:
        f.write(box_binary_stl())
    names = set()
    for name, what, files, runs, message, exit_code, requires in CASES:
        assert name not in names, name
        names.add(name)
        folder = os.path.join(HERE, name)
        os.makedirs(folder)
        for file_name, data in files.items():
            path = os.path.join(folder, file_name)
            os.makedirs(os.path.dirname(path), exist_ok=True)
            if isinstance(data, Symlink):
                os.symlink(data.target, path)
                continue
            mode = "wb" if isinstance(data, bytes) else "w"
            with open(path, mode) as f:
                f.write(data)
        if name == "mesh_is_a_folder":
            os.makedirs(os.path.join(folder, "folder.stl"))
            with open(os.path.join(folder, "folder.stl", "README"), "w") as f:
                f.write("a folder named like a mesh\n")
        messages = message if isinstance(message, list) else [message]
        lines = (["# " + what] + ["run: " + r for r in runs] + ["exit: %d" % exit_code] +
                 ["message: " + m for m in messages])
        if requires:
            lines.append("requires: " + requires)
        with open(os.path.join(folder, "case.txt"), "w") as f:
            f.write("\n".join(lines) + "\n")
    print("%d cases" % len(CASES))


if __name__ == "__main__":
    main()
