#!/usr/bin/env python3
"""`nudge plan` at its defaults over seeds 1..N of bundled scenes, one run after another.

Usage: plan_seeds.py NUDGE_BINARY OUT.json SCENE[,SCENE...] [SEEDS=10] [LIMIT_S=30] [PLAN_ARGS]

PLAN_ARGS: more `nudge plan` options as one argument, e.g. '--bidirectional' (default none).

Per run (printed as a JSON line and written to OUT.json): status, search time (report.json's
time_s), wall and CPU time of the process, iterations, nodes, collision checks, and the
decoys moved (active parts the models/README.md table does not list as needing to move,
reported moved). Then a table per scene: solved count, median/min/max search time (a
failure counted as LIMIT_S), median CPU time, decoys moved over all seeds. Run two
binaries from one script (main's and a branch's) to compare them on the same machine.
"""
import json
import os
import re
import resource
import statistics
import subprocess
import sys
import tempfile
import time

MODELS = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'models')


def needed_parts():
    needed = {}
    with open(os.path.join(MODELS, 'README.md')) as f:
        for line in f:
            m = re.match(r'\| \[([\w-]+)\]\([^)]*\) \| \w+ \| \d+ \| (.*) \|', line)
            if m:
                needed[m.group(1)] = set(re.findall(r'([\w-]+) \(', m.group(2)))
    return needed


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    binary, out_json, scenes = sys.argv[1], sys.argv[2], sys.argv[3].split(',')
    seeds = int(sys.argv[4]) if len(sys.argv) > 4 else 10
    limit = sys.argv[5] if len(sys.argv) > 5 else '30'
    extra = sys.argv[6].split() if len(sys.argv) > 6 else []
    needed = needed_parts()
    rows = []
    scratch = tempfile.mkdtemp(prefix='plan_seeds_')
    for scene in scenes:
        for seed in range(1, seeds + 1):
            out = os.path.join(scratch, f'{scene}-{seed}')
            before = resource.getrusage(resource.RUSAGE_CHILDREN)
            t0 = time.time()
            p = subprocess.run([binary, 'plan', os.path.join(MODELS, scene, 'scene.yaml'), '-o', out,
                                '--seed', str(seed), '--time-limit', limit, '--no-pictures'] + extra,
                               capture_output=True, text=True)
            wall = time.time() - t0
            after = resource.getrusage(resource.RUSAGE_CHILDREN)
            cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
            try:
                with open(os.path.join(out, 'report.json')) as f:
                    d = json.load(f)
            except (OSError, ValueError):
                d = {'status': 'no report', 'parts': []}
            decoys = [q['name'] for q in d.get('parts', [])
                      if q.get('moved') and q['name'] not in needed.get(scene, set())]
            row = dict(scene=scene, seed=seed, status=d.get('status'), search_s=d.get('time_s'),
                       wall_s=wall, cpu_s=cpu, iterations=d.get('iterations'), nodes=d.get('nodes'),
                       checks=d.get('collision_checks'), decoys=decoys, rc=p.returncode)
            rows.append(row)
            print(json.dumps(row), flush=True)
            with open(out_json, 'w') as f:
                json.dump(rows, f)
    print('| scene | solved | median search s (min-max) | median CPU s | median iterations | decoys moved |')
    print('| --- | --- | --- | --- | --- | --- |')
    for scene in scenes:
        r = [x for x in rows if x['scene'] == scene]
        ok = [x for x in r if x['status'] == 'solved']
        t = [x['search_s'] if x['status'] == 'solved' else float(limit) for x in r]
        print(f"| {scene} | {len(ok)}/{len(r)} | {statistics.median(t):.2f} ({min(t):.2f}-{max(t):.2f}) | "
              f"{statistics.median([x['cpu_s'] for x in r]):.2f} | "
              f"{statistics.median([x['iterations'] or 0 for x in r]):.0f} | {sum(len(x['decoys']) for x in r)} |")


if __name__ == '__main__':
    main()
