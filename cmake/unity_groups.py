#!/usr/bin/env python3
"""Writes cmake/NudgeUnityGroups.cmake: the unity-build groups of every nudge target.

A unity build (cmake -DNUDGE_UNITY_BUILD=ON, used by tools/setup and tools/sanitize)
compiles each group of .cpp files as one translation unit, so the heavy headers (Eigen,
nlohmann/json, yaml-cpp, gtest, Bullet, CLI11) are parsed and their templates instantiated
and optimised once per group instead of once per file: about half the build's CPU time.

Files of one group share a translation unit, so their file-local names (anonymous
namespaces, static functions, constants, macros) must not clash. This script groups the
files of each target greedily so that no two files of a group define the same top-level
name (a textual scan of column-0 declarations), then checks every group by compiling it
with -fsyntax-only using the flags of a normal build's compile_commands.json, and rebuilds
any group that does not compile a member at a time (see `verified`) until every group does;
a file that ends up alone then joins another group of its target where it compiles. Files
in no group (new files, or files that clash with everything) are compiled on their own, so
a new file never breaks the unity build; an edit that makes two grouped files clash does,
and the fix is to rerun:

    cmake -S . -B /tmp/nudge-cc -DCMAKE_BUILD_TYPE=Release   # configure only
    cmake/unity_groups.py /tmp/nudge-cc                     # rewrites the groups file
"""
import json
import os
import re
import shlex
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
# core/'s stages, bottom to top, as core/CMakeLists.txt states them: one library each.
CORE_STAGES = re.search(r"set\(\s*NUDGE_CORE_STAGES\s+([^)]*)\)",
                        (ROOT / "core" / "CMakeLists.txt").read_text()).group(1).split()
# target -> (folder of the CMakeLists.txt that adds it, glob of its sources)
TARGETS = {
    **{f"nudge_{stage}": ("core", f"core/{stage}/*.cpp") for stage in CORE_STAGES},
    "nudge_collision": ("collision", "collision/*.cpp"),
    "nudge_render": ("render", "render/*.cpp"),
    "nudge": ("tools", "tools/nudge/*.cpp"),
    "nudge-bench": ("tools", "tools/bench/*.cpp"),
    "nudge_core_tests": ("tests", "tests/core/*/*_test.cpp"),
    "nudge_collision_tests": ("tests", "tests/collision/*_test.cpp"),
    "nudge_tools_tests": ("tests", "tests/tools/*_test.cpp"),
    "nudge_render_tests": ("tests", "tests/render/*_test.cpp"),
}
MAX_GROUP = 8  # files per group: bigger groups save less per file and parallelise worse

DECL = re.compile(
    r"^(?!namespace|using namespace|extern|TEST|TYPED_TEST|INSTANTIATE|#|//|}|\s)"
    r"(?:template\s*<[^>]*>\s*)?(?:struct|class|enum(?:\s+class)?|union|using)?\s*"
    r"[\w:<>,\s\*&\[\]]*?\b(?<!::)([A-Za-z_]\w*)\s*(?:\(|=|\{|;|:(?!:)|\[)", re.M)
MACRO = re.compile(r"^\s*#\s*define\s+(\w+)", re.M)


def local_names(path: Path) -> set[str]:
    text = path.read_text(errors="replace")
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    # Using-declarations and aliases (`using testing::At;`, `using V = Eigen::Vector3d;`)
    # may repeat in one translation unit when they name the same thing, as the test files'
    # usually do; the compile check below splits a group where they do not.
    text = re.sub(r"^using\s+(?!namespace)[^;]*;", "", text, flags=re.M)
    names = set(DECL.findall(text)) | set(MACRO.findall(text))
    return names - {"operator", "main"}


def group_files(files: list[Path]) -> list[list[Path]]:
    groups: list[tuple[list[Path], set[str]]] = []
    for f in files:
        names = local_names(f)
        for members, used in groups:
            if len(members) < MAX_GROUP and not (names & used):
                members.append(f)
                used |= names
                break
        else:
            groups.append(([f], set(names)))
    return [members for members, _ in groups]


def compiles(command: list[str], members: list[Path], scratch: Path, tag: str) -> bool:
    unity = scratch / f"{tag}.cxx"
    unity.write_text("".join(f'#include "{m}"\n' for m in members))
    args = []
    skip = False
    for a in command:
        if skip:
            skip = False
            continue
        if a == "-o":
            skip = True
            continue
        if a == "-c" or a.endswith(".cpp"):
            continue
        args.append(a)
    run = subprocess.run(args + ["-fsyntax-only", "-w", str(unity)], capture_output=True,
                         text=True)
    return run.returncode == 0


def verified(command, members, scratch, tag) -> list[list[Path]]:
    """Groups of `members` that compile: the whole group when it does; otherwise the
    members are added one at a time, each kept when the group still compiles with it, and
    those left out are grouped the same way (clashes the name scan cannot see, such as a
    using-declaration against a function of the same name, then cost one member, not half
    the group)."""
    if len(members) == 1 or compiles(command, members, scratch, tag):
        return [members]
    kept, left = [members[0]], []
    for i, m in enumerate(members[1:]):
        if compiles(command, kept + [m], scratch, f"{tag}-{i}"):
            kept.append(m)
        else:
            left.append(m)
    return [kept] + (verified(command, left, scratch, tag + "r") if left else [])


def main() -> int:
    if len(sys.argv) != 2:
        print(__doc__)
        return 2
    build = Path(sys.argv[1])
    commands = {}
    for entry in json.loads((build / "compile_commands.json").read_text()):
        commands[Path(entry["file"]).resolve()] = shlex.split(entry["command"])
    scratch = build / "unity-groups-check"
    scratch.mkdir(exist_ok=True)
    out = ["# Generated by cmake/unity_groups.py (see there): unity-build groups of each",
           "# target, used when NUDGE_UNITY_BUILD is ON. Files not listed build on their own.",
           ""]
    jobs = []
    for target, (folder, pattern) in TARGETS.items():
        files = sorted(ROOT.glob(pattern))
        files = [f for f in files if f.resolve() in commands]
        if not files:
            continue
        command = commands[files[0].resolve()]
        for i, g in enumerate(group_files(files)):
            jobs.append((target, i, command, g))
    with ThreadPoolExecutor(max_workers=os.cpu_count() or 2) as pool:
        results = list(pool.map(
            lambda j: (j[0], verified(j[2], j[3], scratch, f"{j[0]}-{j[1]}")), jobs))
    by_target: dict[str, list[list[Path]]] = {}
    alone: dict[str, list[Path]] = {}
    for target, groups in results:
        by_target.setdefault(target, []).extend(g for g in groups if len(g) > 1)
        alone.setdefault(target, []).extend(g[0] for g in groups if len(g) == 1)
    # A file left alone by its own group may still compile in another group of its target.
    command_of = {j[0]: j[2] for j in jobs}
    for target, files in alone.items():
        for f in files:
            for i, g in enumerate(by_target.get(target, [])):
                if (len(g) < MAX_GROUP and not (local_names(f) & set().union(*map(local_names, g)))
                        and compiles(command_of[target], g + [f], scratch, f"{target}-join{i}")):
                    g.append(f)
                    break
    for target, groups in by_target.items():
        folder = TARGETS[target][0]
        out.append(f"set(NUDGE_UNITY_GROUPS_{target.replace('-', '_')}")
        for i, g in enumerate(groups):
            rel = "|".join(os.path.relpath(m, ROOT) for m in g)
            out.append(f'  "{rel}"')
        out.append(")")
    (ROOT / "cmake" / "NudgeUnityGroups.cmake").write_text("\n".join(out) + "\n")
    for target, groups in by_target.items():
        print(f"{target}: {len(groups)} groups of {[len(g) for g in groups]}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
