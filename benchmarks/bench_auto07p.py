"""Wall time of AUTO-07p's cycle continuation from one Hopf point to the other (issue 8).

Prints the time of the IPS=2 run that starts at the upper Hopf point of the default
reading and stops at the lower one, with the discretisation and tolerances of
``analysis.auto07p`` in config.yaml, no user points (UZR) and one OpenMP thread. The
lead compares it with hpu's own continuation of the same branch (hpu.cycles).

Usage: ``PYTHONPATH=. python benchmarks/bench_auto07p.py [--repeat N]``
"""

from __future__ import annotations

import argparse
import tempfile
import time

from hpu import auto07p
from hpu.config import load_config
from hpu.params import build_parameters


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3, help="number of timed runs (the minimum is reported)")
    args = ap.parse_args()
    reason = auto07p.missing_reason()
    if reason is not None:
        raise SystemExit(f"bench_auto07p: cannot run: {reason}")
    config = load_config()
    sec = config["analysis"]["auto07p"]
    s = auto07p.AutoSettings.from_config({k: sec[k] for k in auto07p.AutoSettings.__dataclass_fields__})
    p = build_parameters(config)
    with tempfile.TemporaryDirectory() as wd:
        t0 = time.perf_counter()
        am = auto07p.build(p, wd)
        t_build = time.perf_counter() - t0
        eq, hopf = auto07p.continue_equilibria(am, s)
        if len(hopf) != 2:
            raise SystemExit(f"bench_auto07p: expected 2 Hopf points, AUTO found {len(hopf)}")
        h = hopf.sort_values("gamma", ascending=False)
        times, n_points = [], 0
        for _ in range(args.repeat):
            run, _ = auto07p.continue_cycles(am, eq, int(h["label"].iloc[0]), s, gamma_stop=float(h["gamma"].iloc[1]))
            times.append(run.wall_time)
            n_points = len(run.branch)
    print(f"AUTO-07p build (codegen + gfortran): {t_build:.2f} s")
    print(f"AUTO-07p equilibria with Hopf detection: {eq.wall_time:.3f} s")
    print(
        f"AUTO-07p cycles, Hopf gamma={h['gamma'].iloc[0]:.7f} -> {h['gamma'].iloc[1]:.7f}: "
        f"{min(times):.3f} s (min of {args.repeat}; {n_points} points, NTST={s.ntst}, NCOL={s.ncol}, "
        f"EPSL=EPSU={s.eps:g}, OMP_NUM_THREADS=1)"
    )


if __name__ == "__main__":
    main()
