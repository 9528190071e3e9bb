"""Deadband reading: the unstable manifolds of the saddles, the hidden/self-excited class, the basin map.

* :func:`manifold_runs`: at each gamma of ``analysis.deadband.gamma_grid``, runs from both sides
  of the unstable eigenvector of every unstable (Newton-refined) equilibrium at each offset of
  ``analysis.deadband.offsets`` (:func:`hpu.analysis.hidden.hidden_initial_conditions` with
  that ``manifold_offset``), plus one start on the stable cycle of the family; one batched
  ensemble (:func:`hpu.analysis.ensemble.run_to_answer`, event termination), each run classified
  (:func:`hpu.analysis.transient.classify_end`) and, where it oscillates, confirmed by shooting;
* :func:`converged_classes`: the fate of each manifold start is *converged* when it is the same at
  the two smallest offsets; :func:`hpu.analysis.hidden.classify_hidden` then classifies the
  cycle from the smallest offset's runs of the converged starts;
* :func:`deadband_basin_map` and :func:`manifold_curves`: the attractor reached from a grid of
  (theta_D0, s_0) (the other states at the operating equilibrium), and the saddles' unstable
  manifolds as curves to draw on it.
"""

from __future__ import annotations

import numpy as np

from hpu.analysis.cycles import Solver
from hpu.analysis.deadband import DeadbandSettings, deadband_solver, respected
from hpu.analysis.ensemble import WINDOW_SAMPLES, integrate_batch, run_to_answer, section_ptp
from hpu.analysis.hidden import CYCLE_CLASSES, classify_hidden, hidden_initial_conditions
from hpu.analysis.operating import operating_point
from hpu.analysis.transient import NO_CYCLE, classify_end, confirm_cycle, equilibria
from hpu.model.equations import pack

MANIFOLD = "unstable_manifold"
#: relative distance of a run's section peak-to-peak of s from the stable cycle's that counts as the cycle (basin map)
CYCLE_REL = 0.1


def saddle_starts(gamma, p, offsets, scale, *, residual_tol: float) -> list[tuple]:
    """(offset, name, x0): both sides of the unstable eigenvector of each unstable equilibrium, per offset.

    The saddles (Newton-refined by :func:`hpu.analysis.equilibria.find_equilibria`) and their
    unstable directions come from :func:`hidden_initial_conditions` called with unit scales and
    offset 1, which puts its start at x_e +- v / max|v| along the eigenvector. Each direction is
    then set to the scaled size ``offset``: x0 = x_e + offset * d / max|d / scale|. ``residual_tol``: the
    saddles' refinement (config ``analysis.stability.residual_tol``).
    """
    S = np.asarray(scale, float)
    hc = {"s_offsets": [], "slip_offsets": [], "manifold_offset": 1.0, "state_scale": np.ones_like(S),
          "residual_tol": residual_tol}  # fmt: skip
    eqs = {f"{MANIFOLD}_theta{e['theta']:.4f}": e["x"] for e in equilibria(gamma, p, residual_tol=residual_tol)}
    out = []
    for name, _, x in hidden_initial_conditions(gamma, p, hc, np.zeros_like(S), []):
        if not name.startswith(MANIFOLD):
            continue
        x_e = eqs[name[:-2]]
        d = x - x_e
        out += [(off, name, x_e + off * d / np.max(np.abs(d / S))) for off in offsets]
    return out


def _starts(gamma, p, st: DeadbandSettings, scale, paper_start, cycle, residual_tol: float) -> list[tuple]:
    """(offset, name, near_eq, x0) of one gamma: the saddle starts per offset, then the on-cycle start."""
    out = [
        (off, name, True, x0) for off, name, x0 in saddle_starts(gamma, p, st.offsets, scale, residual_tol=residual_tol)
    ]
    if cycle is not None:
        hc = {"s_offsets": [], "slip_offsets": [], "manifold_offset": st.offsets[0], "state_scale": scale,
              "residual_tol": residual_tol}  # fmt: skip
        ics = hidden_initial_conditions(gamma, p, hc, paper_start, [cycle])
        out += [(np.nan, n, near, x0) for n, near, x0 in ics if n.startswith("on_cycle")]
    return out


def manifold_runs(p, solver: Solver, st: DeadbandSettings, scale, classify: dict, events, paper_start,
                  stable_cycles: dict, *, residual_tol: float, threads: int = 1) -> list[dict]:  # fmt: skip
    """The runs of the offset study (results/deadband/manifold_runs.csv).

    ``stable_cycles`` maps each grid gamma (rounded to 1e-6) to (gamma, period, x0) of the family's
    stable cycle there (absent where there is none); ``classify`` holds ``osc_tol`` and ``eq_tol``;
    ``residual_tol`` is the equilibria's refinement (config ``analysis.stability.residual_tol``).
    """
    p, sv = respected(p), deadband_solver(solver, st)
    P = pack(p)
    runs = []
    for g in st.gammas:
        g = float(g)
        op = operating_point(g, p)
        eqs = equilibria(g, p, P, residual_tol=residual_tol)
        cyc = stable_cycles.get(round(g, 6))
        for off, name, near, x0 in _starts(g, p, st, scale, paper_start, cyc, residual_tol):
            runs.append({"g": g, "U": op.U, "mu_0": op.mu_0, "eqs": eqs, "op_re": op.max_real, "cyc": cyc,
                         "offset": off, "start": name, "near": near, "x0": np.asarray(x0, float)})  # fmt: skip
    if not runs:
        return []
    res = run_to_answer(
        np.array([r["x0"] for r in runs]), st.t_end, np.array([r["U"] for r in runs]),
        np.array([r["mu_0"] for r in runs]), P, st.run_rtol, st.run_rtol * np.asarray(scale, float),
        [[(e["x"], e["max_re"]) for e in r["eqs"]] for r in runs], scale, p.theta_0,
        classify["osc_tol"], classify["eq_tol"], events=events, threads=threads,
    )  # fmt: skip
    rows = []
    for r, out in zip(runs, res, strict=True):
        end = classify_end(
            out["X"], r["g"], p, scale, WINDOW_SAMPLES, classify["osc_tol"], classify["eq_tol"], r["eqs"]
        )
        cyc = NO_CYCLE
        if end["settled"] == "oscillation":
            cands = [r["cyc"]] if r["cyc"] is not None else []
            cyc = confirm_cycle(out["X"][-1], r["g"], p, P, sv, candidates=cands, ptp_end=end["ptp_s"])
        rows.append({"deadband": "respected", "gamma": r["g"], "offset": r["offset"], "start": r["start"],
                     "start_near_equilibrium": r["near"], "operating_max_re": r["op_re"],
                     "operating_locally_stable": bool(r["op_re"] < 0), "status": "ok" if out["status"] == 0 else "failed",
                     "end_criterion": out["criterion"], "t_stop": out["t_stop"], "pole_slip_t": out["pole_slip_t"],
                     **end, **cyc, "fate": fate(end, cyc)})  # fmt: skip
    return rows


def fate(end: dict, cyc: dict) -> str:
    """Where a run went: "equilibrium theta = ...", "cycle" (confirmed stable cycle) or the classify_end label."""
    if end["settled"] == "equilibrium":
        return f"equilibrium theta = {end['equilibrium_theta']:.4f}"
    if end["settled"] == "oscillation" and cyc["cycle_status"] == "stable" and cyc["cycle_ptp_rel_diff"] < 0.05:
        return "cycle"
    return str(end["settled"])


#: the class of a grid gamma where no start (the saddles' manifolds, the family's stable cycle where
#: the grid has one) reaches a stable cycle; and of one where Newton failed on the grid, so that no
#: start on the stable cycle could run
NO_STABLE_CYCLE = "no stable cycle"
NOT_TESTED = "no cycle to start from (Newton failed)"


def converged_classes(runs, offsets, failed=frozenset()) -> tuple[list[dict], list[dict]]:
    """Per gamma and manifold start: the fate at each offset and whether it converged; the class per gamma.

    A start's fate is converged when it is the same at the two smallest offsets. The class
    (:func:`hpu.analysis.hidden.classify_hidden`) uses the runs at the smallest offset of the
    converged starts and the on-cycle start; a gamma with no cycle found is :data:`NO_STABLE_CYCLE`
    unless no on-cycle start ran because Newton failed on the grid at that gamma (``failed``: the
    gammas rounded to 1e-6), which is :data:`NOT_TESTED`. Returns (fate rows, class rows).
    """
    import pandas as pd

    small = sorted(offsets)[:2]
    fates, classes = [], []
    man = runs[runs["start"].str.startswith(MANIFOLD)]
    for (g, start), grp in man.groupby(["gamma", "start"], sort=True):
        by = {float(o): f for o, f in zip(grp["offset"], grp["fate"], strict=True)}
        conv = all(o in by for o in small) and by[small[0]] == by[small[1]]
        fates.append({"gamma": g, "start": start, **{f"fate_{o:g}": by.get(float(o), "") for o in sorted(offsets, reverse=True)},
                      "converged": conv, "converged_fate": by[small[0]] if conv else ""})  # fmt: skip
    fdf = pd.DataFrame(fates)
    for g, grp in runs.groupby("gamma", sort=True):
        ok_starts = set(fdf[(fdf["gamma"] == g) & fdf["converged"]]["start"]) if len(fdf) else set()
        keep = grp[
            ((grp["offset"] == small[0]) & grp["start"].isin(ok_starts)) | grp["start"].str.startswith("on_cycle")
        ]
        n_man = int((fdf["gamma"] == g).sum()) if len(fdf) else 0
        cls = classify_hidden(keep) if len(keep) else pd.DataFrame()
        cycles = cls[cls["class"].isin(CYCLE_CLASSES)] if len(cls) else cls
        started = grp["start"].str.startswith("on_cycle").any()
        label = NOT_TESTED if not started and round(float(g), 6) in failed else NO_STABLE_CYCLE
        if len(cycles):
            label = ", ".join(sorted(set(cycles["class"])))
        classes.append({"gamma": g, "class": label, "n_manifold_starts": n_man, "n_converged": len(ok_starts),
                        "ptp_s": float(cycles["ptp_s"].iloc[0]) if len(cycles) else np.nan,
                        "operating_locally_stable": bool(grp["operating_locally_stable"].iloc[0])})  # fmt: skip
    return fates, classes


def basin_starts(p, st: DeadbandSettings) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The grid of starts: theta_D0 x s_0 (the other states at the operating equilibrium at ``basin_gamma``)."""
    op = operating_point(st.basin_gamma, respected(p))
    n_s, n_th = st.basin_size
    th = np.linspace(*st.basin_theta_D, n_th)
    s = np.linspace(*st.basin_s, n_s)
    TH, S = np.meshgrid(th, s)
    X0 = np.tile(op.x, (TH.size, 1))
    X0[:, 0], X0[:, 1] = TH.ravel(), S.ravel()
    return TH.ravel(), S.ravel(), X0


def deadband_basin_map(p, st: DeadbandSettings, scale, classify: dict, events, cycle_ptp: float, separatrix_ptp: float,
              *, residual_tol: float, threads: int = 1) -> list[dict]:  # fmt: skip
    """The attractor reached from each start of :func:`basin_starts` (results/deadband/basin.csv).

    Batched runs with event termination (:func:`run_to_answer`, up to ``basin_t_end``). Both
    attractors are approached slowly (the cycle's multiplier and the equilibrium's least damped
    eigenvalue are within a few 1e-3 of neutral), so each run is labelled, in this order
    (column ``decided_by``):

    * "settled": stopped as settled, or at t_end within ``eq_tol`` of a stable equilibrium with the
      window's peak-to-peak of s below ``osc_tol``: that equilibrium;
    * "cycle": the section peak-to-peak of s within ``CYCLE_REL`` of the stable cycle's ``cycle_ptp``;
    * "trend": the peak-to-peak of s over the last window against the window 500 s earlier and
      against the unstable cycle's ``separatrix_ptp`` (the separatrix on the way in): smaller than
      both and shrinking -> the nearest stable equilibrium; larger than both and growing -> the cycle;
    * otherwise "undecided".
    """
    p = respected(p)
    P = pack(p)
    op = operating_point(st.basin_gamma, p)
    eqs = equilibria(st.basin_gamma, p, P, residual_tol=residual_tol)
    stable_eqs = [e for e in eqs if e["max_re"] < 0]
    th, s, X0 = basin_starts(p, st)
    S = np.asarray(scale, float)
    res = run_to_answer(X0, st.basin_t_end, op.U, op.mu_0, P, st.basin_rtol, st.basin_rtol * S,
                        [[(e["x"], e["max_re"]) for e in eqs]] * len(X0), S, p.theta_0,
                        classify["osc_tol"], classify["eq_tol"], events=events, threads=threads)  # fmt: skip
    rows = []
    for k, out in enumerate(res):
        x = out["X"][-1].copy()
        x[0] = np.mod(p.theta_0 + x[0], 2 * np.pi) - p.theta_0
        d = [float(np.max(np.abs((x - e["x"]) / S))) for e in stable_eqs]
        near = stable_eqs[int(np.argmin(d))]
        near_label = "operating equilibrium" if near["operating"] else f"equilibrium theta = {near['theta']:.4f}"
        before, now = out["X"][:WINDOW_SAMPLES, 1], out["X"][-WINDOW_SAMPLES:, 1]
        ptp_b, ptp_n = float(np.ptp(before)), float(np.ptp(now))
        ptp_sec = section_ptp(now)
        if out["criterion"] == "settled" or (ptp_n < classify["osc_tol"] and min(d) < classify["eq_tol"]):
            attractor, by = near_label, "settled"
        elif abs(ptp_sec - cycle_ptp) <= CYCLE_REL * cycle_ptp:
            attractor, by = "cycle", "cycle"
        elif ptp_n < separatrix_ptp and ptp_n < ptp_b:
            attractor, by = near_label, "trend"
        elif ptp_n > separatrix_ptp and ptp_n > ptp_b:
            attractor, by = "cycle", "trend"
        else:
            attractor, by = "undecided", "undecided"
        rows.append({"theta_D0": th[k], "s_0": s[k], "attractor": attractor, "decided_by": by,
                     "criterion": out["criterion"], "t_stop": out["t_stop"], "ptp_s_end": ptp_n,
                     "ptp_s_before": ptp_b, "pole_slip_t": out["pole_slip_t"]})  # fmt: skip
    return rows


def manifold_curves(p, st: DeadbandSettings, scale, *, residual_tol: float) -> list[dict]:
    """The saddles' unstable manifolds at ``basin_gamma``: (theta_D, s) samples of runs from both sides.

    Starts from :func:`saddle_starts` at the smallest offset; ``manifold_t`` seconds of each run at ``manifold_samples`` times (results/deadband/manifolds.csv, one row per sample).
    """
    p = respected(p)
    P = pack(p)
    op = operating_point(st.basin_gamma, p)
    ics = [
        (n, x0) for _, n, x0 in saddle_starts(st.basin_gamma, p, [min(st.offsets)], scale, residual_tol=residual_tol)
    ]
    if not ics:
        return []
    t = np.linspace(0.0, st.manifold_t, st.manifold_samples)
    _, Y, _ = integrate_batch(np.array([x for _, x in ics]), st.manifold_t, op.U, op.mu_0, P, st.run_rtol,
                              st.run_rtol * np.asarray(scale, float), t_out=t)  # fmt: skip
    return [
        {"start": n, "t": t[i], "theta_D": Y[k, i, 0], "s": Y[k, i, 1]}
        for k, (n, _) in enumerate(ics)
        for i in range(len(t))
    ]


def manifold_tables(p, solver: Solver, st: DeadbandSettings, an: dict, grid, threads: int = 1) -> dict:
    """The offset study's tables (manifold_runs, manifold_fates, classes) and the manifold curves at ``basin_gamma``
    (manifolds), from the config's ``analysis`` block and grid.csv."""
    import pandas as pd

    from hpu.analysis.deadband import stable_cycles

    scale, tol = np.asarray(an["solver"]["state_scale"], float), an["stability"]["residual_tol"]
    cycles = stable_cycles(grid.to_dict("records"))
    runs = pd.DataFrame(manifold_runs(p, solver, st, scale, an["transients"]["classify"], an["cycles"]["hidden"]["events"],
                                      an["transients"]["initial_state"], cycles, residual_tol=tol, threads=threads))  # fmt: skip
    failed = {round(float(g), 6) for g in grid.loc[grid["status"] == "failed", "gamma"]} - set(cycles)
    fates, classes = converged_classes(runs, st.offsets, failed)
    off = an["cycles"]["hidden"]["manifold_offset"]
    for c in classes:
        c["hidden_search_offset"] = off
    return {"manifold_runs": runs, "manifold_fates": pd.DataFrame(fates), "classes": pd.DataFrame(classes),
            "manifolds": pd.DataFrame(manifold_curves(p, st, scale, residual_tol=tol))}  # fmt: skip


#: the columns of basin.csv (a failed precondition is one row with these empty and its status, reason)
BASIN_COLUMNS = ("theta_D0", "s_0", "attractor", "decided_by", "criterion", "t_stop", "ptp_s_end", "ptp_s_before",
                 "pole_slip_t")  # fmt: skip
PRECONDITION_FAILED = "precondition failed"


def basin_tables(p, st: DeadbandSettings, an: dict, grid, threads: int = 1) -> dict:
    """The basin map (basin.csv) at ``basin_gamma``, or one status row when its precondition fails.

    The map needs a stable and an unstable deadband cycle at ``basin_gamma`` (a grid gamma inside
    the bistability interval: the stable cycle's and the separatrix's peak-to-peak of s label the
    runs). Without them the stage does not fail: basin.csv holds one row with status
    ``PRECONDITION_FAILED`` and the reason, and the report states it.
    """
    import pandas as pd

    scale = np.asarray(an["solver"]["state_scale"], float)
    at = grid[((grid["gamma"] - st.basin_gamma).abs() < 1e-9) & (grid["status"] == "ok")]
    g, u = at[at["branch"] == "stable"], at[at["branch"] == "unstable"]
    if not len(g) or not len(u):
        have = ", ".join(sorted(set(at["branch"]))) or "no cycle"
        reason = (f"analysis.deadband.basin.gamma = {st.basin_gamma:g} has {have} on the family's grid; the map needs "
                  "a stable and an unstable deadband cycle there (a grid gamma inside the bistability interval)")  # fmt: skip
        row = dict.fromkeys(BASIN_COLUMNS, np.nan) | {"status": PRECONDITION_FAILED, "reason": reason}
        return {"basin": pd.DataFrame([row])}
    rows = deadband_basin_map(p, st, scale, an["transients"]["classify"], an["cycles"]["hidden"]["events"],
                     float(g["amplitude_s"].iloc[0]), float(u["amplitude_s"].iloc[0]), residual_tol=an["stability"]["residual_tol"],
                     threads=threads)  # fmt: skip
    return {"basin": pd.DataFrame([r | {"status": "ok", "reason": ""} for r in rows])}
