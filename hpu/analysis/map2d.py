"""A 2-D stability and amplitude map over (gamma, T_c): the scale-out case of the sweeps.

For each servomotor time constant T_c of the grid (one row), every gamma of the grid gets the
stability of the operating equilibrium (largest real part of its eigenvalues, Sec. "Local
analysis") and, where a cycle exists, its amplitude: the cycle branch is continued from the
row's Hopf points (:mod:`hpu.analysis.cycles`, shooting and pseudo-arclength continuation) and its
peak-to-peak amplitudes are interpolated onto the gamma grid. Rows are independent, so the
map is split into chunks of rows (Snakemake wildcard jobs) and gathered.
"""

from __future__ import annotations

import numpy as np

from hpu.analysis.cycle_branch import Continuation, branches_from_hopf
from hpu.analysis.cycles import Solver
from hpu.analysis.hopf import find_hopf_points
from hpu.analysis.operating import operating_point
from hpu.analysis.sweeps import chunk_indices, gamma_grid
from hpu.model.params import Parameters

COLUMNS = ("T_c", "gamma", "max_real", "stable", "amplitude_s", "amplitude_theta", "n_hopf", "status", "reason")


def grid(spec: dict) -> tuple[np.ndarray, np.ndarray]:
    """The gamma and T_c grids of ``analysis.map2d``."""
    return gamma_grid(spec["gamma_grid"]), gamma_grid(spec["T_c_grid"])


def map_row(p: Parameters, T_c: float, gammas: np.ndarray, solver: Solver, cont: Continuation) -> list[dict]:
    """One row of the map at ``T_c``: stability at every gamma, amplitude where the branch reaches."""
    q = p.replace(T_c=float(T_c))
    rows = []
    for g in gammas:
        eq = operating_point(float(g), q, refined=True)
        if eq.status != "ok":
            rows.append(_row(T_c, g, np.nan, None, "failed", eq.reason or eq.status))
        else:
            rows.append(_row(T_c, g, eq.max_real, eq.stable, "ok", ""))
    try:
        hopf = find_hopf_points(q, np.linspace(gammas[0], gammas[-1], len(gammas)), xtol=1e-10)
    except Exception as exc:  # a failed row is recorded, not fatal to the sweep
        return [r | {"status": "failed", "reason": f"Hopf search: {type(exc).__name__}: {exc}"} for r in rows]
    for r in rows:
        r["n_hopf"] = len(hopf)
    if not hopf:
        return rows
    ok, failures = [], []
    for o1, o2, br in branches_from_hopf([h.gamma for h in hopf], q, solver, cont, (gammas[0], gammas[-1])):
        if br is None:
            failures.append(f"no cycle start at gamma = {o1.gamma:.6f}: {(o1 if o1.status != 'ok' else o2).reason}")
            continue
        ok += [o for o in [o1, o2, *br] if o.status == "ok"]
    ok.sort(key=lambda o: o.gamma)
    gs = np.array([o.gamma for o in ok])
    a_s = np.array([o.amplitude_s for o in ok])
    a_t = np.array([o.amplitude_theta for o in ok])
    for r in rows:
        if len(ok) >= 2 and gs[0] <= r["gamma"] <= gs[-1]:
            r["amplitude_s"] = float(np.interp(r["gamma"], gs, a_s))
            r["amplitude_theta"] = float(np.interp(r["gamma"], gs, a_t))
        elif r["stable"] is False:  # unstable, but no computed cycle covers it: say so
            r["status"] = "no cycle"
            r["reason"] = "; ".join(failures) or "the cycle branches do not reach this gamma"
    return rows


def _row(T_c, gamma, max_real, stable, status, reason) -> dict:
    return {"T_c": float(T_c), "gamma": float(gamma), "max_real": float(max_real), "stable": stable,
            "amplitude_s": 0.0 if stable else np.nan, "amplitude_theta": 0.0 if stable else np.nan,
            "n_hopf": 0, "status": status, "reason": reason}  # fmt: skip


def map_chunk(p: Parameters, spec: dict, chunk: int, solver: Solver, cont: Continuation) -> list[dict]:
    """All rows (T_c values) of chunk ``chunk`` of the map ``spec`` (config ``analysis.map2d``)."""
    gammas, T_cs = grid(spec)
    out = []
    for i in chunk_indices(len(T_cs), spec["chunks"], chunk, "analysis.map2d.chunks"):
        out += map_row(p, T_cs[i], gammas, solver, cont)
    return out
