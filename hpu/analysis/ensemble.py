"""Batched ensembles of transients: many runs of system (model) in one compiled call.

The sweeps (the hidden-oscillation search, the paper's 1000 s transient test of stability, the
brute-force amplitude runs) integrate many independent runs, each from its own start, at its own
voltage U, setting mu_0 and parameters. :func:`integrate_batch` integrates them in one compiled
call with ``numba.prange`` over the runs, on ``threads`` cores (a rule's ``threads:``). Each run is
the kernel of :func:`hpu.analysis.integrator.integrate` on its own data, so a batched run equals
the serial run bit for bit, whatever the number of threads.

:func:`resume_batch` advances runs that paused at a common time to the next pause, exactly as
an uninterrupted run would continue (see :func:`hpu.analysis.integrator._dopri_template`); the
event-terminated hidden search (:mod:`hpu.analysis.transient`) is built on it.
"""

from __future__ import annotations

import numba
import numpy as np
from numba import njit, prange

from hpu.analysis.integrator import MAX_STEPS, N_EVENTS, STATUS_TEXT, _dopri_model, _info
from hpu.model.states import N_STATES


@njit(cache=True, parallel=True)
def _batch(X0, T0, t_stop, t_end, U, MU0, P, rtol, ATOL, H0, t_out, max_steps):
    """Runs k = 0..n-1 from (T0[k], X0[k], H0[k]) until t_stop (pause) or t_end; output at t_out."""
    n = X0.shape[0]
    X = np.empty((n, N_STATES))
    Y = np.empty((n, t_out.shape[0], N_STATES))
    H = np.empty(n)
    T = np.empty(n)
    steps = np.zeros((n, 3), dtype=np.int64)
    cross = np.zeros((n, N_EVENTS), dtype=np.int64)
    gres = np.zeros(n)
    for k in prange(n):
        y, Yk, ns, nr, st, h, t, nc, _, gr = _dopri_model(
            X0[k], T0[k], t_stop, t_end, U[k], MU0[k], P[k], rtol, ATOL[k], H0[k], np.inf, t_out, max_steps
        )
        X[k] = y
        Y[k] = Yk
        H[k] = h
        T[k] = t
        steps[k, 0] = ns
        steps[k, 1] = nr
        steps[k, 2] = st
        cross[k] = nc
        gres[k] = gr
    return X, Y, H, T, steps, cross, gres


def _per_run(a, n: int, width: int | None = None) -> np.ndarray:
    """``a`` as one row per run: a scalar or a single row is repeated ``n`` times."""
    a = np.asarray(a, float)
    if width is None:
        return np.ascontiguousarray(np.broadcast_to(a, (n,)))
    return np.ascontiguousarray(np.broadcast_to(a, (n, width)))


def set_threads(threads: int) -> int:
    """Use ``threads`` cores for the ensembles (at most numba's pool); returns the number set."""
    if int(threads) < 1:
        raise ValueError(f"threads: {threads!r} is not a positive integer")
    n = min(int(threads), numba.config.NUMBA_NUM_THREADS)
    numba.set_num_threads(n)
    return n


def resume_batch(X0, T0, H0, t_stop, t_end, U, mu_0, P, rtol, atol, t_out=None, threads=1):
    """Advance runs from (T0, X0) with proposed steps H0 until the first step reaching ``t_stop``.

    Returns (X, Y, H, T, info): states, dense output at ``t_out`` (absolute times; NaN where not
    reached), the steps proposed for the next resume, the times reached, and per run
    ``n_steps``, ``n_rejected``, ``status`` arrays, ``crossings`` (n, N_EVENTS) and ``max_event_residual``.
    """
    X0 = np.ascontiguousarray(X0, dtype=float)
    n = X0.shape[0]
    t_out = np.zeros(0) if t_out is None else np.ascontiguousarray(t_out, dtype=float)
    set_threads(threads)
    X, Y, H, T, s, cross, gres = _batch(
        X0, _per_run(T0, n), float(t_stop), float(t_end), _per_run(U, n), _per_run(mu_0, n),
        _per_run(P, n, np.shape(P)[-1]), float(rtol), _per_run(atol, n, N_STATES), _per_run(H0, n),
        t_out, MAX_STEPS,
    )  # fmt: skip
    return X, Y, H, T, {"n_steps": s[:, 0], "n_rejected": s[:, 1], "status": s[:, 2], "crossings": cross,
                        "max_event_residual": gres}  # fmt: skip


def integrate_batch(X0, t_end, U, mu_0, P, rtol, atol, t_out=None, threads=1):
    """:func:`hpu.analysis.integrator.integrate` for many runs at once (``numba.prange``).

    ``X0`` is (n, 9); ``U``, ``mu_0`` scalars or (n,); ``P`` one packed parameter array or
    (n, N_PACKED); ``atol`` (9,) or (n, 9); ``t_out`` common output times. Returns
    (X_end (n, 9), X (n, len(t_out), 9), infos), infos a list of the dicts ``integrate`` returns.
    """
    X0 = np.ascontiguousarray(X0, dtype=float)
    n = X0.shape[0]
    X, Y, _, _, s = resume_batch(X0, 0.0, 0.0, t_end, t_end, U, mu_0, P, rtol, atol, t_out, threads=threads)
    infos = [
        _info(a, b, c, nc, 0.0, gr)
        for a, b, c, nc, gr in zip(s["n_steps"], s["n_rejected"], s["status"], s["crossings"],
                                   s["max_event_residual"], strict=True)
    ]  # fmt: skip
    return X, Y, infos[:n]


# --------------------------------------------------------------------------------------
# runs stopped when the answer is known (the hidden-oscillation search)
# --------------------------------------------------------------------------------------
#: samples of the classification windows (4 s, as :func:`hpu.analysis.transient.classify_end` reads them)
WINDOW_SAMPLES = 401
#: samples of the finer grid on the same window on which the Poincare section s' = 0 is located
SECTION_SAMPLES = 2001
WINDOW = 4.0
#: spacing of the two classification windows [s]
WINDOW_GAP = 500.0


def windows_t_out(t_c: float) -> np.ndarray:
    """The classification window ending at ``t_c`` (4 s, 401 samples)."""
    return np.linspace(t_c - WINDOW, t_c, WINDOW_SAMPLES)


def section_ptp(s: np.ndarray) -> float:
    """Peak-to-peak of s on the Poincare section s' = 0: the local maxima and minima of the samples,
    each refined by the parabola through it and its neighbours; NaN without both a maximum and a minimum."""
    a, b, c = s[:-2], s[1:-1], s[2:]
    curv = a - 2.0 * b + c
    with np.errstate(divide="ignore", invalid="ignore"):
        vertex = b - (c - a) ** 2 / (8.0 * curv)
    vmax = vertex[(b > a) & (b >= c) & (curv < 0)]
    vmin = vertex[(b < a) & (b <= c) & (curv > 0)]
    if not len(vmax) or not len(vmin):
        return float("nan")
    return float(np.max(vmax) - np.min(vmin))


def run_to_answer(
    X0, t_end, U, mu_0, P, rtol, atol, equilibria, scale, theta_0, osc_tol, eq_tol, events=None, threads=1
) -> list[dict]:
    """Runs of the hidden-oscillation search, each stopped when its answer is known.

    ``equilibria[k]`` lists (x_eq, max_real) of the equilibria of run k (theta_D = theta - theta_0).
    Without ``events`` every run goes to ``t_end`` (the fixed-length design). With ``events``
    (``check``, ``settle_margin``, ``rel_change`` of ``analysis.cycles.hidden.events``) the runs
    pause every ``check`` seconds (exactly: a paused run resumes as if uninterrupted) and stop at
    the first check t_c >= 500 s where

    * **settled**: at t_c and at the check before, the nearest equilibrium is locally stable
      (max Re < 0), the scaled distance |(x - x_eq) / scale| to it is below
      ``settle_margin * eq_tol`` and has not grown since that check, and the peak-to-peak of s
      over the 4 s window is below ``osc_tol``;
    * **oscillation converged**: the peak-to-peak of s on the Poincare section s' = 0
      (:func:`section_ptp`, over the 4 s window) exceeds ``osc_tol`` and changed by at most
      ``rel_change`` (relative) between each of the last four checks.

    Otherwise a run ends at ``t_end`` ("t_end"). A pole slip (net drift of theta_D by more than
    2 pi since the start, seen at the checks) is recorded as ``pole_slip_t`` but does not stop a
    run: the fixed-length classification names where the run goes after the slip. Each result:
    ``X`` (two 4 s windows 500 s apart, ending at the stop, as ``classify_end`` reads them),
    ``criterion``, ``t_stop``, ``pole_slip_t``, ``status``, ``reason``, ``n_steps``.
    """
    X0 = np.ascontiguousarray(X0, dtype=float)
    n = X0.shape[0]
    S = np.asarray(scale, float)
    Us, M0, Ps = _per_run(U, n), _per_run(mu_0, n), _per_run(P, n, np.shape(P)[-1])
    At = _per_run(atol, n, N_STATES)
    if events is None:
        t_out = np.concatenate([windows_t_out(t_end - WINDOW_GAP), windows_t_out(t_end)])
        _, Y, _, _, s = resume_batch(X0, 0.0, 0.0, t_end, t_end, Us, M0, Ps, rtol, At, t_out, threads=threads)
        return [_result(Y[k], "t_end", t_end, np.nan, s, k) for k in range(n)]
    check = float(events["check"])
    n_checks = int(round(t_end / check))
    gap = int(round(WINDOW_GAP / check))
    if abs(n_checks * check - t_end) > 1e-9 * t_end or abs(gap * check - WINDOW_GAP) > 1e-9 or n_checks <= gap:
        raise ValueError(
            f"analysis.cycles.hidden.events.check: {check!r} must divide t_end = {t_end!r} and {WINDOW_GAP:g} s "
            f"(and be shorter than t_end - {WINDOW_GAP:g} s)"
        )
    margin, rel = float(events["settle_margin"]), float(events["rel_change"])
    out: list[dict | None] = [None] * n
    hist: list[list[dict]] = [[] for _ in range(n)]
    X, T, H = X0.copy(), np.zeros(n), np.zeros(n)
    steps = np.zeros(n, dtype=np.int64)
    slip = np.full(n, np.nan)
    active = np.arange(n)
    for m in range(1, n_checks + 1):
        t_c = m * check
        tw, tf = windows_t_out(t_c), np.linspace(t_c - WINDOW, t_c, SECTION_SAMPLES)
        t_all = np.concatenate([tw, tf])
        order = np.argsort(t_all, kind="stable")
        where = np.empty_like(order)
        where[order] = np.arange(order.size)
        a = active
        Xa, Ya, Ha, Ta, s = resume_batch(
            X[a], T[a], H[a], t_c, t_end, Us[a], M0[a], Ps[a], rtol, At[a], t_all[order], threads=threads
        )
        X[a], H[a], T[a] = Xa, Ha, Ta
        steps[a] += s["n_steps"]
        keep = []
        for j, k in enumerate(a):
            win, fine = Ya[j][where[: tw.size]], Ya[j][where[tw.size :]]
            st = int(s["status"][j])
            h = _check_stats(win, fine, equilibria[k], S, theta_0, X0[k, 0])
            hist[k].append(h)
            if len(hist[k]) > max(gap, 4) + 1:  # what the criteria and the earlier window need
                hist[k].pop(0)
            if np.isnan(slip[k]) and h["slip"]:
                slip[k] = t_c
            before = hist[k][-1 - gap]["win"] if len(hist[k]) > gap else np.full_like(win, np.nan)
            crit = None
            if st != 0 or not np.all(np.isfinite(win)):
                crit = "failed"
            elif m == n_checks:
                crit = "t_end"
            elif len(hist[k]) > gap:
                crit = _criterion(hist[k], osc_tol, eq_tol * margin, rel)
            if crit is None:
                keep.append(k)
                continue
            out[k] = {
                "X": np.concatenate([before, win]),
                "criterion": crit,
                "t_stop": float(t_c),
                "pole_slip_t": float(slip[k]),
                "status": st,
                "reason": STATUS_TEXT[st],
                "n_steps": int(steps[k]),
            }
        active = np.array(keep, dtype=np.int64)
        if not active.size:
            break
    return out


def _result(Y, criterion, t_stop, slip_t, s, k) -> dict:
    st = int(s["status"][k])
    return {"X": Y, "criterion": criterion, "t_stop": float(t_stop), "pole_slip_t": float(slip_t), "status": st,
            "reason": STATUS_TEXT[st], "n_steps": int(s["n_steps"][k])}  # fmt: skip


def _check_stats(win, fine, eqs, S, theta_0, theta_D0) -> dict:
    """What the criteria read at one check: window ptp of s, section ptp, nearest equilibrium."""
    x = win[-1].copy()
    slip = bool(abs(x[0] - theta_D0) > 2.0 * np.pi)
    x[0] = np.mod(theta_0 + x[0], 2.0 * np.pi) - theta_0
    d, stable = np.inf, False
    for x_eq, max_re in eqs:
        dk = float(np.max(np.abs((x - x_eq) / S)))
        if dk < d:
            d, stable = dk, bool(max_re < 0.0)
    return {"win": win, "ptp": float(np.ptp(win[:, 1])), "section": section_ptp(fine[:, 1]), "distance": d,
            "stable": stable, "slip": slip}  # fmt: skip


def _criterion(hist: list[dict], osc_tol: float, settle_tol: float, rel: float) -> str | None:
    """ "settled" / "oscillation converged" / None from the checks so far (see :func:`run_to_answer`)."""
    now, prev = hist[-1], hist[-2]
    if (
        now["stable"] and prev["stable"] and now["distance"] < settle_tol and prev["distance"] < settle_tol
        and now["distance"] <= prev["distance"] and now["ptp"] < osc_tol and prev["ptp"] < osc_tol
    ):  # fmt: skip
        return "settled"
    sec = [h["section"] for h in hist[-5:]]
    if len(sec) == 5 and np.all(np.isfinite(sec)) and min(sec) > osc_tol:
        if all(abs(b - a) <= rel * b for a, b in zip(sec[:-1], sec[1:], strict=True)):
            return "oscillation converged"
    return None
