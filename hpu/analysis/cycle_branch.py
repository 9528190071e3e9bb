"""The cycle branch of the operating equilibrium as the pipeline computes it (results/cycles/).

From each Hopf point of the operating equilibrium a branch of periodic orbits is continued
(:func:`branches_from_hopf`, with :mod:`hpu.analysis.cycles`: the first orbits off the Hopf
point, then pseudo-arclength continuation in gamma); :func:`amplitude_branch` gives the rows of
results/cycles/amplitude.csv, :func:`respected_branch` the same family with the deadband
respected, :func:`convergence_rows` the amplitudes with the integration tolerance halved, and
:func:`orbit_samples` the samples of one orbit for its portrait (results/cycles/cycle_B.csv).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from hpu.analysis.cycles import Orbit, Solver, continue_branch, cycle_near_hopf, newton_orbit
from hpu.analysis.hopf import find_hopf_points
from hpu.analysis.integrator import integrate
from hpu.analysis.operating import operating_point
from hpu.model.equations import pack
from hpu.model.params import Parameters
from hpu.model.states import STATE_NAMES

AMPLITUDE_COLUMNS = [
    "gamma",
    "period",
    "amplitude_s",
    "amplitude_theta",
    "max_abs_floquet",
    "stable",
    "method",
    "status",
    "reason",
    "deadband",
    "residual",
    "trivial_multiplier_error",
]


@dataclass(frozen=True)
class Continuation:
    """Settings of the cycle branch (config ``analysis.cycles``).

    ``hopf_search`` is the (start, stop, num) grid on which the Hopf points are bracketed
    (Brent to ``xtol``, config ``analysis.stability.hopf.xtol``);
    ``start_amplitudes`` the scaled amplitudes of the first two orbits off each Hopf point
    (:func:`cycle_near_hopf`); the rest are the arguments of :func:`continue_branch`.
    """

    hopf_search: tuple[float, float, int]
    start_amplitudes: tuple[float, float]
    ds: float
    max_points: int
    weight_gamma: float
    gamma_bounds: tuple[float, float]
    amplitude_stop: float
    xtol: float
    h_transversal: float  # the Hopf points' central-difference steps (config ``analysis.stability.hopf``)
    h_forms: float
    residual_tol: float  # the refined equilibria of the Hopf search (config ``analysis.stability.residual_tol``)

    @classmethod
    def from_config(cls, analysis: dict) -> "Continuation":
        """The settings from the config's ``analysis`` section (``cycles``, ``stability.hopf.xtol``,
        ``stability.hopf.h_transversal``, ``stability.hopf.h_forms`` and ``stability.residual_tol``)."""
        cycles_cfg = analysis["cycles"]
        hs = cycles_cfg["hopf_search"]
        return cls(
            hopf_search=(float(hs["start"]), float(hs["stop"]), int(hs["num"])),
            start_amplitudes=tuple(float(e) for e in cycles_cfg["start_amplitudes"]),
            ds=float(cycles_cfg["ds"]),
            max_points=int(cycles_cfg["max_points"]),
            weight_gamma=float(cycles_cfg["weight_gamma"]),
            gamma_bounds=tuple(float(g) for g in cycles_cfg["gamma_bounds"]),
            amplitude_stop=float(cycles_cfg["amplitude_stop"]),
            xtol=float(analysis["stability"]["hopf"]["xtol"]),
            h_transversal=float(analysis["stability"]["hopf"]["h_transversal"]),
            h_forms=float(analysis["stability"]["hopf"]["h_forms"]),
            residual_tol=float(analysis["stability"]["residual_tol"]),
        )

    def hopf_points(self, p: Parameters) -> list:
        """The Hopf points of the operating equilibrium on ``hopf_search`` (:func:`hpu.analysis.hopf.find_hopf_points`)."""
        start, stop, num = self.hopf_search
        return find_hopf_points(p, np.linspace(start, stop, num), xtol=self.xtol, h_transversal=self.h_transversal,
                                h_forms=self.h_forms, residual_tol=self.residual_tol)  # fmt: skip


def branches_from_hopf(
    hopf_gammas, p: Parameters, solver: Solver, cont: Continuation, gamma_bounds=None, callback=None
) -> list[tuple[Orbit, Orbit, list[Orbit] | None]]:
    """One branch of cycles continued from each Hopf point (each resolves the steep end near its own start best).

    For each gamma_H: the first two orbits off the Hopf point (:func:`cycle_near_hopf` at the two
    ``start_amplitudes``) and the branch continued from them (:func:`continue_branch`, within
    ``gamma_bounds``, by default ``cont.gamma_bounds``); the branch is None when a start failed.
    ``callback(orbit)``, if given, is called on each new point of a branch (progress of a long run).
    """
    bounds = tuple(cont.gamma_bounds if gamma_bounds is None else gamma_bounds)
    e1, e2 = cont.start_amplitudes
    out = []
    for g_start in hopf_gammas:
        o1, o2 = cycle_near_hopf(g_start, p, solver, e1), cycle_near_hopf(g_start, p, solver, e2)
        if o1.status != "ok" or o2.status != "ok":
            out.append((o1, o2, None))
            continue
        br = continue_branch(o1, o2, p, solver, cont.ds, cont.max_points, bounds, cont.amplitude_stop,
                             cont.weight_gamma, callback=callback)  # fmt: skip
        out.append((o1, o2, br))
    return out


def orbit_row(o: Orbit, method: str, deadband: str) -> dict:
    """One row of results/cycles/amplitude.csv."""
    ok = o.status == "ok"
    return {
        "gamma": o.gamma,
        "period": o.T if ok else np.nan,
        "amplitude_s": o.amplitude_s,
        "amplitude_theta": o.amplitude_theta,
        "max_abs_floquet": o.max_abs_floquet if ok else np.nan,
        "stable": o.stable if ok else None,
        "method": method,
        "status": o.status,
        "reason": o.reason,
        "deadband": deadband,
        "residual": o.residual,
        "trivial_multiplier_error": abs(o.trivial_multiplier - 1.0) if ok else np.nan,
    }


def amplitude_branch(
    p: Parameters, solver: Solver, cont: Continuation, callback=None
) -> tuple[list[dict], list, list[Orbit]]:
    """The cycle branch of the operating equilibrium, from its Hopf points, by continuation.

    One branch is continued from each Hopf point (column ``branch``, :func:`branches_from_hopf`);
    both should join the two Hopf points, and each resolves the steep end near its own start best.
    Returns (rows, Hopf points, orbits). ``callback(orbit)``: see :func:`branches_from_hopf`.
    """
    deadband = p.deadband
    hopf = cont.hopf_points(p)
    rows: list[dict] = []
    orbits: list[Orbit] = []
    for h in hopf:
        rows.append(
            {
                "gamma": h.gamma,
                "period": 2 * np.pi / h.omega,
                "amplitude_s": 0.0,
                "amplitude_theta": 0.0,
                "max_abs_floquet": 1.0,
                "stable": None,
                "method": "hopf_point",
                "status": "ok",
                "reason": "eigenvalues of the equilibrium",
                "deadband": deadband,
                "residual": np.nan,
                "trivial_multiplier_error": np.nan,
            }
        )
    if not hopf:
        start, stop, _ = cont.hopf_search
        rows.append(
            {c: np.nan for c in AMPLITUDE_COLUMNS}
            | {
                "method": "continuation",
                "status": "no branch",
                "reason": f"no Hopf point of the operating equilibrium on gamma in [{start:g}, {stop:g}]",
                "deadband": deadband,
                "stable": None,
            }
        )
        return rows, hopf, orbits
    for k, (o1, o2, br) in enumerate(branches_from_hopf([h.gamma for h in hopf], p, solver, cont, callback=callback)):
        if br is None:
            rows.append(orbit_row(o1 if o1.status != "ok" else o2, "continuation", deadband) | {"branch": k + 1})
            continue
        orbits += br
        rows += [orbit_row(o, "continuation", deadband) | {"branch": k + 1} for o in br]
    return rows, hopf, orbits


def cycles_at_gammas(p: Parameters, solver: Solver, cont: Continuation, gammas, callback=None) -> list[Orbit | None]:
    """The periodic orbits of the operating equilibrium's branch at each of ``gammas``.

    Continues the branch from the Hopf points once (:func:`amplitude_branch`), takes the
    converged orbit nearest each gamma and corrects it by shooting at that gamma
    (:func:`newton_orbit`). None where the branch has no converged orbit. ``callback(orbit)``: each
    new point of the branch (:func:`branches_from_hopf`).
    """
    _, _, orbits = amplitude_branch(p, solver, cont, callback)
    ok = [o for o in orbits if o.status == "ok"]
    if not ok:
        return [None for _ in gammas]
    out = []
    for gamma in gammas:
        near = min(ok, key=lambda o: abs(o.gamma - gamma))
        out.append(newton_orbit(near.x0, near.T, float(gamma), p, solver))
    return out


def respected_branch(p: Parameters, solver: Solver, cont: Continuation, start: Orbit) -> list[dict]:
    """Cycles with the deadband respected, from ``start`` (a cycle of the neglected-deadband model).

    Newton at the gamma of ``start`` with ``p.replace(deadband="respected")``; then continuation
    both ways (``cont.max_points // 2`` points each).
    """
    p = p.replace(deadband="respected")
    o = newton_orbit(start.x0, start.T, start.gamma, p, solver)
    if o.status != "ok":
        return [orbit_row(o, "continuation", "respected")]
    rows = [orbit_row(o, "continuation", "respected")]
    for sign in (+1, -1):
        g2 = o.gamma + sign * 2e-4
        o2 = newton_orbit(o.x0, o.T, g2, p, solver)
        if o2.status != "ok":
            rows.append(orbit_row(o2, "continuation", "respected"))
            continue
        br = continue_branch(o, o2, p, solver, cont.ds, cont.max_points // 2, tuple(cont.gamma_bounds),
                             cont.amplitude_stop, cont.weight_gamma)  # fmt: skip
        rows += [orbit_row(b, "continuation", "respected") for b in br[1:]]
    return rows


def convergence_rows(p: Parameters, solver: Solver, gammas, orbits: list[Orbit]) -> list[dict]:
    """Amplitudes at ``gammas`` with the tolerance as set and halved (relative change)."""
    good = [o for o in orbits if o.status == "ok"]
    rows = []
    for g in gammas:
        if not good:
            break
        near = min(good, key=lambda o: abs(o.gamma - g))
        a = newton_orbit(near.x0, near.T, g, p, solver)
        b = newton_orbit(a.x0, a.T, g, p, solver.halved()) if a.status == "ok" else a
        rows.append(
            {
                "gamma": g,
                "rtol": solver.rtol,
                "amplitude_s": a.amplitude_s,
                "amplitude_s_halved": b.amplitude_s,
                "amplitude_theta": a.amplitude_theta,
                "amplitude_theta_halved": b.amplitude_theta,
                "rel_change_s": abs(b.amplitude_s - a.amplitude_s) / a.amplitude_s,
                "rel_change_theta": abs(b.amplitude_theta - a.amplitude_theta) / a.amplitude_theta,
                "period": a.T,
                "period_halved": b.T,
                "status": a.status if a.status != "ok" else b.status,
            }
        )
    return rows


def orbits_table(orbits: list[Orbit]):
    """The converged orbits as a table (results/cycles/orbits.parquet): gamma, period and a point x0 on each."""
    import pandas as pd

    good = [o for o in orbits if o.status == "ok"]
    table = (
        pd.DataFrame([o.x0 for o in good], columns=list(STATE_NAMES))
        if good
        else pd.DataFrame(columns=list(STATE_NAMES))
    )
    table.insert(0, "gamma", [o.gamma for o in good])
    table.insert(1, "period", np.array([o.T for o in good], float))
    return table


def nearest_cycle(orbits, gamma: float) -> list[tuple[float, float, np.ndarray]]:
    """The computed cycle nearest ``gamma`` in an orbits table (:func:`orbits_table`), as a start for shooting.

    A list of one (gamma_c, period_c, x_c), or empty when the table is.
    """
    if not len(orbits):
        return []
    k = int(np.argmin(np.abs(orbits["gamma"].to_numpy() - gamma)))
    return [
        (
            float(orbits.loc[k, "gamma"]),
            float(orbits.loc[k, "period"]),
            orbits.loc[k, list(STATE_NAMES)].to_numpy(float),
        )
    ]


def cycle_at(orbits, gamma: float, p: Parameters, solver: Solver) -> Orbit:
    """The cycle at exactly ``gamma``: shooting (:func:`hpu.analysis.cycles.newton_orbit`) from the computed
    orbit nearest ``gamma`` (:func:`nearest_cycle`; ValueError if ``orbits`` is empty). The branch's orbits
    sit at the continuation's steps, not at a given gamma; its ``status`` says whether the shooting converged."""
    near = nearest_cycle(orbits, gamma)
    if not near:
        raise ValueError(f"no computed orbit to start the cycle at gamma = {gamma} from")
    _, T0, x0 = near[0]
    return newton_orbit(np.asarray(x0, float), T0, gamma, p, solver)


def orbit_samples(orbits, gamma: float, p: Parameters, solver: Solver, n_periods: float, n: int):
    """The periodic orbit at ``gamma`` (:func:`cycle_at`), sampled over ``n_periods`` periods for a portrait,
    and the operating equilibrium at ``gamma`` (config ``analysis.cycles.portrait``: ``periods`` and ``samples``,
    Fig. cycle_B).

    Returns a DataFrame with the states (:data:`hpu.model.equations.STATE_NAMES`), ``t``, ``gamma``,
    ``period`` and ``kind``: ``n`` rows of kind "orbit" (integrated from the orbit's initial state with
    ``solver``'s tolerances) and one of kind "equilibrium" (the operating point, ``t`` nan). ValueError when
    the shooting does not converge.
    """
    orbit = cycle_at(orbits, gamma, p, solver)
    if orbit.status != "ok":
        raise ValueError(f"the cycle at gamma = {gamma} did not converge: {orbit.reason}")
    g, T = float(gamma), float(orbit.T)
    op = operating_point(g, p)
    t = np.linspace(0.0, n_periods * T, n)
    x0 = np.asarray(orbit.x0, dtype=float)
    _, X, _ = integrate(x0, t[-1], op.U, op.mu_0, pack(p), solver.rtol, solver.rtol * solver.scale, t_out=t)
    rows = pd.DataFrame(X, columns=list(STATE_NAMES)).assign(t=t, kind="orbit")
    eq = pd.DataFrame([op.x], columns=list(STATE_NAMES)).assign(t=np.nan, kind="equilibrium")
    return pd.concat([rows, eq], ignore_index=True).assign(gamma=g, period=T)
