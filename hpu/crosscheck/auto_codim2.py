"""AUTO-07p two-parameter continuation of Hopf points (HB, ISW=2), against :mod:`hpu.analysis.codim2`.

The equations file is that of :mod:`hpu.crosscheck.auto07p` (scaled, shifted variables around
the operating equilibrium, the right-hand side generated from :func:`hpu.model.equations.rhs`)
with one change: the packed parameter of the second continuation parameter (T_c or sigma) is
AUTO's PAR(2). The equilibrium x_eq(gamma) does not depend on sigma or T_c, so the shift is
unchanged. Run 1 continues the equilibrium in gamma (PAR(1)) and detects the Hopf points;
run 2 restarts at the first one with ISW=2, ICP=[1, 2] and continues the Hopf curve in both
directions (JAC=-1: the exact state Jacobian of the generated code, parameter derivatives by
AUTO's differences).
"""

from __future__ import annotations

import os
import time
from pathlib import Path

import numpy as np
import pandas as pd

from hpu.crosscheck import auto07p
from hpu.model.equations import SIGMA, T_C
from hpu.model.params import Parameters

PACKED_INDEX = {"T_c": T_C, "sigma": SIGMA}


def equations_file(p: Parameters, parameter: str, scaling, gamma_start: float) -> str:
    """The equations file of :func:`hpu.crosscheck.auto07p.equations_file` with PAR(2) = ``parameter``."""
    src = auto07p.equations_file(p, scaling, gamma_start)
    k = PACKED_INDEX[parameter] + 1  # Fortran index
    head = "  integer :: i, k\n  gamma = PAR(1)\n"
    if src.count(head) != 1 or src.count("P_PACKED, fx)") != 1 or src.count("P_PACKED, dfdx") != 1:
        raise auto07p.AutoError("auto_codim2: the equations file of hpu.crosscheck.auto07p changed shape")
    src = src.replace(head, f"  integer :: i, k\n  double precision :: PV(size(P_PACKED))\n  gamma = PAR(1)\n"
                            f"  PV = P_PACKED\n  PV({k}) = PAR(2)\n")  # fmt: skip
    src = src.replace("P_PACKED, fx)", "PV, fx)").replace("P_PACKED, dfdx", "PV, dfdx")
    stp = "  PAR(1) = GAMMA_START\n"
    return src.replace(stp, stp + f"  PAR(2) = {float(getattr(p, parameter))!r}d0\n")


def build(p: Parameters, parameter: str, workdir, gamma_start: float) -> auto07p.AutoModel:
    """Write and compile the two-parameter equations file (as :func:`hpu.crosscheck.auto07p.build`)."""
    workdir = Path(workdir).resolve()
    workdir.mkdir(parents=True, exist_ok=True)
    scaling = auto07p.critical_scaling(p, gamma_start)
    name = f"hopf2_{parameter}"
    (workdir / f"{name}.f90").write_text(equations_file(p, parameter, scaling, gamma_start))
    libs = [str(x) for x in sorted((auto07p.auto_dir() / "lib").glob("*.o"))]
    auto07p._gfortran(["-O2", "-fopenmp", f"{name}.f90", *libs, "-o", f"{name}.exe"], workdir)
    return auto07p.AutoModel(p, workdir, workdir / f"{name}.exe", scaling, gamma_start)


def hopf_curve(
    p: Parameters,
    parameter: str,
    workdir: str | os.PathLike,
    gamma_window: tuple[float, float],
    gamma_bounds: tuple[float, float],
    a_bounds: tuple[float, float],
    eps: float = 1e-10,
    ds: float = 0.01,
    dsmax: float = 0.1,
    nmx: int = 2000,
) -> tuple[pd.DataFrame, float]:
    """AUTO's Hopf curve through the first Hopf point in ``gamma_window`` (searched from its top down).

    Returns the branch points (gamma, a, direction) and AUTO's wall time of the curve runs.
    """
    auto07p._require()
    am = build(p, parameter, workdir, gamma_window[1])
    settings = auto07p.AutoSettings(gamma_min=gamma_window[0], gamma_max=gamma_window[1], eps=eps)
    r1, hopf = auto07p.continue_equilibria(am, settings)
    if hopf.empty:
        raise auto07p.AutoError(f"auto_codim2: no Hopf point in gamma {gamma_window}")
    label = int(hopf.sort_values("gamma")["label"].iloc[0])
    rows, wall = [], 0.0
    for sign in (1.0, -1.0):
        c = dict(auto07p.BASE_CONSTANTS, IPS=1, IRS=label, ISW=2, ICP=[1, 2], JAC=-1, NMX=nmx, ISP=0, ILP=0,
                 EPSL=eps, EPSU=eps, EPSS=1e-8, DS=sign * ds, DSMIN=1e-8, DSMAX=dsmax, NTST=20, NCOL=4, IAD=0,
                 RL0=gamma_bounds[0], RL1=gamma_bounds[1], UZSTOP={2: list(a_bounds)})  # fmt: skip
        t0 = time.perf_counter()
        r = auto07p.run(am, c, restart=r1.fort8)
        wall += time.perf_counter() - t0
        b = r.branch
        a_col = b.columns[-1]  # the last real column: PAR(2), the other free parameter
        for _, row in b.iterrows():
            rows.append({"gamma": row["c0"], "a": row[a_col], "direction": int(sign), "point": int(row["point"])})
    return pd.DataFrame(rows), wall


def compare(auto_curve: pd.DataFrame, hpu_curve, a_bounds=None) -> pd.DataFrame:
    """hpu's gamma on the continued curve at each AUTO point's parameter value (Newton with a fixed)."""
    out = []
    for r in auto_curve.itertuples():
        if a_bounds is not None and not (a_bounds[0] <= r.a <= a_bounds[1]):
            continue
        g = hpu_curve.gamma_at(float(r.a), float(r.gamma))
        out.append({"a": r.a, "gamma_auto": r.gamma, "gamma_hpu": g, "diff": abs(g - r.gamma)})
    return pd.DataFrame(out)


def nearest_distance(auto_curve: pd.DataFrame, points: np.ndarray) -> np.ndarray:
    """Distance in (gamma, a) from each AUTO point to the nearest hpu branch point (a coarse sanity check)."""
    pa = auto_curve[["gamma", "a"]].to_numpy()
    return np.array([np.min(np.linalg.norm(points - q, axis=1)) for q in pa])
