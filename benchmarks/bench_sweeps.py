"""The sweeps before and after the warm start, batching and event termination, side by side in one run.

"Before" is another checkout of hpu (``--before``, e.g. a worktree of ``main``), "after" this
one. Each workload runs in a fresh process of each checkout (numba caches warmed by a short
untimed run first), the two alternating ``--repeats`` times, so that both see the same load; the
script prints the median wall times and their ratio. Workloads:

* ``hidden``: the whole hidden-oscillation search (all chunks of ``analysis.cycles.hidden``,
  shooting confirmations included), before: fixed t_end, serial; after: event-terminated,
  batched on ``--threads`` cores (the classifications are compared, and must be identical);
* ``brute``: the brute-force amplitude runs at the gammas of ``analysis.cycles.brute_force``;
* ``stability``: the paper's 1000 s transient test of stability (all chunks), batched after;
* ``map2d``: ``--map-rows`` consecutive rows of the 2-D map (``analysis.map2d``) from the middle of the
  T_c grid (0: the whole map, 12,100 points), in one process (the classes of every point are compared).

Usage: ``PYTHONPATH=. python benchmarks/bench_sweeps.py --before <checkout> [--repeats 3] [--orbits
results/cycles/orbits.parquet]`` (the measurements of ``README.md`` used the orbits of the baseline build).
On a loaded machine only the ratios mean something; unset OPENBLAS_CORETYPE /
OPENBLAS_L2_SIZE only in this command.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
WORKER = Path(__file__).resolve().with_name("sweep_worker.py")
WORKLOADS = ("hidden", "brute", "stability", "map2d")


def run(root: Path, workload: str, threads: int, map_rows: int, warm: bool = False, orbits: Path = Path()) -> dict:
    env = dict(os.environ, PYTHONPATH=str(root), HPU_BENCH_ORBITS=str(orbits))
    cmd = [sys.executable, str(WORKER), workload, str(threads), str(map_rows)] + (["warm"] if warm else [])
    res = subprocess.run(cmd, cwd=root, env=env, capture_output=True, text=True)
    if res.returncode != 0:
        raise SystemExit(f"bench_sweeps: {workload} in {root} failed:\n{res.stderr[-3000:]}")
    return json.loads(res.stdout.strip().splitlines()[-1])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--before", type=Path, required=True, help="root of the checkout to compare against")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--map-rows", type=int, default=3)
    ap.add_argument("--orbits", type=Path, default=ROOT / "results" / "cycles" / "orbits.parquet",
                    help="orbits.parquet of a build (the computed cycles the hidden search starts on)")  # fmt: skip
    ap.add_argument("--workloads", nargs="+", default=list(WORKLOADS), choices=WORKLOADS)
    args = ap.parse_args()
    roots = {"before": args.before.resolve(), "after": ROOT}
    for w in args.workloads:
        for root in roots.values():  # warm the numba caches of both checkouts
            run(root, w, args.threads, 1, warm=True, orbits=args.orbits)
        times = {"before": [], "after": []}
        results = {}
        for _ in range(args.repeats):
            for name, root in roots.items():
                r = run(root, w, args.threads, args.map_rows, orbits=args.orbits)
                times[name].append(r["seconds"])
                results[name] = r
        med = {k: float(np.median(v)) for k, v in times.items()}
        pair = np.array(times["before"]) / np.array(times["after"])
        extra = {k: v for k, v in results["after"].items() if k not in ("seconds", "classes")}
        if "classes" in results["after"]:
            extra["n_classes"] = len(results["after"]["classes"])
        same = results["before"].get("classes") == results["after"].get("classes")
        print(f"{w}: before {med['before']:.1f} s, after {med['after']:.1f} s, speed-up "
              f"{med['before'] / med['after']:.2f}x (per pair {pair.min():.2f} .. {pair.max():.2f}); "
              f"{'same classes; ' if w in ('hidden', 'map2d') and same else ''}{extra}", flush=True)  # fmt: skip
        if w in ("hidden", "map2d") and not same:
            print("  CLASSES DIFFER:", results["before"].get("classes"), results["after"].get("classes"))


if __name__ == "__main__":
    main()
