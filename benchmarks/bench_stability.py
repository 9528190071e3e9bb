"""Benchmark of the stability stage: cost per gamma point and per readings-map case.

Run: PYTHONPATH=. python benchmarks/bench_stability.py [--repeat N]
Prints measured times and ratios (no assertions). Unset OPENBLAS_CORETYPE/OPENBLAS_L2_SIZE
only inside the benchmark command if you want unpinned BLAS timings.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from hpu.analysis.equilibria import find_equilibria, operating_point
from hpu.analysis.linear import charpoly_exact, linearize_control, routh_hurwitz
from hpu.analysis.readings_map import case_overrides, run_case
from hpu.config import apply_overrides, load_config
from hpu.model.equations import jacobian, pack
from hpu.model.params import build_parameters


def timeit(f, n):
    f()  # warm-up (numba compilation, caches)
    t = time.perf_counter()
    for _ in range(n):
        f()
    return (time.perf_counter() - t) / n


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--repeat", type=int, default=20)
    n = ap.parse_args().repeat
    cfg = load_config()
    p = build_parameters(cfg)
    P = pack(p)
    eq = operating_point(0.88, p)
    A = jacobian(eq.x, eq.U, eq.mu_0, P)
    rows = {
        "complex-step jacobian": timeit(lambda: jacobian(eq.x, eq.U, eq.mu_0, P), 50 * n),
        "control.linearize": timeit(lambda: linearize_control(p, eq.x, eq.U, eq.mu_0), n),
        "numpy eigvals 9x9": timeit(lambda: np.linalg.eigvals(A), 50 * n),
        "Routh-Hurwitz (np.poly)": timeit(lambda: routh_hurwitz(list(np.poly(A))), 10 * n),
        "Routh-Hurwitz (exact)": timeit(lambda: routh_hurwitz(charpoly_exact(A)), max(n // 4, 1)),
        "all equilibria at one gamma": timeit(lambda: find_equilibria(0.88, p), n),
    }
    g = np.linspace(0.5, 1.3, 161)
    case = {"flux": "closed_form", "deadband": "neglected", "inertia": "J", "T_c": 6.0, "sigma": 1.0,
            "point": "refined", "case": 0}  # fmt: skip

    def parameters_of(c):
        return build_parameters(apply_overrides(cfg, case_overrides(c)))

    for derived in ("published", "recomputed"):  # the derived axis of the map: a recomputed case costs as a printed one
        c = case | {"derived": derived}
        rows[f"map case, derived {derived}"] = timeit(lambda c=c: run_case(c, g, parameters_of), max(n // 10, 1))
    base = rows["complex-step jacobian"]
    for name, t in rows.items():
        print(f"{name:32s} {t * 1e3:10.3f} ms   {t / base:8.1f} x jacobian")


if __name__ == "__main__":
    main()
