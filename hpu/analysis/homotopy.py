"""Homotopies from the paper's reading to the physical one, for each change that removes the window.

The attribution (:mod:`hpu.analysis.attribution`) switches each change of
:data:`hpu.model.consistent.CHANGES` on or off. Here a change is made gradually: one scalar h
moves the fields the change moves from the faithful value (h = 0, the paper's reading) to the
changed value (h = 1), every other parameter as in the faithful model. A change whose fields
span a decade or more (ratio >= ``log_span``: T_J from J to 2H, omega_0 from the mechanical to
the electrical value, with k, which the change derives from omega_0 as k (omega_0 / omega_0^paper)^2)
is interpolated geometrically, x(h) = x_0 (x_1 / x_0)^h, so that the derived k follows omega_0
exactly; the others (theta_0 from the printed to the rated value) linearly. Fields that are
labels (the inertia reading) are not interpolated: they only name the reading.

The Hopf points of the operating equilibrium at h = 0 are the window [gamma_1, gamma_2]. Along h
they move on one curve of the extended Hopf system of :mod:`hpu.analysis.codim2` (Kuznetsov
2004, Sec. 10.2.2) with a = h: the same residual, predictor and corrector
(:func:`hpu.analysis.codim2.correct`, :func:`~hpu.analysis.codim2.tangent`,
:func:`~hpu.analysis.codim2.continue_direction`), only the parameters of a point are those of
h. The window closes where the two Hopf points meet: the fold of that curve in h (the tangent's
h component changes sign), refined by :func:`hpu.analysis.codim2.refine_event`. The value of
each field there is the physical value at which the window vanishes; its ratio to the paper's
value says how far from the paper the window survives.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np
import pandas as pd

from hpu.analysis.attribution import case_parameters
from hpu.analysis.balance import generator_torque_of, solve_balance, turbine_torque_st
from hpu.analysis.codim2 import Codim2Settings, continue_direction, correct, refine_event, tangent
from hpu.analysis.hopf import find_hopf_points, hopf_points
from hpu.analysis.hopf_system import STENCIL_OFFSETS, STENCIL_WEIGHTS, HopfSystem, N, extended_system
from hpu.analysis.sweeps import gamma_grid
from hpu.model.consistent import apply_changes, change, consistent_targets
from hpu.model.equations import T_C, jacobian, pack
from hpu.model.params import Parameters, faithful_parameters

#: index of h in the unknowns u = (z, v_re, v_im, omega, gamma, h) of the extended system
H = 3 * N + 2


def interpolation(d0: dict, d1: dict, log_span: float) -> dict[str, str]:
    """How each numeric field that differs between ``d0`` and ``d1`` is interpolated: "log" or "linear".

    All fields of a change are interpolated alike: geometrically when one of them spans a
    ratio of ``log_span`` or more and all keep their sign (then derived fields such as k =
    k_0 (omega_0 / omega_0^paper)^2 follow exactly), else linearly.
    """
    moved = {k: (d0[k], d1[k]) for k in d1 if isinstance(d1[k], (int, float)) and not isinstance(d1[k], bool)
             and d1[k] != d0[k]}  # fmt: skip
    same_sign = all(a * b > 0 for a, b in moved.values())
    wide = any(max(abs(a / b), abs(b / a)) >= log_span for a, b in moved.values() if a * b > 0)
    return {k: "log" if (same_sign and wide) else "linear" for k in moved}


def interpolate(d0: dict, d1: dict, scales: dict[str, str], h: float) -> dict:
    """The fields of ``scales`` at h: x_0 (x_1 / x_0)^h ("log") or x_0 + h (x_1 - x_0) ("linear")."""
    out = {}
    for k, scale in scales.items():
        a, b = float(d0[k]), float(d1[k])
        out[k] = a * (b / a) ** h if scale == "log" else a + h * (b - a)
    return out


@dataclass
class Homotopy:
    """The parameters along one change: ``base`` (h = 0) with the fields of ``scales`` moved to ``d1``."""

    change: str
    base: Parameters
    d0: dict
    d1: dict
    scales: dict[str, str]

    def __post_init__(self):
        self.at = lru_cache(maxsize=256)(self._at)

    def _at(self, h: float) -> Parameters:
        return self.base.replace(**interpolate(self.d0, self.d1, self.scales, float(h)))

    def values(self, h: float) -> dict:
        """The interpolated fields at h."""
        return interpolate(self.d0, self.d1, self.scales, float(h))


@dataclass
class HomotopySystem(HopfSystem):
    """The extended Hopf system of :mod:`hpu.analysis.codim2` with a = h of a :class:`Homotopy`.

    The residual and the columns of z, v, omega and gamma are codim2's compiled
    :func:`~hpu.analysis.codim2.extended_system` at the parameters of h; the h column, where
    several packed parameters move together, is the five-point central difference of that
    residual in h (step ``delta`` max(1, |h|), the stencil codim2 uses for its a column).
    """

    homotopy: Homotopy | None = None
    P: np.ndarray = field(init=False)
    w: np.ndarray = field(init=False)

    def __post_init__(self):
        self.P = pack(self.p)
        self.w = np.zeros(N, complex)
        self._mg = generator_torque_of(self.p, self.mg_form)
        self._mt1 = turbine_torque_st(1.0, self.p)

    def _at(self, gamma: float, a: float):
        if not -1.0 <= a <= 2.0:  # a predictor far outside [0, 1]: a failed step (nan residual), not an overflow
            return np.full_like(self.P, np.nan), gamma * self.p.U_nom, np.nan
        q = self.homotopy.at(float(a))
        U = gamma * q.U_nom
        return pack(q), U, solve_balance(U, q, self.mg_form).mu_0

    def _balance_h(self, q: Parameters, gamma: float) -> tuple[float, float]:
        """(mu_0, d mu_0 / d gamma) of the balance of ``q`` (as :meth:`HopfSystem.balance`, for the parameters of h)."""
        U = gamma * q.U_nom
        b = solve_balance(U, q, self.mg_form)
        if b.saturated:
            return b.mu_0, 0.0
        # complex step 1e-30: exact to round-off for any step this small, not a setting
        step = 1e-30 * max(abs(U), 1.0)
        mg = generator_torque_of(q, self.mg_form)
        return b.mu_0, float((mg(U + 1j * step, q.theta_0, q) / turbine_torque_st(1.0, q)).imag / step * q.U_nom)

    def _system(self, u, h: float, with_jacobian: bool):
        q = self.homotopy.at(float(h))
        gamma = float(u[3 * N + 1])
        mu_0, dmu_0 = self._balance_h(q, gamma)
        return extended_system(np.ascontiguousarray(u, dtype=float), gamma * q.U_nom, mu_0, q.U_nom, dmu_0,
                               pack(q), T_C, self.sc, self.w.real.copy(), self.w.imag.copy(), self.delta,
                               with_jacobian)  # fmt: skip

    def evaluate(self, u, with_jacobian: bool = True) -> tuple[np.ndarray, np.ndarray]:
        """(residual, Jacobian) at ``u``; nan where h is far outside [0, 1] (a failed predictor step)."""
        h = float(u[3 * N + 2])
        if not -1.0 <= h <= 2.0:
            return np.full(3 * N + 2, np.nan), np.full((3 * N + 2, 3 * N + 3), np.nan)
        res, D = self._system(u, h, with_jacobian)
        if with_jacobian:
            d = self.delta * max(1.0, abs(h))
            col = np.zeros(3 * N + 2)
            for off, wgt in zip(STENCIL_OFFSETS, STENCIL_WEIGHTS, strict=True):
                col += wgt * self._system(u, h + off * d, False)[0]
            D[:, 3 * N + 2] = col / (12.0 * d)
        return res, D


def _start(hom: Homotopy, hp, mg_form, s: Codim2Settings) -> tuple[HomotopySystem, np.ndarray]:
    """The extended system at a Hopf point ``hp`` of h = 0, corrected onto the curve with h fixed."""
    sc = np.maximum(np.abs(hp.x0), 1.0)
    sys = HomotopySystem(hom.base, "h", sc, mg_form, homotopy=hom, delta=s.delta, residual_tol=s.residual_tol)
    P, U, mu_0 = sys._at(hp.gamma, 0.0)
    Jz = jacobian(hp.x0, U, mu_0, P) * sc[None, :] / sc[:, None]
    lam, V = np.linalg.eig(Jz)
    i = int(np.argmin(np.abs(lam - 1j * hp.omega)))
    v = V[:, i] / np.linalg.norm(V[:, i])
    u = np.concatenate([hp.x0 / sc, v.real, v.imag, [lam[i].imag, hp.gamma, 0.0]])
    sys.set_phase(u)
    u, _ = correct(sys, u, np.eye(3 * N + 3)[H], s.newton_tol, s.newton_max_iter)
    return sys, u


@dataclass
class HomotopyBranch:
    """One Hopf curve of a homotopy in (gamma, h), through a Hopf point of h = 0."""

    points: list  # rows: s, gamma, h, omega (ordered by arclength)
    events: list  # rows: kind ("fold" in h, "exit" through a gamma bound), gamma, h, omega
    stop: tuple[str, str]  # why each end stopped (codim2.continue_direction)


def _fold_event(sys: HomotopySystem, t_ref: np.ndarray):
    """The h component of the tangent (oriented along ``t_ref``): it changes sign at a fold in h."""
    return lambda v: tangent(sys.jac(v), t_ref)[H]


def _exit_event(bound: float):
    """gamma - ``bound``: it changes sign where the branch crosses a gamma bound."""
    return lambda v: v[3 * N + 1] - bound


def homotopy_branches(hom: Homotopy, hps, settings: Codim2Settings, mg_form: str | None = None) -> list:
    """The Hopf curves of ``hom`` through the Hopf points ``hps`` of h = 0 (one branch per point not
    already on an earlier branch), continued both ways while gamma and h are in ``settings``' bounds.

    Events, each refined on the curve by :func:`hpu.analysis.codim2.refine_event`: the folds in h
    with 0 < h < 1 (the h component of the tangent changes sign: two Hopf points meet) and the
    exits through a gamma bound with 0 < h < 1 (the Hopf point leaves the range studied).
    """
    branches, covered = [], set()
    for index, hp in enumerate(hps):
        if index in covered:
            continue
        covered.add(index)
        sys, u0 = _start(hom, hp, mg_form, settings)
        if u0 is None:
            branches.append(HomotopyBranch([], [], ("start not corrected", "")))
            continue
        t0 = tangent(sys.jac(u0))
        fwd, stop_f = continue_direction(sys, u0, t0, settings)
        bwd, stop_b = continue_direction(sys, u0, -t0, settings)
        branch = [(u, -t) for u, t in bwd[::-1]] + fwd[1:]
        us = [u for u, _ in branch]
        ga = np.array([[u[3 * N + 1], u[H]] for u in us])
        arc = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(ga, axis=0), axis=1))])
        points = [{"s": arc[i], "gamma": ga[i, 0], "h": ga[i, 1], "omega": us[i][3 * N]} for i in range(len(us))]
        dhdt = np.array([t[H] for _, t in branch])
        events = []
        for i in range(len(us) - 1):
            inside = 0.0 < ga[i, 1] < 1.0 and 0.0 < ga[i + 1, 1] < 1.0
            if inside and np.sign(dhdt[i]) != np.sign(dhdt[i + 1]):
                events.append(("fold", refine_event(sys, us[i], us[i + 1], _fold_event(sys, branch[i][1]), settings)))
            for bound in settings.gamma_bounds:
                if (ga[i, 0] - bound) * (ga[i + 1, 0] - bound) < 0 and 0.0 < min(ga[i, 1], ga[i + 1, 1]) < 1.0:
                    events.append(("exit", refine_event(sys, us[i], us[i + 1], _exit_event(bound), settings)))
        events = [{"kind": k, "gamma": float(u[3 * N + 1]), "h": float(u[H]), "omega": float(u[3 * N])}
                  for k, u in events if u is not None]  # fmt: skip
        for i in range(len(ga) - 1):  # the Hopf points of h = 0 this branch passes through
            if ga[i, 1] * ga[i + 1, 1] <= 0 and ga[i, 1] != ga[i + 1, 1]:
                g0 = ga[i, 0] + (ga[i + 1, 0] - ga[i, 0]) * (0.0 - ga[i, 1]) / (ga[i + 1, 1] - ga[i, 1])
                covered.add(int(np.argmin([abs(h.gamma - g0) for h in hps])))
        branches.append(HomotopyBranch(points, events, (stop_b, stop_f)))
    return branches


def grid_windows(
    hom: Homotopy, h_grid, gamma_grid, xtol: float, mg_form: str | None, residual_tol: float
) -> list[dict]:
    """The Hopf gammas of :func:`hpu.analysis.hopf.hopf_points` at each h of ``h_grid``
    (rows h, n_hopf, gamma_1, gamma_2): an independent check of the curves, and the figure's markers."""
    rows = []
    for h in h_grid:
        q = hom.at(float(h))
        g = sorted(hopf_points(q, gamma_grid, xtol, mg_form, residual_tol=residual_tol))
        rows.append({"h": float(h), "n_hopf": len(g), "gamma_1": g[0] if g else math.nan,
                     "gamma_2": g[-1] if g else math.nan})  # fmt: skip
    return rows


def vanishing_row(hom: Homotopy, branches: list, n_hopf_h0: int) -> dict:
    """One row of the homotopy table: where the window vanishes (the largest h of a fold or exit
    event: beyond it no branch from h = 0 has a Hopf point in the gamma range), how
    (``mechanism``: "fold" or "exit"), the physical value of each field there and its ratio to
    the paper's value."""
    fields = sorted(hom.scales)
    row = {"change": hom.change, "fields": " ".join(fields), "scale": " ".join(hom.scales[k] for k in fields),
           "n_hopf_h0": n_hopf_h0, "n_branches": len(branches),
           "stops": "; ".join(f"{a}, {b}" for a, b in (br.stop for br in branches))}  # fmt: skip
    events = [e for br in branches for e in br.events]
    for br in branches:  # a branch still inside at h = 1 keeps the window: no vanishing h
        if any(pt["h"] >= 1.0 for pt in br.points):
            return row | {"status": "window at h = 1", "mechanism": "", "h_vanish": math.nan}
    if not events:
        return row | {"status": "no event", "mechanism": "", "h_vanish": math.nan}
    e = max(events, key=lambda e: e["h"])
    vals = hom.values(e["h"])
    row |= {"status": "ok", "mechanism": e["kind"], "h_vanish": e["h"], "gamma_vanish": e["gamma"],
            "omega_vanish": e["omega"]}  # fmt: skip
    for k in fields:
        row |= {f"{k}_paper": float(hom.d0[k]), f"{k}_physical": float(hom.d1[k]), f"{k}_vanish": vals[k],
                f"{k}_ratio": vals[k] / float(hom.d0[k])}  # fmt: skip
    return row


def homotopy_settings(config: dict) -> Codim2Settings:
    """The continuation settings of config ``analysis.homotopy`` (h bounded to [0, 1]), with the starting
    Hopf points' equilibria refined to ``analysis.stability.residual_tol`` and completed with the steps
    ``analysis.stability.hopf.h_transversal`` and ``h_forms``. ``delta`` and ``same_event`` are codim2's
    (``analysis.codim2.delta``, ``analysis.codim2.same_event``): the homotopy's branches compute neither l1 nor de-duplicated events,
    the field completes the shared settings."""
    ana, st = config["analysis"]["homotopy"], config["analysis"]["stability"]
    return Codim2Settings(ds=ana["ds"], ds_min=ana["ds_min"], ds_max=ana["ds_max"], max_points=ana["max_points"],
                          gamma_bounds=tuple(ana["gamma_bounds"]), a_bounds=(0.0, 1.0), xtol=ana["xtol"],
                          newton_tol=ana["newton_tol"], newton_max_iter=ana["newton_max_iter"],
                          delta=config["analysis"]["codim2"]["delta"],
                          event_tol=ana["event_tol"], event_max_iter=ana["event_max_iter"],
                          residual_tol=st["residual_tol"], h_transversal=st["hopf"]["h_transversal"],
                          h_forms=st["hopf"]["h_forms"],
                          same_event=config["analysis"]["codim2"]["same_event"])  # fmt: skip


def homotopy_tables(config: dict, names: list[str]) -> dict[str, pd.DataFrame]:
    """The homotopies of ``names`` (config ``analysis.homotopy``): ``summary`` (one row per change,
    :func:`vanishing_row` with the change's primary field), ``curves`` (the branch points) and ``grid``
    (:func:`grid_windows`)."""
    ana = config["analysis"]["homotopy"]
    base = case_parameters(config, [])
    d0 = faithful_parameters(config)
    targets = consistent_targets(config)
    settings = homotopy_settings(config)
    gammas = gamma_grid(ana["start_grid"])
    hps = find_hopf_points(base, gammas, xtol=ana["xtol"], mg_form=base.mg_form, h_transversal=settings.h_transversal,
                           h_forms=settings.h_forms, residual_tol=settings.residual_tol)  # fmt: skip
    summary, curves, grid = [], [], []
    for name in names:
        c = change(name)
        d1 = apply_changes(d0, targets, [name])
        hom = Homotopy(name, base, d0, d1, interpolation(d0, d1, ana["log_span"]))
        branches = homotopy_branches(hom, hps, settings, base.mg_form)
        row = vanishing_row(hom, branches, len(hps))
        primary = next(f for f in c.fields if f in hom.scales)
        row |= {"label": c.label, "tex": c.tex, "field": primary, "paper": float(d0[primary]),
                "physical": float(d1[primary]), "physical_ratio": float(d1[primary]) / float(d0[primary]),
                "vanish": row.get(f"{primary}_vanish", math.nan), "ratio": row.get(f"{primary}_ratio", math.nan)}  # fmt: skip
        summary.append(row)
        curves += [{"change": name, "branch": b} | pt for b, br in enumerate(branches) for pt in br.points]
        h_grid = np.linspace(0.0, 1.0, ana["h_grid_num"])
        grid += [{"change": name} | r for r in grid_windows(hom, h_grid, gammas, ana["xtol"], base.mg_form,
                                                            settings.residual_tol)]  # fmt: skip
    return {"summary": pd.DataFrame(summary), "curves": pd.DataFrame(curves), "grid": pd.DataFrame(grid)}
