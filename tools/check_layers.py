#!/usr/bin/env python3
"""Checks that nudge's includes run one way (issue 19; docs/architecture.md).

    tools/check_layers.py [ROOT]      # ROOT: the source tree, default this script's

core/ is cut into stage folders, ordered bottom to top by NUDGE_CORE_STAGES in
core/CMakeLists.txt (the one place the order is stated; each stage's library links only
the stages below it). The rules, over every .h and .cpp of core/, collision/ and render/:

  - every source of core/ lies in a stage folder of that list (core/<stage>/<file>);
  - a file of core/<stage> includes core/ headers of its own stage or of a stage below
    it only: no include runs upward, so there is no include cycle between the folders;
  - core/ includes nothing of collision/, render/, tools/ or tests/ (it declares the
    interfaces those folders implement);
  - collision/ and render/ include, of the project, only core/ and their own folder;
  - every included project header exists (a stale path after a move is caught here,
    not as a puzzling compile error).

Prints each breach as `file:line: message` and exits 1 when there is one, 0 otherwise.
The build runs it before compiling core/ (core/CMakeLists.txt) and ctest runs it as the
test `layering`; tests/tools/check_layers_test.py plants breaches in a copy to show that
each rule fails.
"""
import re
import sys
from pathlib import Path

INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"')
STAGES = re.compile(r"set\(\s*NUDGE_CORE_STAGES\s+([^)]*)\)")
PROJECT_FOLDERS = ("core", "collision", "render", "tools", "tests")
# What each checked folder may include of the project's folders.
ALLOWED = {"collision": {"core", "collision"}, "render": {"core", "render"}}


def stage_order(root: Path) -> list[str]:
    cmake = root / "core" / "CMakeLists.txt"
    found = STAGES.search(cmake.read_text())
    if not found:
        sys.exit(f"{cmake}: no set(NUDGE_CORE_STAGES ...): the order of core/'s stages")
    return found.group(1).split()


def sources(folder: Path):
    return sorted(p for p in folder.rglob("*") if p.suffix in (".h", ".cpp") and p.is_file())


def check(root: Path) -> list[str]:
    stages = stage_order(root)
    rank = {stage: i for i, stage in enumerate(stages)}
    breaches = []
    for folder in ("core", "collision", "render"):
        for path in sources(root / folder):
            rel = path.relative_to(root)
            here = rel.parts[0]
            stage = None
            if here == "core":
                if len(rel.parts) < 3 or rel.parts[1] not in rank:  # core/<stage>/[sub/]file
                    breaches.append(f"{rel}:1: not in a stage folder of core/ "
                                    f"(NUDGE_CORE_STAGES: {' '.join(stages)})")
                    continue
                stage = rel.parts[1]
            for number, line in enumerate(path.read_text(errors="replace").splitlines(), 1):
                found = INCLUDE.match(line)
                if not found:
                    continue
                target = found.group(1)
                parts = Path(target).parts
                if not parts or parts[0] not in PROJECT_FOLDERS:
                    continue  # a header of a library, or one beside the file
                where = f"{rel}:{number}"
                if not (root / target).is_file():
                    breaches.append(f"{where}: includes {target}, which does not exist")
                if here == "core":
                    if parts[0] != "core":
                        breaches.append(f"{where}: core/ includes {target}: core/ must not "
                                        f"depend on {parts[0]}/")
                    elif len(parts) >= 3 and parts[1] in rank and rank[parts[1]] > rank[stage]:
                        breaches.append(f"{where}: upward include: core/{stage} includes "
                                        f"{target} (stage {parts[1]} is above {stage})")
                elif parts[0] not in ALLOWED[here]:
                    breaches.append(f"{where}: {here}/ includes {target}: {here}/ may include "
                                    f"only {' and '.join(sorted(ALLOWED[here]))}/")
    return breaches


def main() -> int:
    root = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parent.parent
    breaches = check(root.resolve())
    for b in breaches:
        print(b)
    if breaches:
        print(f"check_layers: {len(breaches)} include(s) against the layering "
              f"(docs/architecture.md)", file=sys.stderr)
        return 1
    print("check_layers: includes follow the layering")
    return 0


if __name__ == "__main__":
    sys.exit(main())
