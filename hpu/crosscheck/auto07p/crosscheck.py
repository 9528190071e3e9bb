"""The cross-check of one reading: AUTO-07p's Hopf points and cycle family against hpu's.

The hpu side is deliberately small and independent of :mod:`hpu.analysis.cycles`: the Hopf
gammas by bracketing the critical eigenvalue (:func:`reference_hopf_points`) and simple
shooting with SciPy's DOP853 (:func:`reference_orbit`), started from AUTO's orbits.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from hpu.analysis.hopf import critical_real_part, hopf_points
from hpu.analysis.operating import operating_point
from hpu.crosscheck.auto07p.continuation import (
    AMPLITUDE_COLUMNS,
    AutoSettings,
    compare_amplitude,
    continue_cycles,
    continue_equilibria,
    nontrivial_floquet,
)
from hpu.crosscheck.auto07p.equations import build, operating_equilibrium
from hpu.crosscheck.auto07p.tool import require_auto
from hpu.model import equations as model
from hpu.model.params import Parameters


def critical_eigenvalue(p: Parameters, gamma: float, residual_tol: float) -> complex:
    """The critical eigenvalue (:func:`hpu.analysis.hopf.critical_real_part`) at x_eq(gamma) refined to
    ``residual_tol`` (config ``analysis.stability.residual_tol``)."""
    operating_equilibrium(p, gamma)  # raises where the balance saturates
    return complex(*critical_real_part(gamma, p, residual_tol=residual_tol))


def reference_hopf_points(
    p: Parameters, gamma_grid, xtol: float, gamma_min: float, gamma_max: float, residual_tol: float
) -> list[float]:
    """hpu's Hopf gammas in [gamma_min, gamma_max]: :func:`hpu.analysis.hopf.hopf_points` on the
    points of ``gamma_grid`` in that window (Brent to ``xtol``, equilibria refined to ``residual_tol``).
    Independent of AUTO: complex-step Jacobian and LAPACK eigenvalues."""
    g = np.asarray(gamma_grid, dtype=float)
    return hopf_points(p, g[(g >= gamma_min) & (g <= gamma_max)], xtol, residual_tol=residual_tol)


@dataclass
class ShootingOrbit:
    """A periodic orbit of hpu.model.equations.rhs by simple shooting."""

    gamma: float
    period: float
    x0: np.ndarray
    residual: float
    floquet: np.ndarray
    amplitude_s: float
    amplitude_theta: float

    @property
    def max_abs_floquet(self) -> float:
        """The largest nontrivial Floquet multiplier modulus."""
        return nontrivial_floquet(self.floquet)

    @property
    def stable(self) -> bool:
        """Every nontrivial multiplier inside the unit circle."""
        return self.max_abs_floquet < 1.0


def reference_orbit(
    p: Parameters, gamma: float, x0: np.ndarray, T0: float, rtol: float, newton_tol: float, maxiter: int
) -> ShootingOrbit:
    """Simple shooting with Newton on (x(0) with s(0) = 0, T): phi_T(x0) = x0.

    Integrates the state and its variational equation with DOP853 (``rtol``, atol = rtol
    times the state's scale) on hpu.model.equations.rhs / hpu.model.equations.jacobian. Newton stops
    when the residual max |phi_T(x0) - x0| / scale is below ``newton_tol`` or after ``maxiter`` steps
    (config ``analysis.auto07p.shooting``). The initial guess (x0, T0) only starts Newton; the converged
    orbit depends on hpu's equations alone.
    """
    from scipy.integrate import solve_ivp

    op = operating_point(gamma, p)
    U, mu_0 = op.U, op.mu_0
    P = model.pack(p)
    scale = np.maximum(np.abs(operating_equilibrium(p, gamma)), 1e-3)
    n = p.n_states
    atol = np.concatenate([rtol * scale, np.full(n * n, rtol)])

    def var(t, z):
        x = z[:n]
        Phi = z[n:].reshape(n, n)
        return np.concatenate([model.rhs(x, U, mu_0, P), (model.jacobian(x, U, mu_0, P) @ Phi).ravel()])

    def flow(x, T, dense=False):
        z0 = np.concatenate([x, np.eye(n).ravel()])
        return solve_ivp(var, (0.0, T), z0, method="DOP853", rtol=rtol, atol=atol, dense_output=dense)

    x, T = np.array(x0, dtype=float), float(T0)
    x[1] = 0.0
    free = [k for k in range(n) if k != 1]
    res = np.inf
    for _ in range(maxiter):
        sol = flow(x, T)
        xT = sol.y[:n, -1]
        M = sol.y[n:, -1].reshape(n, n)
        r = xT - x
        res = float(np.max(np.abs(r) / scale))
        if res < newton_tol:
            break
        A = np.column_stack([(M - np.eye(n))[:, free], model.rhs(xT, U, mu_0, P)])
        dz = np.linalg.solve(A, -r)
        x[free] += dz[:-1]
        T += dz[-1]
    sol = flow(x, T, dense=True)
    M = sol.y[n:, -1].reshape(n, n)
    tt = np.linspace(0.0, T, 8001)
    xs = sol.sol(tt)[:n]

    def p2p(v):
        return _refined_extreme(tt, v, +1) - _refined_extreme(tt, v, -1)

    return ShootingOrbit(gamma, T, x, res, np.linalg.eigvals(M), p2p(xs[1]), p2p(xs[0]))


def _refined_extreme(t, v, sign):
    """Max (sign=+1) or min (sign=-1) of samples ``v`` refined by a parabola through the extreme sample."""
    i = int(np.argmax(sign * v))
    i = min(max(i, 1), len(v) - 2)
    y0, y1, y2 = v[i - 1], v[i], v[i + 1]
    den = y0 - 2 * y1 + y2
    if den == 0:
        return float(y1)
    d = 0.5 * (y0 - y2) / den
    return float(y1 - 0.25 * (y0 - y2) * d)


@dataclass
class CrossCheck:
    """AUTO-07p against hpu for one reading."""

    reading: str
    hopf: pd.DataFrame  # reading, source (auto|hpu), gamma, omega
    auto_cycles: pd.DataFrame  # AMPLITUDE_COLUMNS + margins, AUTO's user points
    hpu_cycles: pd.DataFrame  # AMPLITUDE_COLUMNS + residual, status: hpu's shooting at some of those gammas
    differences: pd.DataFrame  # compare_amplitude(hpu_cycles, auto_cycles)
    cycle_wall_time: float  # AUTO's cycle continuation, Hopf point to Hopf point [s]


@dataclass(frozen=True)
class CrossCheckSettings:
    """What the cross-check of each reading runs (config ``analysis.auto07p`` and ``analysis.stability.hopf``)."""

    auto: AutoSettings
    n_gammas: int  # AUTO user points, evenly spaced strictly between the two Hopf points
    n_shooting: int  # hpu's reference shooting at this many of them
    hopf_grid: np.ndarray  # hpu's Hopf search: the gamma grid of its brackets ...
    xtol: float  # ... and its Brent tolerance in gamma
    shooting: dict  # hpu's reference shooting (config ``analysis.auto07p.shooting``): rtol, newton_tol, max_iter,
    # and the residual an orbit must reach to count (max |phi_T(x0) - x0| / scale)
    residual_tol: float  # the refined equilibria of hpu's Hopf search (config ``analysis.stability.residual_tol``)
    agreement: dict  # what the cross-check requires (config ``analysis.auto07p.agreement``): the Hopf gammas'
    # absolute difference (hopf_gamma), the relative differences of the periods and the amplitudes
    match_gamma: (
        float  # an hpu orbit and an AUTO row within this in gamma are one point (``analysis.auto07p.match_gamma``)
    )


def crosscheck(p: Parameters, reading: str, s: CrossCheckSettings, workdir: str | os.PathLike) -> CrossCheck:
    """Equilibria with Hopf detection and the cycle family from Hopf point to Hopf point, in AUTO and in hpu.

    AUTO writes user points at ``s.n_gammas`` gammas evenly spaced strictly between the two
    Hopf points it finds; hpu's simple shooting (:func:`reference_orbit`) is run at
    ``s.n_shooting`` of them, started from AUTO's orbit. hpu's Hopf points are
    :func:`reference_hopf_points` on ``s.hopf_grid`` (Brent to ``s.xtol``). If AUTO does not find exactly
    two Hopf points, the cycle tables are empty and the Hopf table says so.
    """
    am = build(p, Path(workdir), s.auto.gamma_max)
    eq, hopf_auto = continue_equilibria(am, s.auto)
    ref = reference_hopf_points(p, s.hopf_grid, s.xtol, s.auto.gamma_min, s.auto.gamma_max, s.residual_tol)
    hopf = pd.concat(
        [
            hopf_auto.assign(reading=reading, source="auto07p")[["reading", "source", "gamma", "omega"]],
            pd.DataFrame(
                {
                    "reading": reading,
                    "source": "hpu",
                    "gamma": ref,
                    "omega": [critical_eigenvalue(p, g, s.residual_tol).imag for g in ref],
                }
            ),
        ],
        ignore_index=True,
    )
    empty = pd.DataFrame(columns=[*AMPLITUDE_COLUMNS, "status"])
    if len(hopf_auto) != 2:
        hopf["status"] = f"AUTO found {len(hopf_auto)} Hopf points, the cycle cross-check needs 2"
        return CrossCheck(reading, hopf, empty, empty, empty, float("nan"))
    hopf["status"] = "ok"
    h = hopf_auto.sort_values("gamma", ascending=False)
    g_hi, g_lo = float(h["gamma"].iloc[0]), float(h["gamma"].iloc[1])
    gammas = g_lo + (g_hi - g_lo) * (np.arange(1, s.n_gammas + 1) / (s.n_gammas + 1))
    cyc, table = continue_cycles(am, eq, int(h["label"].iloc[0]), s.auto, gammas=gammas, gamma_stop=g_lo)
    table.insert(0, "reading", reading)
    idx = np.unique(np.linspace(0, len(table) - 1, s.n_shooting).round().astype(int)) if len(table) else []
    rows = []
    for i in idx:
        row = table.iloc[i]
        if row["status"] != "ok":
            rows.append({"reading": reading, "gamma": row["gamma"], "status": "no AUTO orbit to start from"})
            continue
        sol = next(x for x in cyc.solutions if x.label == row["label"])
        X = np.array([am.x_of(y, sol.par[0]) for y in sol.y])
        try:
            sh = s.shooting
            x0, T0 = X[int(np.argmin(np.abs(X[:, 1])))], float(row["period"])
            orb = reference_orbit(p, float(row["gamma"]), x0, T0, sh["rtol"], sh["newton_tol"], sh["max_iter"])
        except (np.linalg.LinAlgError, ValueError, RuntimeError) as exc:
            rows.append({"reading": reading, "gamma": row["gamma"], "status": f"shooting failed: {exc}"})
            continue
        ok = orb.residual < s.shooting["residual"]
        rows.append({"reading": reading, "gamma": orb.gamma, "period": orb.period, "amplitude_s": orb.amplitude_s,
                     "amplitude_theta": orb.amplitude_theta, "max_abs_floquet": orb.max_abs_floquet,
                     "stable": orb.stable, "residual": orb.residual,
                     "status": "ok" if ok else f"shooting did not converge (residual {orb.residual:.2e})"})  # fmt: skip
    hpu_cycles = pd.DataFrame(rows, columns=["reading", *AMPLITUDE_COLUMNS, "residual", "status"])
    diff = compare_amplitude(hpu_cycles[hpu_cycles["status"] == "ok"], table[table["status"] == "ok"], s.match_gamma)
    diff.insert(0, "reading", reading)
    diff["eta_over_limit"] = [
        float(table.loc[np.argmin(np.abs(table["gamma"] - g)), "eta_over_limit"]) for g in diff["gamma"]
    ]
    return CrossCheck(reading, hopf, table, hpu_cycles, diff, cyc.wall_time)


def crosscheck_tables(
    readings: dict[str, dict], parameters: dict[str, Parameters], s: CrossCheckSettings, workdir: str | os.PathLike
) -> dict[str, pd.DataFrame]:
    """Run :func:`crosscheck` for every reading (config ``analysis.auto07p``).

    ``readings`` maps each name to its dotted config overrides (for the summary), ``parameters``
    each name to its :class:`Parameters`. Returns the tables hopf_points, auto_cycles,
    hpu_cycles, differences, timing and the per-reading summary (one row per reading, the
    differences table of the report).
    """
    require_auto()
    out = {k: [] for k in ("hopf_points", "auto_cycles", "hpu_cycles", "differences", "timing", "summary")}
    for name, overrides in readings.items():
        cc = crosscheck(parameters[name], name, s, Path(workdir) / name)
        out["hopf_points"].append(cc.hopf)
        out["auto_cycles"].append(cc.auto_cycles)
        out["hpu_cycles"].append(cc.hpu_cycles)
        out["differences"].append(cc.differences)
        timing = {"reading": name, "cycle_wall_time_s": cc.cycle_wall_time, "n_user_points": len(cc.auto_cycles),
                  "ntst": s.auto.ntst, "ncol": s.auto.ncol}  # fmt: skip
        out["timing"].append(pd.DataFrame([timing]))
        out["summary"].append(_summary(name, overrides, cc, s.agreement))
    return {k: pd.concat(v, ignore_index=True) for k, v in out.items()}


def _summary(name: str, overrides: dict, cc: CrossCheck, agreement: dict) -> pd.DataFrame:
    h = cc.hopf
    a = np.sort(h.loc[h["source"] == "auto07p", "gamma"].to_numpy())
    r = np.sort(h.loc[h["source"] == "hpu", "gamma"].to_numpy())
    row = {"reading": name, "overrides": ", ".join(f"{k}={v}" for k, v in overrides.items()) or "(defaults)",
           "n_hopf_auto": len(a), "n_hopf_hpu": len(r)}  # fmt: skip
    if len(a) == len(r) == 2:
        row.update(gamma_1=a[0], gamma_2=a[1], d_gamma_1=a[0] - r[0], d_gamma_2=a[1] - r[1])
    failures = int((cc.auto_cycles["status"] != "ok").sum() + (cc.hpu_cycles["status"] != "ok").sum())
    row["failures"] = failures
    d = cc.differences
    if len(d):
        row.update(
            period_rel=float(d["period_rel_diff"].max()),
            amplitude_s_rel=float(d["amplitude_s_rel_diff"].max()),
            amplitude_theta_rel=float(d["amplitude_theta_rel_diff"].max()),
            stability=f"{int(d['stability_agrees'].sum())}/{len(d)}",
            max_eta_over_limit=float(cc.auto_cycles["eta_over_limit"].max()),
            all_stable_auto=bool(cc.auto_cycles["stable"].all()),
        )
        row["within_tolerance"] = bool(
            "d_gamma_1" in row  # both found two Hopf points: a different count is a disagreement
            and max(abs(row["d_gamma_1"]), abs(row["d_gamma_2"])) < agreement["hopf_gamma"]
            and row["period_rel"] < agreement["period"]
            and max(row["amplitude_s_rel"], row["amplitude_theta_rel"]) < agreement["amplitude"]
            and d["stability_agrees"].all()
            and failures == 0
        )
    return pd.DataFrame([row])
