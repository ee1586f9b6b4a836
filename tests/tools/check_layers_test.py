#!/usr/bin/env python3
"""tools/check_layers.py fails on each kind of include against the layering.

    tests/tools/check_layers_test.py SOURCE_DIR

Copies core/, collision/ and render/ of SOURCE_DIR into a scratch folder, checks that
the copy passes as it is, then plants one breach at a time in a fresh copy and checks
that the script exits 1 naming the planted file and line. The tree itself is checked
by the test `layering`; this shows that check could fail.
"""
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

SOURCE = Path(sys.argv[1]).resolve()
CHECK = SOURCE / "tools" / "check_layers.py"
failures = []


def copy_tree(scratch: Path) -> Path:
    root = scratch / "tree"
    for folder in ("core", "collision", "render"):
        shutil.copytree(SOURCE / folder, root / folder,
                        ignore=shutil.ignore_patterns("build*", "*.o"))
    for folder in ("tools", "tests"):  # includable folders; their contents are not checked
        (root / folder).mkdir()
    return root


def run(root: Path):
    r = subprocess.run([sys.executable, str(CHECK), str(root)], capture_output=True, text=True)
    return r.returncode, r.stdout + r.stderr


def stages(root: Path) -> list[str]:
    text = (root / "core" / "CMakeLists.txt").read_text()
    start = text.index("set(NUDGE_CORE_STAGES") + len("set(NUDGE_CORE_STAGES")
    return text[start:text.index(")", start)].split()


def first_source(folder: Path, suffix: str = ".h") -> Path:
    return sorted(folder.glob("*" + suffix))[0]


def plant(root: Path, file: Path, line: str) -> str:
    """Puts `line` after the file's first line; returns the expected `file:2` prefix."""
    lines = file.read_text().splitlines(keepends=True)
    lines.insert(1, line + "\n")
    file.write_text("".join(lines))
    return f"{file.relative_to(root)}:2:"


def expect(name: str, make, wanted: str):
    with tempfile.TemporaryDirectory() as scratch:
        root = copy_tree(Path(scratch))
        where = make(root)
        code, out = run(root)
        if code != 1 or where not in out or wanted not in out:
            failures.append(f"{name}: exit {code}, wanted 1 with '{where}' and '{wanted}':\n{out}")


with tempfile.TemporaryDirectory() as scratch:
    code, out = run(copy_tree(Path(scratch)))
    if code != 0:
        failures.append(f"the unchanged copy: exit {code}, wanted 0:\n{out}")


def upward(root):
    order = stages(root)
    low, high = order[0], order[-1]
    target = first_source(root / "core" / high)
    return plant(root, first_source(root / "core" / low),
                 f'#include "core/{high}/{target.name}"')


def adjacent_upward(root):  # the smallest breach: one stage up
    order = stages(root)
    target = first_source(root / "core" / order[1])
    return plant(root, first_source(root / "core" / order[0], ".cpp"),
                 f'#include "core/{order[1]}/{target.name}"')


def core_on_collision(root):
    order = stages(root)
    target = first_source(root / "collision")
    return plant(root, first_source(root / "core" / order[-1]), f'#include "collision/{target.name}"')


def render_on_collision(root):
    target = first_source(root / "collision")
    return plant(root, first_source(root / "render"), f'#include "collision/{target.name}"')


def collision_on_tools(root):
    (root / "tools" / "nudge").mkdir()
    (root / "tools" / "nudge" / "exit_codes.h").write_text("#pragma once\n")
    return plant(root, first_source(root / "collision"), '#include "tools/nudge/exit_codes.h"')


def flat_file(root):
    (root / "core" / "loose.h").write_text("#pragma once\n")
    return "core/loose.h:1:"


def stale_path(root):
    order = stages(root)
    return plant(root, first_source(root / "core" / order[-1]), '#include "core/no_such_header.h"')


expect("upward include", upward, "upward include")
expect("include one stage up", adjacent_upward, "upward include")
expect("core/ on collision/", core_on_collision, "core/ must not depend on collision/")
expect("render/ on collision/", render_on_collision, "render/ may include only core and render/")
expect("collision/ on tools/", collision_on_tools, "collision/ may include only collision and core/")
expect("a file outside the stage folders", flat_file, "not in a stage folder")
expect("a stale path", stale_path, "does not exist")

for f in failures:
    print("FAIL", f)
print(f"check_layers_test: {7 + 1 - len(failures)} of 8 cases as expected")
sys.exit(1 if failures else 0)
