"""A 2-D stability and amplitude map over (gamma, T_c): the scale-out case of the sweeps.

For each servomotor time constant T_c of the grid (one row), every gamma of the grid gets the
stability of the operating equilibrium (largest real part of its eigenvalues, Sec. "Local
analysis") and, where it is unstable, the peak-to-peak amplitudes of the cycle there, computed
by shooting at that very gamma (:func:`hpu.analysis.cycles.newton_orbit`).

The shooting is warm-started: each orbit starts from the orbit at the same gamma in
the previous row (extrapolated linearly in T_c from the two previous rows when it has them), or
else from the orbit at the neighbouring gamma of the same row (the row is swept outwards from its
middle). A row without any start (the first row of a chunk) or whose warm starts fail at some
gamma falls back to the cycle branch continued from the row's Hopf points
(:func:`hpu.analysis.cycle_branch.branches_from_hopf`) and starts from its nearest orbit, then
from the nearest orbit of the row by natural continuation. The amplitudes are those of orbits
converged to ``solver.newton_tol`` at the grid gammas, whichever start found them (they agree to
about 1e-9 relative). Where no shooting converges (a grid gamma on the steep end next to a Hopf
point) the amplitude is interpolated on the branch, and ``reason`` says so; where the branch does
not reach either, the status is "no cycle".
The rows of a chunk are consecutive in T_c, so that the warm starts carry along the chunk;
chunks are Snakemake wildcard jobs, gathered afterwards.
"""

from __future__ import annotations

import logging

import numpy as np

from hpu.analysis.cycle_branch import Continuation, branches_from_hopf
from hpu.analysis.cycles import Orbit, Solver, newton_orbit, orbit_at_gamma
from hpu.analysis.hopf import find_hopf_points
from hpu.analysis.operating import operating_point
from hpu.analysis.sweeps import gamma_grid
from hpu.model.equations import pack
from hpu.model.params import Parameters

COLUMNS = ("T_c", "gamma", "max_real", "stable", "amplitude_s", "amplitude_theta", "n_hopf", "status", "reason")
LOG = logging.getLogger(__name__)
MIN_AMPLITUDE = 1e-9  # peak-to-peak s below which a converged "orbit" is the equilibrium itself


def grid(spec: dict) -> tuple[np.ndarray, np.ndarray]:
    """The gamma and T_c grids of ``analysis.map2d``."""
    return gamma_grid(spec["gamma_grid"]), gamma_grid(spec["T_c_grid"])


def row_blocks(n_rows: int, n_chunks: int, chunk: int, key: str = "chunk") -> list[int]:
    """The rows of chunk ``chunk``: the ``chunk``-th of ``n_chunks`` consecutive blocks (sizes differ by one at most)."""
    if not 0 <= chunk < n_chunks:
        raise ValueError(f"{key}: chunk {chunk} is outside 0..{n_chunks - 1}")
    return [int(i) for i in np.array_split(np.arange(n_rows), n_chunks)[chunk]]


def map_row(
    p: Parameters, T_c: float, gammas: np.ndarray, solver: Solver, cont: Continuation, seeds: list | None = None
) -> list[dict]:
    """One row of the map at ``T_c``: stability at every gamma, the cycle's amplitude where unstable.

    ``seeds`` are the orbits of the previous rows (:func:`map_rows`), the warm starts; without them
    the row starts from its cycle branch. Each row dict carries the orbit found at its gamma under
    the key ``orbit`` (None elsewhere), which :func:`map_rows` passes on and drops.
    """
    q = p.replace(T_c=float(T_c))
    P = pack(q)
    rows = []
    for g in gammas:
        eq = operating_point(float(g), q, residual_tol=cont.residual_tol, P=P)
        if eq.status != "ok":
            rows.append(_point_row(T_c, g, np.nan, None, "failed", eq.reason or eq.status))
        else:
            rows.append(_point_row(T_c, g, eq.max_real, eq.stable, "ok", ""))
    try:
        hopf = find_hopf_points(
            q,
            np.linspace(gammas[0], gammas[-1], len(gammas)),
            xtol=cont.xtol,
            h_transversal=cont.h_transversal,
            h_forms=cont.h_forms,
            residual_tol=cont.residual_tol,
        )
    except Exception as exc:  # a failed row is recorded, not fatal to the sweep
        return [r | {"status": "failed", "reason": f"Hopf search: {type(exc).__name__}: {exc}"} for r in rows]
    for r in rows:
        r["n_hopf"] = len(hopf)
    unstable = [i for i, r in enumerate(rows) if r["stable"] is False]
    if not unstable:
        return rows
    orbits = _warm_orbits(q, gammas, unstable, solver, seeds or [], P) if seeds else {}
    missing = [i for i in unstable if i not in orbits]
    if missing:
        LOG.info("T_c = %.6g: %d of %d unstable gammas without a warm start: cycle branch from the Hopf points",
                 T_c, len(missing), len(unstable))  # fmt: skip
        _fill_from_branch(rows, orbits, missing, q, gammas, hopf, solver, cont, P)
    for i, o in orbits.items():
        rows[i] |= {"amplitude_s": o.amplitude_s, "amplitude_theta": o.amplitude_theta, "orbit": o}
    return rows


def _fill_from_branch(rows, orbits, missing, q, gammas, hopf, solver, cont, P) -> None:
    """The gammas ``missing`` from the row's cycle branch: shooting from its nearest orbit, else natural
    continuation from the nearest orbit found in the row (:func:`orbit_at_gamma`), else (the steep ends
    next to a Hopf point, where shooting at fixed gamma is ill-conditioned) the amplitude interpolated
    on the branch, as said in ``reason``; "no cycle" where the branch does not reach."""
    branch, failures = _branch_orbits(q, gammas, hopf, solver, cont)
    branch.sort(key=lambda o: o.gamma)
    for i in missing:
        if branch:
            o = _shoot(min(branch, key=lambda b: abs(b.gamma - gammas[i])), gammas[i], q, solver, P)
            if o is not None:
                orbits[i] = o
    for i in (i for i in missing if i not in orbits):
        g = float(gammas[i])
        o = None
        if orbits:
            j = min(orbits, key=lambda k: abs(gammas[k] - g))
            o = orbit_at_gamma(orbits[j].x0, orbits[j].T, float(gammas[j]), g, q, solver, P=P)
        if o is not None and o.status == "ok" and o.amplitude_s > MIN_AMPLITUDE:
            orbits[i] = o
        elif len(branch) >= 2 and branch[0].gamma <= g <= branch[-1].gamma:
            gs = [b.gamma for b in branch]
            rows[i] |= {"amplitude_s": float(np.interp(g, gs, [b.amplitude_s for b in branch])),
                        "amplitude_theta": float(np.interp(g, gs, [b.amplitude_theta for b in branch])),
                        "reason": "amplitude interpolated on the cycle branch: shooting at this gamma did not converge"}  # fmt: skip
        else:
            rows[i] |= {
                "status": "no cycle",
                "reason": "; ".join(failures) or "the cycle branches do not reach this gamma",
            }


def _shoot(start: Orbit, gamma: float, q: Parameters, solver: Solver, P, x0=None, T=None) -> Orbit | None:
    """The orbit at ``gamma`` by shooting from ``start`` (or from ``x0``, ``T``); None unless it converged off the equilibrium."""
    x0 = start.x0 if x0 is None else x0
    T = start.T if T is None else T
    o = newton_orbit(x0, T, float(gamma), q, solver, P=P)
    return o if o.status == "ok" and o.amplitude_s > MIN_AMPLITUDE else None


def _warm_orbits(q, gammas, unstable, solver, seeds, P) -> dict[int, Orbit]:
    """Orbits at the unstable gammas from the previous rows' orbits, swept outwards from the middle of the row."""
    prev = seeds[-1]
    before = seeds[-2] if len(seeds) > 1 else {}
    mid = unstable[len(unstable) // 2]
    orbits: dict[int, Orbit] = {}
    for sweep in ([i for i in unstable if i >= mid], [i for i in reversed(unstable) if i < mid]):
        last = None
        for i in sweep:
            o = None
            if i in prev and i in before:  # linear extrapolation in T_c from the two previous rows
                a, b = prev[i], before[i]
                o = _shoot(a, gammas[i], q, solver, P, x0=2 * a.x0 - b.x0, T=2 * a.T - b.T)
            if o is None and i in prev:
                o = _shoot(prev[i], gammas[i], q, solver, P)
            if o is None and last is not None:
                o = _shoot(last, gammas[i], q, solver, P)
            if o is not None:
                orbits[i] = o
                last = o
    return orbits


def _branch_orbits(q, gammas, hopf, solver, cont) -> tuple[list[Orbit], list[str]]:
    """The converged orbits of the cycle branches from the Hopf points (within the row's gamma range), and the failures."""
    ok, failures = [], []
    for o1, o2, br in branches_from_hopf([h.gamma for h in hopf], q, solver, cont, (gammas[0], gammas[-1])):
        if br is None:
            failures.append(f"no cycle start at gamma = {o1.gamma:.6f}: {(o1 if o1.status != 'ok' else o2).reason}")
            continue
        ok += [o for o in [o1, o2, *br] if o.status == "ok"]
    return ok, failures


def _point_row(T_c, gamma, max_real, stable, status, reason) -> dict:
    return {"T_c": float(T_c), "gamma": float(gamma), "max_real": float(max_real), "stable": stable,
            "amplitude_s": 0.0 if stable else np.nan, "amplitude_theta": 0.0 if stable else np.nan,
            "n_hopf": 0, "status": status, "reason": reason, "orbit": None}  # fmt: skip


def map_rows(p: Parameters, T_cs, gammas: np.ndarray, solver: Solver, cont: Continuation) -> list[dict]:
    """Consecutive rows at ``T_cs``, each warm-started from the orbits of the rows before it (:func:`map_row`)."""
    out, seeds = [], []
    for T_c in T_cs:
        rows = map_row(p, T_c, gammas, solver, cont, seeds)
        seeds = [*seeds[-1:], {i: r["orbit"] for i, r in enumerate(rows) if r["orbit"] is not None}]
        out += [{k: r[k] for k in COLUMNS} for r in rows]
    return out


def map_chunk(p: Parameters, spec: dict, chunk: int, solver: Solver, cont: Continuation) -> list[dict]:
    """All rows (T_c values) of chunk ``chunk`` of the map ``spec`` (config ``analysis.map2d``): a block of consecutive rows."""
    gammas, T_cs = grid(spec)
    rows = row_blocks(len(T_cs), spec["chunks"], chunk, "analysis.map2d.chunks")
    return map_rows(p, T_cs[rows], gammas, solver, cont)
