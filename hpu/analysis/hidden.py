"""The search for coexisting (hidden) attractors, the paper's footnote on hidden oscillations.

Long transients from a documented set of starts (:func:`hidden_initial_conditions`) at a few
gammas and deadband readings, each classified by where it settled
(:func:`hpu.analysis.transient.classify_end`) and, where it oscillates, confirmed by shooting
(:func:`hpu.analysis.transient.confirm_cycle`); :func:`classify_hidden` tells self-excited
oscillations (reached from a neighbourhood of an equilibrium) from hidden ones. A run whose rotor
angle still turns at its end (:func:`rotation_turns`: net whole turns of theta_D between its two
end windows) is a *pole slipping* (rotating) solution, an outcome of its own.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from hpu.analysis.cycles import Solver
from hpu.analysis.ensemble import WINDOW_SAMPLES, run_to_answer
from hpu.analysis.operating import operating_point
from hpu.analysis.sweeps import chunk_indices, gamma_grid
from hpu.analysis.transient import NO_CYCLE, classify_end, confirm_cycle, equilibria
from hpu.model.equations import jacobian, pack
from hpu.model.params import Parameters, build_parameters

#: the classes of a confirmed oscillation by the paper's footnote (:func:`classify_hidden`)
SELF_EXCITED, HIDDEN = "self-excited", "hidden"
CYCLE_CLASSES = (SELF_EXCITED, HIDDEN)
#: a run whose rotor angle rotates at its end (:func:`rotation_turns`): its ``settled`` and its class
POLE_SLIP = "pole slipping"
#: the class of runs that end neither at an equilibrium nor on an oscillation nor rotating: a decaying
#: oscillation, an undecided end or a failed integration (``classify_end``'s other answers)
NOT_SETTLED = "not settled at t_end"


def rotation_turns(X: np.ndarray, window: int = WINDOW_SAMPLES) -> float:
    """Net turns of theta_D (column 0) from the first ``window`` samples of ``X`` to the last ``window``.

    ``X`` is a run's end as :func:`hpu.analysis.ensemble.run_to_answer` gives it: two windows
    500 s apart. An oscillation about an equilibrium (a libration) returns to the same mean angle;
    a rotating (pole-slipping) solution advances by the mean slip times omega_0 times 500 s. The
    mean over each window is compared, so a libration of any amplitude gives ~0 turns. NaN when
    either window is not finite.
    """
    a, b = X[:window, 0], X[-window:, 0]
    if not (np.all(np.isfinite(a)) and np.all(np.isfinite(b))):
        return float("nan")
    return float((np.mean(b) - np.mean(a)) / (2.0 * np.pi))


def is_rotating(turns: float) -> bool:
    """At least one whole net turn of theta_D between a run's two end windows (:func:`rotation_turns`)."""
    return bool(np.isfinite(turns) and abs(turns) >= 1.0)


@dataclass(frozen=True)
class HiddenEvents:
    """When a run of the search stops (config ``analysis.cycles.hidden.events``, :func:`hpu.analysis.ensemble.run_to_answer`)."""

    check: float
    settle_margin: float
    rel_change: float

    def as_dict(self) -> dict:
        """The settings as the keyword arguments of :func:`hpu.analysis.ensemble.run_to_answer`."""
        return {"check": self.check, "settle_margin": self.settle_margin, "rel_change": self.rel_change}


@dataclass(frozen=True)
class HiddenSettings:
    """The search for coexisting attractors (config ``analysis.cycles.hidden``, with the shared
    ``analysis.solver.state_scale`` and the classification tolerances of ``analysis.transients``).

    ``events`` is None for the fixed-length design (every run to ``t_end``).
    """

    gammas: tuple[float, ...]
    deadbands: tuple[str, ...]
    s_offsets: tuple[float, ...]
    slip_offsets: tuple[float, ...]
    manifold_offset: float
    t_end: float
    rtol: float
    chunks: int
    events: HiddenEvents | None
    state_scale: np.ndarray
    paper_start: tuple[float, ...]
    osc_tol: float
    eq_tol: float
    residual_tol: float  # analysis.stability.residual_tol: the equilibria's refinement

    @classmethod
    def from_config(cls, config: dict) -> "HiddenSettings":
        """From the whole config (the keys of ``analysis.cycles.hidden``, ``analysis.solver``, ``analysis.transients``
        and ``analysis.stability.residual_tol``).

        The gammas are the grid ``gamma_grid`` ({start, stop, num}, :func:`hpu.analysis.sweeps.gamma_grid`).
        """
        an = config["analysis"]
        hc, tc = an["cycles"]["hidden"], an["transients"]
        ev = hc["events"] if "events" in hc else None
        return cls(
            gammas=hidden_gammas(hc),
            deadbands=tuple(str(d) for d in hc["deadbands"]),
            s_offsets=tuple(float(d) for d in hc["s_offsets"]),
            slip_offsets=tuple(float(d) for d in hc["slip_offsets"]),
            manifold_offset=float(hc["manifold_offset"]),
            t_end=float(hc["t_end"]),
            rtol=float(hc["rtol"]),
            chunks=int(hc["chunks"]),
            events=None
            if ev is None
            else HiddenEvents(float(ev["check"]), float(ev["settle_margin"]), float(ev["rel_change"])),
            state_scale=np.asarray(an["solver"]["state_scale"], float),
            paper_start=tuple(float(v) for v in tc["initial_state"]),
            osc_tol=float(tc["classify"]["osc_tol"]),
            eq_tol=float(tc["classify"]["eq_tol"]),
            residual_tol=float(an["stability"]["residual_tol"]),
        )

    def tasks(self) -> list[tuple[str, float]]:
        """The (deadband, gamma) tasks of the search, deadband-major."""
        return _tasks(self.deadbands, self.gammas)


def hidden_gammas(hc: Mapping) -> tuple[float, ...]:
    """The gammas of the search: the grid ``gamma_grid`` of the block ``analysis.cycles.hidden``."""
    return tuple(round(float(g), 10) for g in gamma_grid(hc["gamma_grid"]))


def _tasks(deadbands, gammas) -> list[tuple[str, float]]:
    return [(str(db), float(g)) for db in deadbands for g in gammas]


def hidden_tasks(config: dict) -> list[tuple[str, float]]:
    """The (deadband, gamma) tasks of ``analysis.cycles.hidden`` (:meth:`HiddenSettings.tasks`), from the config."""
    hc = config["analysis"]["cycles"]["hidden"]
    return _tasks(hc["deadbands"], hidden_gammas(hc))


def hidden_initial_conditions(
    gamma: float, p: Parameters, hc: HiddenSettings | Mapping, paper_start, cycle_points: list
) -> list[tuple]:
    """The documented set of starts of the search for coexisting attractors.

    (name, near_equilibrium, x0): the paper's initial data; the operating equilibrium with
    s offset by each of ``s_offsets``, and displaced along its least stable eigenvector by the
    same amounts in s (the smallest of each counts as a start in the equilibrium's
    neighbourhood when the operating equilibrium is unstable: every small enough neighbourhood of
    a stable one lies in its own basin, so a start near it says nothing of self-excitation); both directions of the unstable eigenvectors of every unstable
    equilibrium (offset ``manifold_offset`` along the eigenvector, in the max-norm over the state
    scales, max|(x0 - x_e) / state_scale| = manifold_offset: the standard
    procedure for self-excited oscillations); and points on computed cycles of the
    neglected-deadband model (``cycle_points``: (gamma_c, period_c, x_c), from the amplitude branch);
    last, the starts that could reach a rotating (pole-slipping) solution: every equilibrium with s
    offset by each of ``slip_offsets`` (speeds far from synchronism, both signs; not in a small
    neighbourhood of the equilibrium).
    ``hc`` is a :class:`HiddenSettings` or a mapping with ``s_offsets``, ``slip_offsets``,
    ``manifold_offset``, ``state_scale`` and ``residual_tol``.
    """
    if isinstance(hc, Mapping):
        s_offsets, manifold_offset, scale = hc["s_offsets"], hc["manifold_offset"], hc["state_scale"]
        slip_offsets, residual_tol = hc["slip_offsets"], hc["residual_tol"]
    else:
        s_offsets, manifold_offset, scale = hc.s_offsets, hc.manifold_offset, hc.state_scale
        slip_offsets, residual_tol = hc.slip_offsets, hc.residual_tol
    scale = np.asarray(scale, float)
    P = pack(p)
    eqs = equilibria(gamma, p, P, residual_tol=residual_tol)
    balance = operating_point(gamma, p)
    U, mu_0 = balance.U, balance.mu_0
    op = next((e for e in eqs if e["operating"]), None)
    ics = [("paper_start", False, np.asarray(paper_start, float))]
    if op is not None:
        unstable_op = bool(op["max_re"] > 0)  # a stable equilibrium's small neighbourhood lies in its own basin
        for k, ds in enumerate(sorted(s_offsets)):
            x = op["x"].copy()
            x[1] += ds
            ics.append((f"operating_s+{ds:g}", k == 0 and unstable_op, x))
        # along the least stable eigenvector of the operating equilibrium, same sizes in s
        ev, V = np.linalg.eig(jacobian(op["x"], U, mu_0, P))
        v = V[:, int(np.argmax(ev.real))].real
        if abs(v[1]) > 0:
            for k, ds in enumerate(sorted(s_offsets)):
                ics.append((f"operating_eigvec_s+{ds:g}", k == 0 and unstable_op, op["x"] + ds * v / v[1]))
    for e in eqs:
        ev, V = np.linalg.eig(jacobian(e["x"], U, mu_0, P))
        for j in np.flatnonzero(ev.real > 0):
            v = V[:, j].real  # (the real part, whether the eigenvalue is real or one of a complex pair)
            v = v / np.max(np.abs(v / scale))
            for sign in (+1, -1):
                ics.append(
                    (
                        f"unstable_manifold_theta{e['theta']:.4f}_{'+' if sign > 0 else '-'}",
                        True,
                        e["x"] + sign * manifold_offset * v,
                    )
                )
            # 1e-12: a complex eigenvalue, not a real one with round-off in its imaginary part
            if abs(ev[j].imag) > 1e-12:
                break  # one of a complex pair is enough
    for k, (_, _, xc) in enumerate(cycle_points):
        ics.append((f"on_cycle_{k}", False, np.asarray(xc, float)))
    for e in eqs:
        for ds in sorted(slip_offsets):
            x = e["x"].copy()
            x[1] += ds
            ics.append((f"speed_theta{e['theta']:.4f}_s{ds:+g}", False, x))
    return ics


def hidden_chunk(config: dict, chunk: int, cycle_points: dict, threads: int = 1) -> list[dict]:
    """Brute-force runs of the hidden-oscillation search for one chunk of (deadband, gamma) tasks.

    ``cycle_points`` maps gamma (rounded to 1e-6) to a list of computed cycles (gamma_c, period_c, x_c).
    All runs of the chunk are one ensemble (:func:`hpu.analysis.ensemble.run_to_answer`, on
    ``threads`` cores); with ``analysis.cycles.hidden.events`` each stops when its answer is
    known (the criterion and time are recorded: ``end_criterion``, ``t_stop``), else at t_end.
    Each run is classified by :func:`classify_end`, and as :data:`POLE_SLIP` when its angle rotates
    at its end (:func:`rotation_turns`, recorded as ``rotation_turns``); ``pole_slip_t`` is the first
    check at which theta_D had drifted by more than 2 pi from its start (a slip on the way, NaN if none).
    """
    hs = HiddenSettings.from_config(config)
    tasks = hs.tasks()
    solver = Solver.from_config(config["analysis"]["solver"])
    runs = []  # (task data, start name, near_eq, x0)
    for i in chunk_indices(len(tasks), hs.chunks, chunk, "analysis.cycles.hidden.chunks"):
        db, g = tasks[i]
        p = build_parameters(config).replace(deadband=db)
        P = pack(p)
        balance = operating_point(g, p)
        eqs = equilibria(g, p, P, residual_tol=hs.residual_tol)
        op = next((e for e in eqs if e["operating"]), None)
        pts = cycle_points.get(round(g, 6), [])
        task = {
            "db": db,
            "g": g,
            "p": p,
            "P": P,
            "U": balance.U,
            "mu_0": balance.mu_0,
            "eqs": eqs,
            "op": op,
            "pts": pts,
        }
        for name, near_eq, x0 in hidden_initial_conditions(g, p, hs, hs.paper_start, pts):
            runs.append((task, name, near_eq, np.asarray(x0, float)))
    if not runs:
        return []
    results = run_to_answer(
        np.array([r[3] for r in runs]),
        hs.t_end,
        np.array([r[0]["U"] for r in runs]),
        np.array([r[0]["mu_0"] for r in runs]),
        np.array([r[0]["P"] for r in runs]),
        hs.rtol,
        hs.rtol * hs.state_scale,
        [[(e["x"], e["max_re"]) for e in r[0]["eqs"]] for r in runs],
        hs.state_scale,
        runs[0][0]["p"].theta_0,
        hs.osc_tol,
        hs.eq_tol,
        events=None if hs.events is None else hs.events.as_dict(),
        threads=threads,
    )
    rows = []
    for (task, name, near_eq, _), res in zip(runs, results, strict=True):
        g, p, P, op, X = task["g"], task["p"], task["P"], task["op"], res["X"]
        end = classify_end(X, g, p, hs.state_scale, WINDOW_SAMPLES, hs.osc_tol, hs.eq_tol, task["eqs"])
        turns = rotation_turns(X)
        if is_rotating(turns):  # never an oscillation, nor undecided: the angle rotates
            end["settled"] = POLE_SLIP
        cyc = NO_CYCLE
        if end["settled"] == "oscillation":
            cyc = confirm_cycle(X[-1], g, p, P, solver, candidates=task["pts"], ptp_end=end["ptp_s"])
        rows.append(
            {
                "deadband": task["db"],
                "gamma": g,
                "start": name,
                "start_near_equilibrium": near_eq,
                "operating_max_re": op["max_re"] if op else np.nan,
                "operating_locally_stable": bool(op and op["max_re"] < 0),
                "status": "ok" if res["status"] == 0 else "failed",
                "reason": res["reason"] if res["status"] else "",
                "end_criterion": res["criterion"],
                "t_stop": res["t_stop"],
                "pole_slip_t": res["pole_slip_t"],
                "rotation_turns": turns,
                **end,
                **cyc,
            }
        )
    return rows


def _class_row(db, g, grp, ptp_s, n_starts, cls, starts) -> dict:
    """One row of :func:`classify_hidden`."""
    return {"deadband": db, "gamma": g, "ptp_s": ptp_s, "n_starts": n_starts,
            "operating_locally_stable": bool(grp["operating_locally_stable"].iloc[0]), "class": cls, "starts": starts}  # fmt: skip


def classify_hidden(df):
    """Per (deadband, gamma): the oscillations found and their class by the paper's footnote.

    An oscillation (peak-to-peak of s above the threshold at the end of a run) is
    *self-excited* when some start in a small neighbourhood of an equilibrium (the smallest
    s offset from the operating equilibrium, or the unstable manifolds of the unstable
    equilibria) reaches it, and *hidden* when only starts away from every equilibrium do.
    Only oscillations confirmed by shooting (a converged, stable cycle whose peak-to-peak the
    run's final peak-to-peak matches to 5 %) count as attractors; they are told apart by the
    cycle's peak-to-peak of s (to 1 %). Runs whose angle rotates at their end (``settled`` is
    :data:`POLE_SLIP`) form one class :data:`POLE_SLIP` of their own, with their starts. Runs that end
    neither way (a decaying oscillation, an undecided end, a failed run) form the class
    :data:`NOT_SETTLED`, with their counts by kind; "none (equilibria only)" means that every run
    reached an equilibrium.
    """
    import pandas as pd

    out = []
    for (db, g), grp in df.groupby(["deadband", "gamma"], sort=True):

        def add(ptp_s, members, cls, db=db, g=g, grp=grp):
            out.append(_class_row(db, g, grp, ptp_s, int(len(members)), cls, ";".join(members["start"].tolist())))

        osc = grp[
            (grp["settled"] == "oscillation") & (grp["cycle_status"] == "stable") & (grp["cycle_ptp_rel_diff"] < 0.05)
        ].copy()
        osc["ptp_s"] = osc["cycle_amplitude_s"]
        unsettled = grp[(grp["settled"] == "oscillation") & ~grp.index.isin(osc.index)]
        if len(unsettled):
            add(np.nan, unsettled, "still oscillating at t_end, not (yet) within 5 % of a computed stable cycle")
        slips = grp[grp["settled"] == POLE_SLIP]
        if len(slips):
            add(float(slips["ptp_s"].max()), slips, POLE_SLIP)
        pending = grp[~grp["settled"].isin(["oscillation", "equilibrium", POLE_SLIP])]
        if len(pending):
            kinds = pending["settled"].value_counts().sort_index()
            add(np.nan, pending, NOT_SETTLED + ": " + ", ".join(f"{k} ({n})" for k, n in kinds.items()))
        amps = sorted(osc["ptp_s"].tolist())
        groups: list[list[float]] = []
        for a in amps:
            if groups and abs(a - groups[-1][-1]) <= 0.01 * a:
                groups[-1].append(a)
            else:
                groups.append([a])
        for gr in groups:
            # 1 -+ 1e-12: the group's own ends included against round-off, not a setting
            members = osc[(osc["ptp_s"] >= min(gr) * (1 - 1e-12)) & (osc["ptp_s"] <= max(gr) * (1 + 1e-12))]
            add(float(np.mean(gr)), members, SELF_EXCITED if members["start_near_equilibrium"].any() else HIDDEN)
        if not groups and not len(unsettled) and not len(slips) and not len(pending):
            eq_found = sorted({round(t, 4) for t in grp.loc[grp["settled"] == "equilibrium", "equilibrium_theta"]})
            add(0.0, grp.iloc[:0], "none (equilibria only: theta = " + ", ".join(f"{t:.4f}" for t in eq_found) + ")")
    return pd.DataFrame(out)
