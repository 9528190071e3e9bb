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
"""

from __future__ import annotations

import numpy as np
from scipy.integrate import solve_ivp

from hpu.analysis.balance import solve_balance
from hpu.analysis.integrator import integrate
from hpu.model.equations import STATE_NAMES, jacobian, pack, rhs, steady_state
from hpu.model.params import Parameters

METHODS = ("lsoda", "radau", "bdf", "dopri5")
#: an oscillation whose peak-to-peak shrinks by more than this factor from one window to
#: the next is "decaying" (towards the nearest equilibrium), not sustained
DECAY_TREND = 0.98


def simulate(x0, t_end, U, mu_0, P, method: str, rtol: float, atol, dt_out: float):
    """Integrate system (model) on [0, t_end] and sample every ``dt_out`` seconds.

    Returns ``(t, X, info)`` with X of shape (len(t), 9) and info holding status
    ("ok" or "failed"), reason and the number of RHS evaluations.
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
    sol = solve_ivp(
        lambda _t, x: rhs(x, U, mu_0, P),
        (0.0, t_end),
        np.asarray(x0, float),
        method={"lsoda": "LSODA", "radau": "Radau", "bdf": "BDF"}[method],
        jac=lambda _t, x: jacobian(x, U, mu_0, P),
        rtol=rtol,
        atol=atol,
        t_eval=t,
    )
    X = np.full((t.size, 9), np.nan)
    X[: sol.y.shape[1]] = sol.y.T
    ok = sol.status == 0 and np.all(np.isfinite(X))
    return (
        t,
        X,
        {"status": "ok" if ok else "failed", "reason": "" if ok else str(sol.message), "n_steps": int(sol.nfev)},
    )


def equilibria(gamma: float, p: Parameters, P=None) -> list[dict]:
    """All equilibria on theta in [0, 2 pi) at U = gamma U_nom, sorted by theta.

    A view of :func:`hpu.analysis.equilibria.find_equilibria` (refined, classified). Each dict: theta,
    theta_D, x (state), max_re (largest real part of the Jacobian's eigenvalues), operating
    (True for the operating equilibrium). ``P`` is accepted for call compatibility.
    """
    from hpu.analysis.equilibria import find_equilibria

    rows = [
        {"theta": e.theta, "theta_D": float(e.x[0]), "x": e.x, "max_re": e.max_real, "operating": e.index == 0}
        for e in find_equilibria(gamma, p)
    ]
    return sorted(rows, key=lambda r: r["theta"])


def classify_end(X: np.ndarray, gamma: float, p: Parameters, scale, window: int, osc_tol: float, eq_tol: float) -> dict:
    """Where a trajectory settled, from its last ``window`` samples.

    An oscillation when the peak-to-peak of s over the window exceeds ``osc_tol`` and did
    not shrink by more than ``DECAY_TREND`` from the window before; else the equilibrium
    (theta mod 2 pi compared with :func:`equilibria`) within the scaled distance ``eq_tol``;
    a "decaying oscillation" when it is still farther; else "undecided".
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
    for eq in equilibria(gamma, p):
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


_NO_CYCLE = {
    "cycle_status": "",
    "cycle_amplitude_s": np.nan,
    "cycle_amplitude_theta": np.nan,
    "cycle_max_abs_floquet": np.nan,
    "cycle_period": np.nan,
    "cycle_start": "",
    "cycle_ptp_rel_diff": np.nan,
}


def confirm_cycle(x_end, gamma, p, P, solver, period_guess: float = 0.4237, candidates=(), ptp_end=None) -> dict:
    """Shooting (:func:`hpu.analysis.cycles.newton_orbit`) from the end state of an oscillating run.

    Near a Hopf point the cycle attracts so weakly that Newton from a transient's end state
    may not converge; then each of ``candidates``, computed cycles ``(gamma_c, T_c, x_c)`` (e.g.
    of the continuation at a nearby gamma), is continued to ``gamma``
    (:func:`hpu.analysis.cycles.orbit_at_gamma`); the result says which start converged.
    ``cycle_ptp_rel_diff`` compares the run's final peak-to-peak of s with the cycle's.
    """
    from hpu.analysis.cycles import newton_orbit, orbit_at_gamma

    tried = [("end state", None)] + [(f"computed cycle {k}", c) for k, c in enumerate(candidates)]
    reasons = []
    for name, cand in tried:
        if cand is None:
            o = newton_orbit(x_end, period_guess, gamma, p, solver, P=P)
        else:  # (gamma_c, T_c, x_c): continue the computed cycle to this gamma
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
    return _NO_CYCLE | {"cycle_status": "no cycle converged (" + "; ".join(reasons) + ")"}


def scenario(
    p: Parameters,
    x0,
    phases: list[tuple[str, float, float]],
    method: str,
    rtol: float,
    scale,
    dt_out: float,
    classify: dict,
    solver=None,
    cycle_points=None,
):
    """The paper's scenario: phases (label, gamma, duration) run one after the other.

    mu_0 is re-set from the balance equation at the start of each phase; the state
    carries over. A phase that ends oscillating is checked by shooting
    (:func:`confirm_cycle`); ``cycle_points(gamma)`` may supply states on computed cycles.
    Returns (DataFrame of the time series, list of per-phase summaries).
    """
    import pandas as pd

    from hpu.analysis.cycles import Solver

    P = pack(p)
    solver = Solver(state_scale=tuple(scale)) if solver is None else solver
    atol = rtol * np.asarray(scale, float)
    x = np.asarray(x0, float)
    frames, summary = [], []
    t_start = 0.0
    for label, gamma, duration in phases:
        U = gamma * p.U_nom
        bal = solve_balance(U, p)
        t, X, info = simulate(x, duration, U, bal.mu_0, P, method, rtol, atol, dt_out)
        df = pd.DataFrame(X, columns=list(STATE_NAMES))
        df.insert(0, "t", t_start + t)
        df.insert(1, "phase", label)
        df.insert(2, "gamma", gamma)
        df.insert(3, "mu_0", bal.mu_0)
        frames.append(df if not frames else df.iloc[1:])
        end = classify_end(X, gamma, p, scale, classify["window"], classify["osc_tol"], classify["eq_tol"])
        if end["settled"] == "oscillation":
            cands = cycle_points(gamma) if cycle_points is not None else []
            end |= confirm_cycle(X[-1], gamma, p, P, solver, candidates=cands, ptp_end=end["ptp_s"])
        else:
            end |= _NO_CYCLE
        summary.append(
            {
                "phase": label,
                "gamma": gamma,
                "U": U,
                "mu_0": bal.mu_0,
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
    gamma: float, p: Parameters, delta: float, radius_factors, t_end: float, rtol: float, scale, dt_out: float = 0.05
) -> dict:
    """The paper's transient test: from x_eq + delta (in s), integrate ``t_end`` s; does x leave the neighbourhood?

    The distance is the scaled max-norm |(x - x_eq) / scale| (``analysis.solver.state_scale``);
    the neighbourhood has radius ``factor * d_0`` with d_0 the initial distance, for each factor.
    Reported: d_0, the distance over the last 10 s (d_end), their ratio (growth), and for each
    factor whether the trajectory left (d_end > factor d_0).
    """
    P = pack(p)
    U = gamma * p.U_nom
    bal = solve_balance(U, p)
    x_eq = steady_state(U, 0.0, bal.mu_0, p)
    x0 = x_eq.copy()
    x0[1] += delta
    S = np.asarray(scale, float)
    t, X, info = simulate(x0, t_end, U, bal.mu_0, P, "dopri5", rtol, rtol * S, dt_out)
    d = np.max(np.abs((X - x_eq) / S), axis=1)
    d0 = float(d[0])
    d_end = float(np.max(d[t >= t_end - 10.0]))
    d_100 = float(np.max(d[(t >= 90.0) & (t <= 100.0)])) if t_end > 100.0 else np.nan
    row = {
        "gamma": gamma,
        "mu_0": bal.mu_0,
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
    window_periods: float = 3.0,
    period: float = 0.424,
) -> dict:
    """Peak-to-peak of s and theta_D after a long transient, integrated until it stops changing.

    The transient runs in pieces of ``chunk`` seconds; after each piece the peak-to-peak
    over the last ``window_periods`` periods is measured (dense output every period/400);
    it stops when two successive measurements differ by less than ``rel_change`` relatively,
    or at ``t_max`` (status "not converged").
    """
    P = pack(p)
    U = gamma * p.U_nom
    bal = solve_balance(U, p)
    S = np.asarray(scale, float)
    x = np.asarray(x0, float)
    t = 0.0
    prev = None
    n_steps = 0
    while t < t_max:
        win = window_periods * period
        tout = np.linspace(chunk - win, chunk, int(400 * window_periods) + 1)
        x, X, info = integrate(x, chunk, U, bal.mu_0, P, rtol, rtol * S, t_out=tout)
        n_steps += info["n_steps"]
        t += chunk
        if info["status"] != 0 or not np.all(np.isfinite(X)):
            return {
                "gamma": gamma,
                "amplitude_s": np.nan,
                "amplitude_theta": np.nan,
                "t_used": t,
                "n_steps": n_steps,
                "status": "failed",
                "reason": info["reason"],
            }
        a_s, a_th = float(np.ptp(X[:, 1])), float(np.ptp(X[:, 0]))
        if prev is not None and abs(a_s - prev) <= rel_change * max(a_s, 1e-300):
            return {
                "gamma": gamma,
                "amplitude_s": a_s,
                "amplitude_theta": a_th,
                "t_used": t,
                "n_steps": n_steps,
                "status": "ok",
                "reason": "",
            }
        prev = a_s
    return {
        "gamma": gamma,
        "amplitude_s": a_s,
        "amplitude_theta": a_th,
        "t_used": t,
        "n_steps": n_steps,
        "status": "not converged",
        "reason": f"amplitude still changing by > {rel_change:g} at t_max = {t_max:g} s",
    }


# --------------------------------------------------------------------------------------
# Pipeline entry points
# --------------------------------------------------------------------------------------


def _params(config: dict, deadband: str | None = None) -> Parameters:
    from hpu.config import apply_overrides
    from hpu.model.params import build_parameters

    if deadband is not None:
        config = apply_overrides(config, {"model.reading.deadband": deadband})
    return build_parameters(config)


def run_scenario(config: dict, start: str = "paper", cycle_points=None):
    """Scenario A -> B -> C of the paper from ``analysis.transients`` (time series, summaries).

    ``start="paper"``: phase A from the paper's initial data (0, 1, 0, ..., 0).
    ``start="operating"``: phase A from the operating equilibrium at the first gamma, with
    the phase durations of ``analysis.transients.operating_start`` (the reading under which
    the paper's narrative A -> B -> C holds, see the report).
    """
    tc = config["analysis"]["transients"]
    p = _params(config)
    from hpu.analysis.cycles import Solver, operating_point

    solver = Solver.from_config(config["analysis"]["solver"])
    scale = config["analysis"]["solver"]["state_scale"]
    phases = [(ph["label"], ph["gamma"], ph["duration"]) for ph in tc["phases"]]
    if start == "paper":
        return scenario(
            p,
            tc["initial_state"],
            phases,
            tc["method"],
            tc["rtol"],
            scale,
            tc["dt_out"],
            tc["classify"],
            solver,
            cycle_points,
        )
    if start == "operating":
        os_ = tc["operating_start"]
        phases = [(lab, g, d) for (lab, g, _), d in zip(phases, os_["durations"], strict=True)]
        x0 = operating_point(phases[0][1], p).x_eq
        return scenario(
            p, x0, phases, os_["method"], tc["rtol"], scale, os_["dt_out"], tc["classify"], solver, cycle_points
        )
    raise ValueError(f"run_scenario: start {start!r} is not one of 'paper', 'operating'")


def task_chunks(n_tasks: int, n_chunks: int, chunk: int) -> list[int]:
    """Indices of the tasks of chunk ``chunk`` (round robin, so chunks have similar cost)."""
    if not 0 <= chunk < n_chunks:
        raise ValueError(f"chunk {chunk} is not in [0, {n_chunks})")
    return list(range(chunk, n_tasks, n_chunks))


def stability_tasks(config: dict) -> list[tuple[str, float]]:
    st = config["analysis"]["transients"]["stability_test"]
    g = st["gamma_grid"]
    gammas = np.linspace(g["start"], g["stop"], g["num"])
    return [(db, float(x)) for db in st["deadbands"] for x in gammas]


def stability_chunk(config: dict, chunk: int) -> list[dict]:
    """Rows of the transient test of stability for one chunk of (deadband, gamma) tasks."""
    st = config["analysis"]["transients"]["stability_test"]
    scale = config["analysis"]["solver"]["state_scale"]
    tasks = stability_tasks(config)
    rows = []
    params = {}
    for i in task_chunks(len(tasks), st["chunks"], chunk):
        db, g = tasks[i]
        p = params.setdefault(db, _params(config, db))
        try:
            row = transient_stability(g, p, st["delta"], st["radius_factors"], st["t_end"], st["rtol"], scale)
        except (ValueError, FloatingPointError, np.linalg.LinAlgError) as exc:
            row = {"gamma": g, "status": "failed", "reason": f"{type(exc).__name__}: {exc}"}
        rows.append({"deadband": db, **row})
    return rows


def hidden_tasks(config: dict) -> list[tuple[str, float]]:
    hc = config["analysis"]["cycles"]["hidden"]
    return [(db, float(g)) for db in hc["deadbands"] for g in hc["gammas"]]


def hidden_initial_conditions(gamma: float, p: Parameters, hc: dict, paper_start, cycle_points: list) -> list[tuple]:
    """The documented set of starts of the search for coexisting attractors.

    (name, near_equilibrium, x0): the paper's initial data; the operating equilibrium with
    s offset by each of ``s_offsets``, and displaced along its least stable eigenvector by the
    same amounts in s (the smallest of each counts as a start in the equilibrium's
    neighbourhood); both directions of the unstable eigenvectors of every unstable
    equilibrium (offset ``manifold_offset``, scaled by state_scale: the standard
    procedure for self-excited oscillations); and points on computed cycles of the
    neglected-deadband model (``cycle_points``: (gamma_c, T_c, x_c), from the amplitude branch).
    """
    P = pack(p)
    eqs = equilibria(gamma, p, P)
    U = gamma * p.U_nom
    mu_0 = solve_balance(U, p).mu_0
    op = next((e for e in eqs if e["operating"]), None)
    ics = [("paper_start", False, np.asarray(paper_start, float))]
    if op is not None:
        for k, ds in enumerate(sorted(hc["s_offsets"])):
            x = op["x"].copy()
            x[1] += ds
            ics.append((f"operating_s+{ds:g}", k == 0, x))
        # along the least stable eigenvector of the operating equilibrium, same sizes in s
        ev, V = np.linalg.eig(jacobian(op["x"], U, mu_0, P))
        v = V[:, int(np.argmax(ev.real))].real
        if abs(v[1]) > 0:
            for k, ds in enumerate(sorted(hc["s_offsets"])):
                ics.append((f"operating_eigvec_s+{ds:g}", k == 0, op["x"] + ds * v / v[1]))
    for e in eqs:
        ev, V = np.linalg.eig(jacobian(e["x"], U, mu_0, P))
        for j in np.flatnonzero(ev.real > 0):
            v = V[:, j].real if abs(ev[j].imag) < 1e-12 else V[:, j].real
            v = v / np.max(np.abs(v / hc["state_scale"]))
            for sign in (+1, -1):
                ics.append(
                    (
                        f"unstable_manifold_theta{e['theta']:.4f}_{'+' if sign > 0 else '-'}",
                        True,
                        e["x"] + sign * hc["manifold_offset"] * v * hc["state_scale"],
                    )
                )
            if abs(ev[j].imag) > 1e-12:
                break  # one of a complex pair is enough
    for k, (_, _, xc) in enumerate(cycle_points):
        ics.append((f"on_cycle_{k}", False, np.asarray(xc, float)))
    return ics


def hidden_chunk(config: dict, chunk: int, cycle_points: dict) -> list[dict]:
    """Brute-force runs of the hidden-oscillation search for one chunk of (deadband, gamma) tasks.

    ``cycle_points`` maps gamma (rounded to 1e-6) to a list of computed cycles (gamma_c, T_c, x_c).
    Each run is classified by :func:`classify_end`.
    """
    hc = dict(config["analysis"]["cycles"]["hidden"])
    hc["state_scale"] = np.asarray(config["analysis"]["solver"]["state_scale"], float)
    tc = config["analysis"]["transients"]
    tasks = hidden_tasks(config)
    from hpu.analysis.cycles import Solver

    solver = Solver.from_config(config["analysis"]["solver"])
    rows = []
    for i in task_chunks(len(tasks), hc["chunks"], chunk):
        db, g = tasks[i]
        p = _params(config, db)
        P = pack(p)
        U = g * p.U_nom
        mu_0 = solve_balance(U, p).mu_0
        eqs = equilibria(g, p, P)
        op = next((e for e in eqs if e["operating"]), None)
        pts = cycle_points.get(round(g, 6), [])
        for name, near_eq, x0 in hidden_initial_conditions(g, p, hc, tc["initial_state"], pts):
            # two 4 s windows, 500 s apart: the second against the first tells decay from a sustained oscillation
            t1 = hc["t_end"] - 500.0
            t_out = np.concatenate([np.linspace(t1 - 4.0, t1, 401), np.linspace(hc["t_end"] - 4.0, hc["t_end"], 401)])
            _, X, info = integrate(x0, hc["t_end"], U, mu_0, P, hc["rtol"], hc["rtol"] * hc["state_scale"], t_out=t_out)
            end = classify_end(X, g, p, hc["state_scale"], 401, tc["classify"]["osc_tol"], tc["classify"]["eq_tol"])
            cyc = _NO_CYCLE
            if end["settled"] == "oscillation":
                cyc = confirm_cycle(X[-1], g, p, P, solver, candidates=pts, ptp_end=end["ptp_s"])
            rows.append(
                {
                    "deadband": db,
                    "gamma": g,
                    "start": name,
                    "start_near_equilibrium": near_eq,
                    "operating_max_re": op["max_re"] if op else np.nan,
                    "operating_locally_stable": bool(op and op["max_re"] < 0),
                    "status": "ok" if info["status"] == 0 else "failed",
                    "reason": info["reason"] if info["status"] else "",
                    **end,
                    **cyc,
                }
            )
    return rows


def classify_hidden(df):
    """Per (deadband, gamma): the oscillations found and their class by the paper's footnote.

    An oscillation (peak-to-peak of s above the threshold at the end of a run) is
    *self-excited* when some start in a small neighbourhood of an equilibrium (the smallest
    s offset from the operating equilibrium, or the unstable manifolds of the unstable
    equilibria) reaches it, and *hidden* when only starts away from every equilibrium do.
    Only oscillations confirmed by shooting (a converged, stable cycle whose peak-to-peak the
    run's final peak-to-peak matches to 5 %) count as attractors; they are told apart by the
    cycle's peak-to-peak of s (to 1 %).
    """
    import pandas as pd

    out = []
    for (db, g), grp in df.groupby(["deadband", "gamma"], sort=True):
        osc = grp[
            (grp["settled"] == "oscillation") & (grp["cycle_status"] == "stable") & (grp["cycle_ptp_rel_diff"] < 0.05)
        ].copy()
        osc["ptp_s"] = osc["cycle_amplitude_s"]
        unsettled = grp[(grp["settled"] == "oscillation") & ~grp.index.isin(osc.index)]
        classes = []
        if len(unsettled):
            classes.append(
                {
                    "deadband": db,
                    "gamma": g,
                    "ptp_s": np.nan,
                    "n_starts": int(len(unsettled)),
                    "operating_locally_stable": bool(grp["operating_locally_stable"].iloc[0]),
                    "class": "still oscillating at t_end, not (yet) within 5 % of a computed stable cycle",
                    "starts": ";".join(unsettled["start"].tolist()),
                }
            )
        amps = sorted(osc["ptp_s"].tolist())
        groups: list[list[float]] = []
        for a in amps:
            if groups and abs(a - groups[-1][-1]) <= 0.01 * a:
                groups[-1].append(a)
            else:
                groups.append([a])
        for gr in groups:
            members = osc[(osc["ptp_s"] >= min(gr) * (1 - 1e-12)) & (osc["ptp_s"] <= max(gr) * (1 + 1e-12))]
            self_exc = bool(members["start_near_equilibrium"].any())
            classes.append(
                {
                    "deadband": db,
                    "gamma": g,
                    "ptp_s": float(np.mean(gr)),
                    "n_starts": int(len(members)),
                    "operating_locally_stable": bool(grp["operating_locally_stable"].iloc[0]),
                    "class": "self-excited" if self_exc else "hidden",
                    "starts": ";".join(members["start"].tolist()),
                }
            )
        if not groups and not len(unsettled):
            eq_found = sorted({round(t, 4) for t in grp.loc[grp["settled"] == "equilibrium", "equilibrium_theta"]})
            classes.append(
                {
                    "deadband": db,
                    "gamma": g,
                    "ptp_s": 0.0,
                    "n_starts": 0,
                    "operating_locally_stable": bool(grp["operating_locally_stable"].iloc[0]),
                    "class": "none (equilibria only: theta = " + ", ".join(f"{t:.4f}" for t in eq_found) + ")",
                    "starts": "",
                }
            )
        out.extend(classes)
    return pd.DataFrame(out)


def _interval(gammas) -> tuple[float, float]:
    g = sorted(gammas)
    return (g[0], g[-1]) if g else (float("nan"), float("nan"))


def transient_macros(summary, summary_op, stab, config: dict) -> dict:
    """Numbers of the transients section: per-phase outcome (both starts), the transient-test intervals."""
    out: dict[str, object] = {}
    for prefix, summ in (("scen", summary), ("op", summary_op)):
        out.update(_phase_macros(summ, prefix))
    _stability_macros(stab, config, out)
    return out


def _phase_macros(summary, prefix: str) -> dict:
    out: dict[str, object] = {}
    for _, r in summary.iterrows():
        ph = f"{prefix} {r['phase']}"
        out[f"{ph} cycle amp s"] = float("nan")
        out[f"{ph} cycle floquet"] = float("nan")
        out[f"{ph} cycle rel diff"] = float("nan")
        if str(r.get("cycle_status", "")) in ("stable", "unstable"):
            out[f"{ph} cycle"] = f"a {r['cycle_status']} cycle"
            out[f"{ph} cycle amp s"] = float(r["cycle_amplitude_s"])
            out[f"{ph} cycle floquet"] = float(r["cycle_max_abs_floquet"])
            out[f"{ph} cycle rel diff"] = float(r["cycle_ptp_rel_diff"])
        else:
            out[f"{ph} cycle"] = "no cycle"
        out[f"{ph} gamma"] = float(r["gamma"])
        out[f"{ph} settled"] = str(r["settled"])
        out[f"{ph} theta"] = float(r["theta_end"])
        out[f"{ph} eq theta"] = float(r["equilibrium_theta"])
        out[f"{ph} ptp s"] = float(r["ptp_s"])
        out[f"{ph} operating"] = (
            "the operating equilibrium"
            if str(r["operating"]) == "True"
            else ("not the operating equilibrium" if r["settled"] != "oscillation" else "no equilibrium")
        )
        out[f"{ph} duration"] = float(r["t_end"] - r["t_start"])
    return out


def _stability_macros(stab, config: dict, out: dict) -> None:
    st = config["analysis"]["transients"]["stability_test"]
    out["stab delta"] = float(st["delta"])
    out["stab t end"] = float(st["t_end"])
    out["stab gamma lo"] = float(st["gamma_grid"]["start"])
    out["stab gamma hi"] = float(st["gamma_grid"]["stop"])
    out["stab n"] = int(st["gamma_grid"]["num"])
    for db in ("neglected", "respected"):
        d = stab[stab["deadband"] == db]
        if not len(d):
            continue
        grows = d[d["grows_after_100s"].astype(str) == "True"]["gamma"]
        lo, hi = _interval(grows)
        out[f"stab {db} n grows"] = int(len(grows))
        out[f"stab {db} grows lo"] = lo
        out[f"stab {db} grows hi"] = hi
        for f in st["radius_factors"]:
            col = f"left_{f:g}"
            if col in d:
                left = d[d[col].astype(str) == "True"]["gamma"]
                lo, hi = _interval(left)
                key = f"stab {db} left r{str(f).replace('.', 'p')}"
                out[key + " n"] = int(len(left))
                out[key + " lo"] = lo
                out[key + " hi"] = hi
        out[f"stab {db} max growth"] = float(d["growth"].max())
