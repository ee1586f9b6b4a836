#!/usr/bin/env python3
"""Do two nudge builds plan the bundled scenes alike? Timings aside.

    tools/dev/compare_reports.py BIN_A BIN_B [--seed N] [--max-iterations N] [--needed]

Runs `BIN plan models/<scene>/scene.yaml --seed N --max-iterations N --time-limit 0
--threads 1 --no-pictures` with each binary on every bundled scene (models/*/scene.yaml),
the search stopped by its iteration count so that a run is a function of the scene, the
options and the seed, and compares what the two wrote: the exit code, path.csv byte for
byte, and report.json with the timing fields left out (every key named time_s or
total_time_s, at any depth: the report's header comment in core/analysis/plan_report.h
lists them). Prints one line per scene and each difference (its JSON path and both
values); exits 1 when any scene differs, 0 when all agree. Meant for a change that must
not change behaviour, such as a move of files (issue 19): compare a build of the commit
before with one after.
"""
import argparse
import json
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent.parent
TIMINGS = {"time_s", "total_time_s"}


def without_timings(value):
    if isinstance(value, dict):
        return {k: without_timings(v) for k, v in value.items() if k not in TIMINGS}
    if isinstance(value, list):
        return [without_timings(v) for v in value]
    return value


def differences(a, b, where="report.json"):
    if isinstance(a, dict) and isinstance(b, dict):
        for key in sorted(set(a) | set(b)):
            if key not in a or key not in b:
                yield f"{where}.{key}: only in {'A' if key in a else 'B'}"
            else:
                yield from differences(a[key], b[key], f"{where}.{key}")
    elif isinstance(a, list) and isinstance(b, list) and len(a) == len(b):
        for i, (x, y) in enumerate(zip(a, b)):
            yield from differences(x, y, f"{where}[{i}]")
    elif a != b or type(a) is not type(b):
        yield f"{where}: A {json.dumps(a)[:200]}, B {json.dumps(b)[:200]}"


def run(binary, scene, out, args):
    cmd = [binary, "plan", str(scene), "-o", str(out), "--seed", str(args.seed),
           "--max-iterations", str(args.max_iterations), "--time-limit", "0", "--threads", "1",
           "--no-pictures"] + (["--needed"] if args.needed else [])
    code = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    report = out / "report.json"
    return (code.returncode,
            json.loads(report.read_text()) if report.exists() else None,
            (out / "path.csv").read_bytes() if (out / "path.csv").exists() else None,
            code.stderr)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("bin_a")
    parser.add_argument("bin_b")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--max-iterations", type=int, default=5000)
    parser.add_argument("--needed", action="store_true", help="also run the --needed test")
    args = parser.parse_args()
    scenes = sorted(ROOT.glob("models/*/scene.yaml"))
    if not scenes:
        sys.exit(f"no models/*/scene.yaml under {ROOT}")
    differing = 0
    with tempfile.TemporaryDirectory() as scratch:
        for scene in scenes:
            a = run(args.bin_a, scene, Path(scratch) / scene.parent.name / "a", args)
            b = run(args.bin_b, scene, Path(scratch) / scene.parent.name / "b", args)
            found = []
            if a[0] != b[0]:
                found.append(f"exit code: A {a[0]}, B {b[0]}")
            if a[1] is None or b[1] is None:
                found.append(f"report.json missing: A {a[1] is not None}, B {b[1] is not None}"
                             f" ({(a[3] or b[3]).strip()[:300]})")
            else:
                found += differences(without_timings(a[1]), without_timings(b[1]))
            if a[2] != b[2]:
                found.append("path.csv differs")
            status = b[1]["status"] if b[1] else "no report"
            print(f"{scene.parent.name}: {'same' if not found else 'DIFFERENT'} "
                  f"(exit {b[0]}, {status})")
            for line in found:
                print("  " + line)
            differing += bool(found)
    print(f"{len(scenes) - differing} of {len(scenes)} scenes give the same report")
    return 1 if differing else 0


if __name__ == "__main__":
    sys.exit(main())
