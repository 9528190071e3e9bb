"""Transient processes, Sec. "Analysis of transient processes" of the paper.

* :func:`simulate` integrates system (model) with a stated method and tolerances:
  the stiff-capable LSODA / Radau / BDF of SciPy (compiled RHS and Jacobian of
  :mod:`hpu.model.equations`) or the compiled DOPRI5 of :mod:`hpu.analysis.integrator`.
* :func:`scenario` runs the paper's A -> B -> C scenario: rated voltage from the paper's
  initial data, then steps of U with mu_0 re-set from the balance equation.
* :func:`classify_end` says where a phase settled: which equilibrium (its theta mod 2 pi)
  or an oscillation.
* :func:`transient_stability` is the paper's transient test of stability: start near the
  equilibrium, integrate 1000 s, and ask whether the trajectory leaves a neighbourhood.
* :func:`brute_force_amplitude` waits for the oscillation by a long transient (the
  cross-check of the periodic orbits of :mod:`hpu.analysis.cycles`).

The search for coexisting (hidden) attractors, which builds on :func:`classify_end` and
:func:`confirm_cycle`, is in :mod:`hpu.analysis.hidden`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_ivp

from hpu.analysis.cycles import Solver, newton_orbit, orbit_at_gamma
from hpu.analysis.ensemble import integrate_batch
from hpu.analysis.equilibria import find_equilibria, theta_roots
from hpu.analysis.integrator import integrate
from hpu.analysis.operating import operating_point, refine, sorted_eigenvalues
from hpu.analysis.sweeps import chunk_indices, gamma_grid
from hpu.model.equations import jacobian, pack, rhs, steady_state
from hpu.model.params import Parameters
from hpu.model.readings import reading as _reading
from hpu.model.states import STATE_NAMES

METHODS = ("lsoda", "radau", "bdf", "dopri5")
#: an oscillation whose peak-to-peak shrinks by more than this factor from one window to
#: the next is "decaying" (towards the nearest equilibrium), not sustained
DECAY_TREND = 0.98


#: right-hand-side evaluations an implicit SciPy integrator may take per second of model time (at
#: least one second's worth): a run of the model as configured takes 40-125 per second (LSODA,
#: rtol 1e-7 to 1e-10, gamma 0.7 to 1); one that needs 1000 times more is grinding through a stiffness that no
#: parameter of the plant gives (a time constant of 1e-30 s), and would not end for hours
MAX_EVALUATIONS_PER_SECOND = 1.0e5


class _Budget(Exception):
    """Raised inside the right-hand side when the evaluation budget is spent."""


def _budgeted(f, budget: int):
    """``f`` that raises :class:`_Budget` after ``budget`` calls."""
    calls = [0]

    def g(t, x):
        calls[0] += 1
        if calls[0] > budget:
            raise _Budget(t)
        return f(t, x)

    return g


def simulate(x0, t_end, U, mu_0, P, method: str, rtol: float, atol, dt_out: float):
    """Integrate system (model) on [0, t_end] and sample every ``dt_out`` seconds.

    Returns ``(t, X, info)`` with X of shape (len(t), 9) and info holding status
    ("ok" or "failed"), reason and the number of RHS evaluations. An implicit method that
    spends :data:`MAX_EVALUATIONS_PER_SECOND` times ``max(t_end, 1)`` evaluations fails with
    a reason that says so (it is not left to grind).
    """
    if method not in METHODS:
        raise ValueError(f"analysis.transients.method: {method!r} is not one of {METHODS}")
    n = int(round(t_end / dt_out))
    t = np.linspace(0.0, t_end, n + 1)
    atol = np.asarray(atol, float)
    if method == "dopri5":
        _, X, info = integrate(x0, t_end, U, mu_0, P, rtol, atol, t_out=t)
        ok = info["status"] == 0 and np.all(np.isfinite(X))
        return (
            t,
            X,
            {"status": "ok" if ok else "failed", "reason": "" if ok else info["reason"], "n_steps": info["n_steps"]},
        )
    budget = int(MAX_EVALUATIONS_PER_SECOND * max(t_end, 1.0))
    try:
        sol = solve_ivp(
            _budgeted(lambda _t, x: rhs(x, U, mu_0, P), budget),
            (0.0, t_end),
            np.asarray(x0, float),
            method={"lsoda": "LSODA", "radau": "Radau", "bdf": "BDF"}[method],
            jac=lambda _t, x: jacobian(x, U, mu_0, P),
            rtol=rtol,
            atol=atol,
            t_eval=t,
        )
    except _Budget as stop:
        reason = (f"the integrator ({method}) spent its budget of {budget} right-hand-side evaluations by "
                  f"t = {float(stop.args[0]):.3g} s (the model as configured needs about 1e2 per second of model "
                  "time): a parameter far from its configured value, such as a tiny time constant, makes the "
                  "system too stiff")  # fmt: skip
        return t, np.full((t.size, 9), np.nan), {"status": "failed", "reason": reason, "n_steps": budget,
                                                 "budget_spent": True}  # fmt: skip
    X = np.full((t.size, 9), np.nan)
    X[: sol.y.shape[1]] = sol.y.T
    ok = sol.status == 0 and np.all(np.isfinite(X))
    return (
        t,
        X,
        {"status": "ok" if ok else "failed", "reason": "" if ok else str(sol.message), "n_steps": int(sol.nfev)},
    )


def equilibria(gamma: float, p: Parameters, P=None, *, residual_tol: float) -> list[dict]:
    """All equilibria on theta in [0, 2 pi) at U = gamma U_nom, sorted by theta.

    A view of :func:`hpu.analysis.equilibria.find_equilibria` (refined, classified). Each dict: theta,
    theta_D, x (state), max_re (largest real part of the Jacobian's eigenvalues), operating
    (True for the operating equilibrium). ``P`` is accepted for call compatibility. ``residual_tol``:
    the relative residual each is refined to (config ``analysis.stability.residual_tol``).
    """
    rows = [
        {"theta": e.theta, "theta_D": float(e.x[0]), "x": e.x, "max_re": e.max_real, "operating": e.index == 0}
        for e in find_equilibria(gamma, p, tol=residual_tol)
    ]
    return sorted(rows, key=lambda r: r["theta"])


def equilibria_at_mu_0(gamma: float, mu_0: float, p: Parameters, *, residual_tol: float) -> list[dict]:
    """All equilibria at U = gamma U_nom for a given set point ``mu_0`` (not the balance's), as :func:`equilibria`.

    The roots of the balance M_G(U, theta) = M_T(mu_0) (:func:`hpu.analysis.equilibria.theta_roots`),
    refined by Newton to the relative residual ``residual_tol`` (config ``analysis.stability.residual_tol``);
    ``operating`` marks the one nearest the operating angle at ``gamma`` (the
    operating branch; the scenario's reading ``model.reading.mu_0_phase: kept``).
    """
    op, P = operating_point(gamma, p), pack(p)
    rows = []
    for theta in theta_roots(op.U, mu_0, p):
        x, _, _ = refine(steady_state(op.U, theta - p.theta_0, mu_0, p), op.U, mu_0, P, tol=residual_tol)
        max_re = float(np.max(sorted_eigenvalues(jacobian(x, op.U, mu_0, P)).real))
        rows.append({"theta": float(np.mod(p.theta_0 + x[0], 2 * np.pi)), "theta_D": float(x[0]), "x": x,
                     "max_re": max_re, "operating": False})  # fmt: skip
    if rows:
        min(rows, key=lambda r: abs(np.angle(np.exp(1j * (r["theta"] - op.theta)))))["operating"] = True
    return sorted(rows, key=lambda r: r["theta"])


def classify_end(
    X: np.ndarray, gamma: float, p: Parameters, scale, window: int, osc_tol: float, eq_tol: float, eqs: list[dict]
) -> dict:
    """Where a trajectory settled, from its last ``window`` samples.

    An oscillation when the peak-to-peak of s over the window exceeds ``osc_tol`` and did
    not shrink by more than ``DECAY_TREND`` from the window before; else the equilibrium
    (theta mod 2 pi compared with :func:`equilibria`) within the scaled distance ``eq_tol``;
    a "decaying oscillation" when it is still farther; else "undecided". ``eqs``: the equilibria
    (rows as :func:`equilibria` gives them) at ``gamma``, or at another mu_0 (:func:`equilibria_at_mu_0`).
    """
    tail = X[-window:]
    ptp_s = float(np.ptp(tail[:, 1]))
    before = X[-2 * window : -window] if X.shape[0] >= 2 * window else tail
    ptp_before = float(np.ptp(before[:, 1]))
    trend = ptp_s / ptp_before if ptp_before > 0 else 1.0
    ptp_th = float(np.ptp(tail[:, 0]))
    x_end = X[-1]
    theta = float(np.mod(p.theta_0 + x_end[0], 2 * np.pi))
    row = {
        "theta_end": theta,
        "ptp_s": ptp_s,
        "ptp_theta": ptp_th,
        "ptp_trend": trend,
        "settled": "undecided",
        "equilibrium_theta": np.nan,
        "operating": False,
        "distance": np.nan,
    }
    if not np.all(np.isfinite(tail)):
        row["settled"] = "failed"
        return row
    if ptp_s > osc_tol and trend > DECAY_TREND:
        row["settled"] = "oscillation"
        return row
    best = None
    for eq in eqs:
        y = x_end.copy()
        y[0] = np.mod(p.theta_0 + y[0], 2 * np.pi) - p.theta_0
        d = float(np.max(np.abs((y - eq["x"]) / np.asarray(scale))))
        if best is None or d < best[0]:
            best = (d, eq)
    if best is not None:
        row["distance"] = best[0]
        row["equilibrium_theta"] = best[1]["theta"]
        row["operating"] = best[1]["operating"]
        if best[0] < eq_tol:
            row["settled"] = "equilibrium"
        elif ptp_s > osc_tol:
            row["settled"] = "decaying oscillation"
    return row


NO_CYCLE = {
    "cycle_status": "",
    "cycle_amplitude_s": np.nan,
    "cycle_amplitude_theta": np.nan,
    "cycle_max_abs_floquet": np.nan,
    "cycle_period": np.nan,
    "cycle_start": "",
    "cycle_ptp_rel_diff": np.nan,
}


def confirm_cycle(x_end, gamma, p, P, solver, candidates=(), ptp_end=None) -> dict:
    """Shooting (:func:`hpu.analysis.cycles.newton_orbit`) from the end state of an oscillating run.

    Newton starts at the period ``solver.period_guess`` (config ``analysis.solver.period_guess``).
    Near a Hopf point the cycle attracts so weakly that Newton from a transient's end state
    may not converge; then each of ``candidates``, computed cycles ``(gamma_c, period_c, x_c)`` (e.g.
    of the continuation at a nearby gamma), is continued to ``gamma``
    (:func:`hpu.analysis.cycles.orbit_at_gamma`); the result says which start converged.
    ``cycle_ptp_rel_diff`` compares the run's final peak-to-peak of s with the cycle's.
    """
    tried = [("end state", None)] + [(f"computed cycle {k}", c) for k, c in enumerate(candidates)]
    reasons = []
    for name, cand in tried:
        if cand is None:
            o = newton_orbit(x_end, solver.period_guess, gamma, p, solver, P=P)
        else:  # (gamma_c, period_c, x_c): continue the computed cycle to this gamma
            o = orbit_at_gamma(cand[2], cand[1], cand[0], gamma, p, solver, P=P)
        if o.status == "ok" and o.amplitude_s > 1e-6:
            rel = abs(ptp_end - o.amplitude_s) / o.amplitude_s if ptp_end is not None else np.nan
            return {
                "cycle_status": "stable" if o.stable else "unstable",
                "cycle_amplitude_s": o.amplitude_s,
                "cycle_amplitude_theta": o.amplitude_theta,
                "cycle_max_abs_floquet": o.max_abs_floquet,
                "cycle_period": o.T,
                "cycle_start": name,
                "cycle_ptp_rel_diff": rel,
            }
        reasons.append(f"{name}: {o.reason or 'converged to the equilibrium'}")
    return NO_CYCLE | {"cycle_status": "no cycle converged (" + "; ".join(reasons) + ")"}


def scenario(
    p: Parameters,
    x0,
    phases: list[tuple[str, float, float]],
    method: str,
    rtol: float,
    scale,
    dt_out: float,
    classify: dict,
    solver: Solver,
    cycle_points=None,
    mu_0_phase: str = "resolved",
    *,
    residual_tol: float,
):
    """The paper's scenario: phases (label, gamma, duration) run one after the other.

    mu_0 is re-set from the balance equation at the start of each phase (``mu_0_phase``
    "resolved", the reading ``model.reading.mu_0_phase``) or kept from the first phase ("kept";
    the phase's end is then classified against the equilibria at that mu_0 and no cycle is
    shot, as :func:`confirm_cycle` holds mu_0 at the balance); the state carries over. A phase
    that ends oscillating is checked by shooting (:func:`confirm_cycle`); ``cycle_points(gamma)``
    may supply states on computed cycles. ``residual_tol``: the equilibria's refinement
    (config ``analysis.stability.residual_tol``).
    Returns (DataFrame of the time series, list of per-phase summaries).
    """
    import pandas as pd

    P = pack(p)
    atol = rtol * np.asarray(scale, float)
    x = np.asarray(x0, float)
    frames, summary = [], []
    t_start = 0.0
    kept = _reading("mu_0_phase").check(mu_0_phase) == "kept"
    mu_0_kept = operating_point(phases[0][1], p).mu_0 if phases else np.nan
    for label, gamma, duration in phases:
        op = operating_point(gamma, p)
        U, mu_0 = op.U, (mu_0_kept if kept else op.mu_0)
        eqs = (equilibria_at_mu_0(gamma, mu_0, p, residual_tol=residual_tol) if kept
               else equilibria(gamma, p, residual_tol=residual_tol))  # fmt: skip
        t, X, info = simulate(x, duration, U, mu_0, P, method, rtol, atol, dt_out)
        df = pd.DataFrame(X, columns=list(STATE_NAMES))
        df.insert(0, "t", t_start + t)
        df.insert(1, "phase", label)
        df.insert(2, "gamma", gamma)
        df.insert(3, "mu_0", mu_0)
        frames.append(df if not frames else df.iloc[1:])
        end = classify_end(X, gamma, p, scale, classify["window"], classify["osc_tol"], classify["eq_tol"], eqs)
        if end["settled"] == "oscillation" and kept:
            end |= NO_CYCLE | {"cycle_status": "not shot (mu_0 kept from the first phase)"}
        elif end["settled"] == "oscillation":
            cands = cycle_points(gamma) if cycle_points is not None else []
            end |= confirm_cycle(X[-1], gamma, p, P, solver, candidates=cands, ptp_end=end["ptp_s"])
        else:
            end |= NO_CYCLE
        summary.append(
            {
                "phase": label,
                "gamma": gamma,
                "U": U,
                "mu_0": mu_0,
                "t_start": t_start,
                "t_end": t_start + duration,
                "status": info["status"],
                "reason": info["reason"],
                **end,
            }
        )
        if info["status"] != "ok":
            break
        x = X[-1]
        t_start += duration
    return pd.concat(frames, ignore_index=True), summary


def transient_stability(
    gamma: float, p: Parameters, delta: float, radius_factors, t_end: float, rtol: float, scale, dt_out: float
) -> dict:
    """The paper's transient test: from x_eq + delta (in s), integrate ``t_end`` s; does x leave the neighbourhood?

    The distance is the scaled max-norm |(x - x_eq) / scale| (``analysis.solver.state_scale``);
    the neighbourhood has radius ``factor * d_0`` with d_0 the initial distance, for each factor.
    Reported: d_0, the distance over the last 10 s (d_end), their ratio (growth), and for each
    factor whether the trajectory left (d_end > factor d_0). ``dt_out``: the output step the distances are
    read at (config ``analysis.transients.stability_test.dt_out``).
    """
    P = pack(p)
    op = operating_point(gamma, p)
    U, mu_0, x_eq = op.U, op.mu_0, op.x
    x0 = x_eq.copy()
    x0[1] += delta
    S = np.asarray(scale, float)
    t, X, info = simulate(x0, t_end, U, mu_0, P, "dopri5", rtol, rtol * S, dt_out)
    return _stability_row(gamma, mu_0, delta, x_eq, t, X, info, radius_factors, S, t_end)


def _stability_row(gamma, mu_0, delta, x_eq, t, X, info, radius_factors, S, t_end) -> dict:
    """The row of :func:`transient_stability` from its run (t, X) and the run's status."""
    d = np.max(np.abs((X - x_eq) / S), axis=1)
    d0 = float(d[0])
    d_end = float(np.max(d[t >= t_end - 10.0]))
    d_100 = float(np.max(d[(t >= 90.0) & (t <= 100.0)])) if t_end > 100.0 else np.nan
    row = {
        "gamma": gamma,
        "mu_0": mu_0,
        "delta": delta,
        "d_0": d0,
        "d_end": d_end,
        "d_max": float(np.max(d)),
        "growth": d_end / d0,
        "d_100": d_100,
        "grows_after_100s": bool(d_end > d_100),
        "status": info["status"],
        "reason": info["reason"],
    }
    for f in radius_factors:
        row[f"left_{f:g}"] = bool(d_end > f * d0) if info["status"] == "ok" else None
    return row


def brute_force_amplitude(
    gamma: float,
    p: Parameters,
    x0,
    t_max: float,
    chunk: float,
    rtol: float,
    scale,
    rel_change: float,
    window_periods: float,
    period: float,
) -> dict:
    """Peak-to-peak of s and theta_D after a long transient, integrated until it stops changing.

    The transient runs in pieces of ``chunk`` seconds; after each piece the peak-to-peak
    over the last ``window_periods`` periods (config ``analysis.cycles.brute_force.window_periods``) of
    ``period`` seconds is measured (dense output every period/400);
    it stops when two successive measurements differ by less than ``rel_change`` relatively,
    or at ``t_max`` (status "not converged").
    """
    P = pack(p)
    op = operating_point(gamma, p)
    S = np.asarray(scale, float)
    x = np.asarray(x0, float)
    t = 0.0
    prev = None
    n_steps = 0

    def result(a_s, a_th, status, reason):
        return {"gamma": gamma, "amplitude_s": a_s, "amplitude_theta": a_th, "t_used": t, "n_steps": n_steps,
                "status": status, "reason": reason}  # fmt: skip

    while t < t_max:
        win = window_periods * period
        tout = np.linspace(chunk - win, chunk, int(400 * window_periods) + 1)
        x, X, info = integrate(x, chunk, op.U, op.mu_0, P, rtol, rtol * S, t_out=tout)
        n_steps += info["n_steps"]
        t += chunk
        if info["status"] != 0 or not np.all(np.isfinite(X)):
            return result(np.nan, np.nan, "failed", info["reason"])
        a_s, a_th = float(np.ptp(X[:, 1])), float(np.ptp(X[:, 0]))
        # 1e-300: a guard against a zero amplitude (round-off), not a setting
        if prev is not None and abs(a_s - prev) <= rel_change * max(a_s, 1e-300):
            return result(a_s, a_th, "ok", "")
        prev = a_s
    return result(a_s, a_th, "not converged", f"amplitude still changing by > {rel_change:g} at t_max = {t_max:g} s")


# --------------------------------------------------------------------------------------
# Pipeline entry points
# --------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Classify:
    """Where a run settled (:func:`classify_end`): window of samples, oscillation and equilibrium tolerances."""

    window: int
    osc_tol: float
    eq_tol: float

    @classmethod
    def from_config(cls, classify_cfg: dict) -> "Classify":
        """The settings from config ``analysis.transients.classify``."""
        return cls(int(classify_cfg["window"]), float(classify_cfg["osc_tol"]), float(classify_cfg["eq_tol"]))


@dataclass(frozen=True)
class ScenarioSettings:
    """The scenario A -> B -> C (config ``analysis.transients``).

    ``phases`` are (label, gamma, duration [s]); the run from the operating equilibrium uses
    ``operating_durations`` instead, with its own method and output step.
    """

    phases: tuple[tuple[str, float, float], ...]
    initial_state: tuple[float, ...]
    method: str
    rtol: float
    dt_out: float
    classify: Classify
    operating_durations: tuple[float, ...]
    operating_method: str
    operating_dt_out: float
    mu_0_phase: str  # model.reading.mu_0_phase
    residual_tol: float  # analysis.stability.residual_tol: the equilibria a phase's end is classified against

    @classmethod
    def from_config(cls, transients_cfg: dict, residual_tol: float, mu_0_phase: str = "resolved") -> "ScenarioSettings":
        """The settings from config ``analysis.transients``, ``analysis.stability.residual_tol`` and the reading
        ``mu_0_phase``."""
        tc = transients_cfg
        os_ = tc["operating_start"]
        return cls(
            phases=tuple((ph["label"], ph["gamma"], ph["duration"]) for ph in tc["phases"]),
            initial_state=tuple(tc["initial_state"]),
            method=tc["method"],
            rtol=tc["rtol"],
            dt_out=tc["dt_out"],
            classify=Classify.from_config(tc["classify"]),
            operating_durations=tuple(os_["durations"]),
            operating_method=os_["method"],
            operating_dt_out=os_["dt_out"],
            mu_0_phase=_reading("mu_0_phase").check(mu_0_phase),
            residual_tol=float(residual_tol),
        )


def run_scenario(p: Parameters, solver: Solver, sc: ScenarioSettings, start: str = "paper", cycle_points=None):
    """Scenario A -> B -> C of the paper (time series, summaries).

    ``start="paper"``: phase A from the paper's initial data (0, 1, 0, ..., 0).
    ``start="operating"``: phase A from the operating equilibrium at the first gamma, with
    the phase durations ``sc.operating_durations`` (the reading under which the paper's
    narrative A -> B -> C holds, see the report).
    """
    scale = solver.state_scale
    cl = {"window": sc.classify.window, "osc_tol": sc.classify.osc_tol, "eq_tol": sc.classify.eq_tol}
    phases = list(sc.phases)
    if start == "paper":
        return scenario(p, list(sc.initial_state), phases, sc.method, sc.rtol, scale, sc.dt_out, cl, solver,
                        cycle_points, sc.mu_0_phase, residual_tol=sc.residual_tol)  # fmt: skip
    if start == "operating":
        phases = [(lab, g, d) for (lab, g, _), d in zip(phases, sc.operating_durations, strict=True)]
        x0 = operating_point(phases[0][1], p).x
        return scenario(p, x0, phases, sc.operating_method, sc.rtol, scale, sc.operating_dt_out, cl, solver,
                        cycle_points, sc.mu_0_phase, residual_tol=sc.residual_tol)  # fmt: skip
    raise ValueError(f"run_scenario: start {start!r} is not one of 'paper', 'operating'")


@dataclass(frozen=True)
class StabilityTest:
    """The paper's transient test of stability (config ``analysis.transients.stability_test``)."""

    gammas: tuple[float, ...]
    deadbands: tuple[str, ...]
    delta: float
    radius_factors: tuple[float, ...]
    t_end: float
    rtol: float
    dt_out: float
    chunks: int

    @classmethod
    def from_config(cls, st: dict) -> "StabilityTest":
        """The settings from config ``analysis.transients.stability_test``."""
        return cls(
            gammas=tuple(float(x) for x in gamma_grid(st["gamma_grid"])),
            deadbands=tuple(st["deadbands"]),
            delta=st["delta"],
            radius_factors=tuple(st["radius_factors"]),
            t_end=st["t_end"],
            rtol=st["rtol"],
            dt_out=float(st["dt_out"]),
            chunks=int(st["chunks"]),
        )

    def tasks(self) -> list[tuple[str, float]]:
        """(deadband, gamma) of every run, deadband-major."""
        return [(db, g) for db in self.deadbands for g in self.gammas]


def stability_chunk(p: Parameters, scale, st: StabilityTest, chunk: int, threads: int = 1) -> list[dict]:
    """Rows of the transient test of stability for chunk ``chunk`` of the (deadband, gamma) tasks.

    Each task is :func:`transient_stability` with ``p.replace(deadband=...)``; the chunk's runs
    are one ensemble (:func:`hpu.analysis.ensemble.integrate_batch` on ``threads`` cores), each
    equal to the serial run bit for bit.
    """
    S = np.asarray(scale, float)
    tasks = st.tasks()
    rows, runs, params = [], [], {}
    for i in chunk_indices(len(tasks), st.chunks, chunk, "analysis.transients.stability_test.chunks"):
        db, g = tasks[i]
        q = params.setdefault(db, p.replace(deadband=db))
        try:
            op = operating_point(g, q)
        except (ValueError, FloatingPointError, np.linalg.LinAlgError) as exc:
            rows.append({"deadband": db, "gamma": g, "status": "failed", "reason": f"{type(exc).__name__}: {exc}"})
            continue
        x0 = op.x.copy()
        x0[1] += st.delta
        runs.append((len(rows), db, g, op.U, op.mu_0, pack(q), op.x, x0))
        rows.append(None)
    if runs:
        n = int(round(st.t_end / st.dt_out))
        t = np.linspace(0.0, st.t_end, n + 1)
        _, Y, infos = integrate_batch(
            np.array([r[7] for r in runs]), st.t_end, np.array([r[3] for r in runs]),
            np.array([r[4] for r in runs]), np.array([r[5] for r in runs]), st.rtol, st.rtol * S, t,
            threads=threads,
        )  # fmt: skip
        for (j, db, g, _, mu_0, _, x_eq, _), X, info in zip(runs, Y, infos, strict=True):
            ok = info["status"] == 0 and np.all(np.isfinite(X))
            status = {"status": "ok" if ok else "failed", "reason": "" if ok else info["reason"]}
            row = _stability_row(g, mu_0, st.delta, x_eq, t, X, status, st.radius_factors, S, st.t_end)
            rows[j] = {"deadband": db, **row}
    return rows
