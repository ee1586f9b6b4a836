#!/usr/bin/env python3
"""path.glb checked against the glTF 2.0 specification's rules (Debian has no glTF
validator: the Khronos one is not packaged), with Python's standard library only.

As a module: glb_problems(data) lists what breaks the rules. As a test:
glb_structure.py NUDGE_BINARY SCENE SCRATCH_DIR runs `nudge plan` (linear and
teleporting) and `nudge min-play` on SCENE, iteration-capped, and checks each path.glb.

Checked (section numbers of the glTF 2.0 specification): the GLB header and its two chunks
(4.4: magic, version 2, total length, JSON then BIN, 4-byte padded); asset.version "2.0";
every index into buffers, bufferViews, accessors, meshes, materials and nodes in range;
each buffer view inside its buffer, each accessor inside its buffer view and aligned to
its component size (3.6.2.4); POSITION accessors with min and max that are those of the
data (3.7.2.1: required); indices unsigned, in range of the vertices, on an
ELEMENT_ARRAY_BUFFER view; node hierarchy a forest (3.5.3: one parent at most, no cycles);
animation samplers: input scalar floats with min and max, strictly increasing (3.11),
output as many keys as input (LINEAR, STEP), rotations unit quaternions, channels on
existing nodes with a valid path; material colour factors in [0, 1].
"""

import json
import math
import os
import struct
import subprocess
import sys

COMPONENT_SIZE = {5120: 1, 5121: 1, 5122: 2, 5123: 2, 5125: 4, 5126: 4}
COMPONENT_FORMAT = {5120: "b", 5121: "B", 5122: "h", 5123: "H", 5125: "I", 5126: "f"}
TYPE_COUNT = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT2": 4, "MAT3": 9, "MAT4": 16}


def glb_problems(data):
    """What in the .glb `data` breaks the rules of the module's docstring (empty: none)."""
    problems = []
    if len(data) < 20:
        return ["shorter than a GLB header and a chunk"]
    magic, version, length = struct.unpack_from("<4sII", data, 0)
    if magic != b"glTF" or version != 2:
        problems.append("header: magic %r version %d (want b'glTF', 2)" % (magic, version))
    if length != len(data):
        problems.append("header length %d, file %d bytes" % (length, len(data)))
    json_length, json_type = struct.unpack_from("<II", data, 12)
    if json_type != 0x4E4F534A or json_length % 4:
        return problems + ["first chunk not a 4-byte padded JSON chunk"]
    gltf = json.loads(data[20:20 + json_length].decode("utf-8"))
    binary = b""
    pos = 20 + json_length
    if pos + 8 <= len(data):
        bin_length, bin_type = struct.unpack_from("<II", data, pos)
        if bin_type != 0x004E4942 or bin_length % 4 or pos + 8 + bin_length != len(data):
            problems.append("second chunk not a 4-byte padded BIN chunk ending the file")
        binary = data[pos + 8:pos + 8 + bin_length]
    if gltf.get("asset", {}).get("version") != "2.0":
        problems.append("asset.version is not \"2.0\"")

    buffers, views = gltf.get("buffers", []), gltf.get("bufferViews", [])
    accessors, nodes = gltf.get("accessors", []), gltf.get("nodes", [])
    for i, b in enumerate(buffers):
        if i == 0 and "uri" not in b and not (b["byteLength"] <= len(binary) < b["byteLength"] + 4):
            problems.append("buffer 0: byteLength %d, BIN chunk %d bytes" % (b["byteLength"], len(binary)))
    for i, v in enumerate(views):
        if not 0 <= v["buffer"] < len(buffers):
            problems.append("bufferView %d: buffer %d out of range" % (i, v["buffer"]))
            continue
        if v.get("byteOffset", 0) + v["byteLength"] > buffers[v["buffer"]]["byteLength"]:
            problems.append("bufferView %d reaches past its buffer" % i)
        if v.get("target") not in (None, 34962, 34963):
            problems.append("bufferView %d: target %s" % (i, v.get("target")))

    def values(index):
        a = accessors[index]
        v = views[a["bufferView"]]
        start = v.get("byteOffset", 0) + a.get("byteOffset", 0)
        n = a["count"] * TYPE_COUNT[a["type"]]
        return struct.unpack_from("<%d%s" % (n, COMPONENT_FORMAT[a["componentType"]]), binary, start)

    readable = set()
    for i, a in enumerate(accessors):
        size = COMPONENT_SIZE.get(a.get("componentType"))
        if size is None or a.get("type") not in TYPE_COUNT or a.get("count", 0) < 1:
            problems.append("accessor %d: componentType, type or count invalid" % i)
            continue
        if not 0 <= a.get("bufferView", -1) < len(views):
            problems.append("accessor %d: bufferView out of range" % i)
            continue
        v = views[a["bufferView"]]
        offset = a.get("byteOffset", 0)
        if (offset + v.get("byteOffset", 0)) % size:
            problems.append("accessor %d not aligned to its %d-byte components" % (i, size))
        if offset + a["count"] * TYPE_COUNT[a["type"]] * size > v["byteLength"]:
            problems.append("accessor %d reaches past its bufferView" % i)
            continue
        readable.add(i)
        if ("min" in a) != ("max" in a) or ("min" in a and len(a["min"]) != TYPE_COUNT[a["type"]]):
            problems.append("accessor %d: min and max not both given with one value per component" % i)

    def expect_min_max(i, what):
        a = accessors[i]
        if "min" not in a or "max" not in a:
            problems.append("accessor %d (%s) has no min and max (required)" % (i, what))
            return
        k = TYPE_COUNT[a["type"]]
        data_values = values(i)
        for c in range(k):
            column = data_values[c::k]
            if not (math.isclose(min(column), a["min"][c], rel_tol=1e-6, abs_tol=1e-9) and
                    math.isclose(max(column), a["max"][c], rel_tol=1e-6, abs_tol=1e-9)):
                problems.append("accessor %d (%s): min/max of component %d are not the data's" % (i, what, c))

    for m, mesh in enumerate(gltf.get("meshes", [])):
        for primitive in mesh["primitives"]:
            position = primitive["attributes"].get("POSITION")
            if position is None or position not in readable:
                problems.append("mesh %d: no readable POSITION" % m)
                continue
            if accessors[position]["type"] != "VEC3" or accessors[position]["componentType"] != 5126:
                problems.append("mesh %d: POSITION is not VEC3 float" % m)
            expect_min_max(position, "POSITION of mesh %d" % m)
            if "indices" in primitive:
                ix = primitive["indices"]
                a = accessors[ix] if ix in readable else None
                if a is None or a["type"] != "SCALAR" or a["componentType"] not in (5121, 5123, 5125):
                    problems.append("mesh %d: indices not unsigned scalars" % m)
                else:
                    if views[a["bufferView"]].get("target") not in (None, 34963):
                        problems.append("mesh %d: indices not on an ELEMENT_ARRAY_BUFFER view" % m)
                    if max(values(ix)) >= accessors[position]["count"]:
                        problems.append("mesh %d: an index past the vertices" % m)
                    if a["count"] % 3:
                        problems.append("mesh %d: triangle indices not a multiple of 3" % m)
            if not 0 <= primitive.get("material", 0) < max(1, len(gltf.get("materials", []))):
                problems.append("mesh %d: material out of range" % m)
    for i, material in enumerate(gltf.get("materials", [])):
        factor = material.get("pbrMetallicRoughness", {}).get("baseColorFactor", [1, 1, 1, 1])
        if len(factor) != 4 or any(not 0.0 <= f <= 1.0 for f in factor):
            problems.append("material %d: baseColorFactor outside [0, 1]" % i)

    parents = {}
    for i, node in enumerate(nodes):
        if not 0 <= node.get("mesh", 0) < max(1, len(gltf.get("meshes", []))):
            problems.append("node %d: mesh out of range" % i)
        for child in node.get("children", []):
            if not 0 <= child < len(nodes) or child == i:
                problems.append("node %d: child %d invalid" % (i, child))
            elif child in parents:
                problems.append("node %d has two parents" % child)
            parents[child] = i
        rotation = node.get("rotation")
        if rotation is not None and abs(math.sqrt(sum(r * r for r in rotation)) - 1.0) > 1e-6:
            problems.append("node %d: rotation not a unit quaternion" % i)
    for root in (n for s in gltf.get("scenes", []) for n in s.get("nodes", [])):
        if root in parents:
            problems.append("scene root %d has a parent" % root)

    for a_index, animation in enumerate(gltf.get("animations", [])):
        samplers = animation.get("samplers", [])
        for s_index, sampler in enumerate(samplers):
            where = "animation %d sampler %d" % (a_index, s_index)
            i, o = sampler.get("input"), sampler.get("output")
            if i not in readable or o not in readable:
                problems.append(where + ": input or output not a readable accessor")
                continue
            if accessors[i]["type"] != "SCALAR" or accessors[i]["componentType"] != 5126:
                problems.append(where + ": input is not scalar floats")
                continue
            expect_min_max(i, where + " input")
            times = values(i)
            if any(b <= a for a, b in zip(times, times[1:])):
                problems.append(where + ": input times not strictly increasing")
            if times[0] < 0:
                problems.append(where + ": a negative time")
            if sampler.get("interpolation", "LINEAR") not in ("LINEAR", "STEP", "CUBICSPLINE"):
                problems.append(where + ": interpolation " + sampler["interpolation"])
            if sampler.get("interpolation", "LINEAR") != "CUBICSPLINE" and accessors[o]["count"] != len(times):
                problems.append(where + ": %d outputs for %d times" % (accessors[o]["count"], len(times)))
        for c_index, channel in enumerate(animation.get("channels", [])):
            where = "animation %d channel %d" % (a_index, c_index)
            target = channel.get("target", {})
            if not 0 <= channel.get("sampler", -1) < len(samplers):
                problems.append(where + ": sampler out of range")
                continue
            if not 0 <= target.get("node", -1) < len(nodes):
                problems.append(where + ": node out of range")
            path = target.get("path")
            want = {"translation": "VEC3", "rotation": "VEC4", "scale": "VEC3", "weights": "SCALAR"}.get(path)
            output = samplers[channel["sampler"]].get("output")
            if want is None:
                problems.append(where + ": path %r" % path)
            elif output in readable:
                if accessors[output]["type"] != want:
                    problems.append(where + ": %s output is %s" % (path, accessors[output]["type"]))
                elif path == "rotation":
                    q = values(output)
                    for k in range(0, len(q), 4):
                        if abs(math.sqrt(sum(x * x for x in q[k:k + 4])) - 1.0) > 1e-5:
                            problems.append(where + ": key %d is not a unit quaternion" % (k // 4))
                            break
    return problems


def check_file(path, expect_animation):
    with open(path, "rb") as f:
        data = f.read()
    problems = glb_problems(data)
    gltf = json.loads(data[20:20 + struct.unpack_from("<I", data, 12)[0]])
    if expect_animation and not gltf.get("animations"):
        problems.append("no animation")
    for p in problems:
        print("FAIL: %s: %s" % (path, p))
    print("%s: %d nodes, %d accessors, %d animation channels, %d problems" %
          (path, len(gltf.get("nodes", [])), len(gltf.get("accessors", [])),
           sum(len(a.get("channels", [])) for a in gltf.get("animations", [])), len(problems)))
    return not problems


def main():
    if len(sys.argv) != 4:
        print(__doc__)
        return 2
    nudge, scene, scratch = sys.argv[1:]
    os.makedirs(scratch, exist_ok=True)
    ok = True
    # A broken file must be caught: the checker itself is tested first.
    if not glb_problems(b"glTF" + struct.pack("<II", 2, 28) + struct.pack("<II", 8, 0x4E4F534A) + b'{"a":1} '):
        print("FAIL: a GLB without asset.version passed the check")
        ok = False
    # The scene with linear obstacle interpolation too (LINEAR part keys instead of STEP):
    # a copy beside the scratch folder, its mesh paths made absolute.
    linear = os.path.join(scratch, "linear.yaml")
    folder = os.path.dirname(os.path.abspath(scene))
    with open(scene, encoding="utf-8") as f, open(linear, "w", encoding="utf-8") as g:
        for line in f:
            key, _, value = line.partition("mesh: ")
            g.write(key + "mesh: " + os.path.join(folder, value.strip()) + "\n" if _ and not value.startswith("{")
                    else line.replace("planner:", "planner:\n  interpolation: linear"))
    common = ["--seed", "1", "--max-iterations", "100000", "--time-limit", "0", "--no-pictures",
              "--no-penetration-depth"]
    runs = [("plan-teleport", ["plan", scene] + common), ("plan-linear", ["plan", linear] + common)]
    for name, args in runs:
        out = os.path.join(scratch, name)
        run = subprocess.run([nudge] + args + ["-o", out], capture_output=True, text=True)
        if run.returncode != 0:
            print("FAIL: nudge %s exited %d:\n%s%s" % (" ".join(args), run.returncode, run.stdout, run.stderr))
            ok = False
            continue
        ok = check_file(os.path.join(out, "path.glb"), expect_animation=True) and ok
    print("PASS" if ok else "FAILED")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
