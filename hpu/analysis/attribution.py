"""Attribution: which difference between the faithful and the consistent model makes the window.

The consistent variant is the faithful parameter set with the named changes of
:data:`hpu.model.consistent.CHANGES` applied. For each change this module computes the
stability of the operating equilibrium theta = theta_0 over gamma = U / U_nom, its
instability intervals (crossings refined by Brent's method on the rightmost real part,
:func:`hpu.analysis.consistent.instability_interval_rows`), whether each crossing is a Hopf point
(a complex pair, with its frequency and first Lyapunov coefficient l1 from
:func:`hpu.analysis.hopf.hopf_point_at`) and the critical mode with its participation, in two
directions:

* ``applied``: the change applied alone to the faithful parameter set;
* ``removed``: every change but this one applied (the change removed alone from the consistent set).

The readings of ``analysis.attribution.readings`` (deadband, flux, derived) are switched
alone on both variants (``reading_faithful``, ``reading_consistent``).

:func:`governor_box` repeats the question of the changes that remove the window
(:func:`removing_changes`) over the plausible box of the two unpublished governor values
(``analysis.codim2.uncertainty``: T_c and sigma) on the grid ``analysis.attribution.governor_box``:
at each grid point the Hopf points (:func:`hpu.analysis.hopf.find_hopf_points`) of the faithful
model and of each such change applied alone, on the attribution's gamma grid.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass

import numpy as np
import pandas as pd

from hpu.analysis.consistent import equilibrium_scan, instability_interval_rows
from hpu.analysis.hopf import find_hopf_points, hopf_point_at
from hpu.analysis.operating import operating_point
from hpu.analysis.sweeps import gamma_grid
from hpu.config import apply_overrides
from hpu.model.consistent import CHANGE_NAMES, CHANGES, apply_changes, consistent_targets
from hpu.model.params import Parameters, build_parameters, faithful_parameters

#: the change of the consistent mapping that replaces a reading (others keep the config's reading)
READING_CHANGES = {"flux": "flux_park"}
#: a crossing is a Hopf point when its critical pair has omega above this (rad/s), else a real eigenvalue's:
#: a guard against round-off, not a setting (critical_mode gives nan without an oscillatory pair; the model's
#: crossing pairs are far above 1e-6 rad/s)
HOPF_OMEGA_FLOOR = 1e-6


def case_parameters(config: dict, changes, reading: dict | None = None) -> Parameters:
    """The faithful parameter set of ``config`` (with ``reading`` overrides) with ``changes`` applied."""
    cfg = copy.deepcopy(config)
    cfg["model"]["variant"] = "faithful"
    cfg["model"]["reading"].update(reading or {})
    base = build_parameters(cfg)
    d = apply_changes(faithful_parameters(cfg), consistent_targets(cfg), changes)
    return base.replace(**d)


@dataclass(frozen=True)
class Attribution:
    """Settings of the attribution (config ``analysis.attribution``): the gamma grid of the
    equilibria and the readings switched alone on both variants (``{"deadband": "respected", ...}``);
    the central-difference steps of the crossings' transversality and l1 (config ``analysis.stability.hopf``)."""

    gammas: np.ndarray
    readings: tuple[tuple[str, str], ...]
    h_transversal: float
    h_forms: float

    @classmethod
    def from_config(cls, ana: dict, hopf: dict) -> "Attribution":
        """The settings from config ``analysis.attribution`` (``ana``) and ``analysis.stability.hopf`` (``hopf``)."""
        g = ana["gamma_grid"]
        readings = tuple((k, v) for k, v in ana["readings"].items())
        return cls(gamma_grid(g), readings, float(hopf["h_transversal"]), float(hopf["h_forms"]))


def cases(s: Attribution) -> list[dict]:
    """The cases of the attribution: label, direction, change and the changes applied."""
    everything = list(CHANGE_NAMES)
    out = [
        {"direction": "base", "change": "faithful", "changes": [], "reading": {}},
        {"direction": "base", "change": "consistent", "changes": everything, "reading": {}},
    ]
    for c in CHANGES:
        out.append({"direction": "applied", "change": c.name, "changes": [c.name], "reading": {}})
        rest = [n for n in everything if n != c.name]
        out.append({"direction": "removed", "change": c.name, "changes": rest, "reading": {}})
    for key, value in s.readings:
        reading = {key: value}
        out.append({"direction": "reading_faithful", "change": f"{key}={value}", "changes": [], "reading": reading})
        drop = READING_CHANGES.get(key)
        rest = [n for n in everything if n != drop]
        out.append({"direction": "reading_consistent", "change": f"{key}={value}", "changes": rest, "reading": reading})
    return out


def _crossing(
    p: Parameters, gamma: float, bracketed: bool, mg_form: str, side: str, s: Attribution, residual_tol: float
) -> dict:
    """Kind, frequency and l1 of the crossing at one end of an interval."""
    if not bracketed:
        return {f"kind_{side}": "grid_end"}
    hp = hopf_point_at(gamma, p, mg_form, h_transversal=s.h_transversal, h_forms=s.h_forms, residual_tol=residual_tol)
    kind = "hopf" if np.isfinite(hp.omega) and hp.omega > HOPF_OMEGA_FLOOR else "real"
    return {
        f"kind_{side}": kind,
        f"omega_{side}": hp.omega if kind == "hopf" else float("nan"),
        f"l1_{side}": hp.l1 if kind == "hopf" else float("nan"),
        f"criticality_{side}": hp.criticality if kind == "hopf" else "",
    }


def attribution_case(p: Parameters, case: dict, s: Attribution, xtol: float, residual_tol: float) -> list[dict]:
    """Rows of one case (its parameters ``p``, :func:`case_parameters`): one per instability interval,
    or one row saying there is none. ``xtol``: the Brent tolerance of the crossings (config
    ``analysis.stability.hopf.xtol``); ``residual_tol``: the refined equilibria's (config
    ``analysis.stability.residual_tol``)."""
    mg_form = p.mg_form  # the reading model.reading.mg_form
    rows = equilibrium_scan(p, s.gammas, mg_form, residual_tol=residual_tol)
    ok = [r for r in rows if r["status"] == "ok"]
    worst = max(ok, key=lambda r: r["crit_real"]) if ok else {}
    at_one = min(ok, key=lambda r: abs(r["gamma"] - 1.0)) if ok else {}
    head = {
        "direction": case["direction"],
        "change": case["change"],
        "n_changes": len(case["changes"]),
        "n_points": len(rows),
        "n_failed": len(rows) - len(ok),
        "n_unstable_points": sum(not r["stable"] for r in ok),
        "stable_at_1": bool(at_one.get("stable", False)),
        "em_freq_Hz_at_1": at_one.get("em_freq_Hz", float("nan")),
        "max_crit_real": worst.get("crit_real", float("nan")),
        "max_crit_gamma": worst.get("gamma", float("nan")),
        "max_crit_freq_Hz": worst.get("crit_freq_Hz", float("nan")),
        "max_crit_p_em": worst.get("crit_p_em", float("nan")),
        "max_crit_states": worst.get("crit_states", ""),
    }
    intervals = instability_interval_rows(p, rows, xtol, mg_form, residual_tol=residual_tol)
    if not intervals:
        return [head | {"n_intervals": 0, "index": -1, "status": "ok" if ok else "failed"}]
    out = []
    for i, iv in enumerate(intervals):
        row = head | {"n_intervals": len(intervals), "index": i}
        row |= {k: iv[k] for k in ("gamma_1", "gamma_2", "width", "mid_crit_real", "mid_crit_freq_Hz")}
        row |= {"mid_crit_p_em": iv["mid_crit_p_em"], "mid_crit_states": iv["mid_crit_states"]}
        row |= _crossing(p, iv["gamma_1"], iv["gamma_1_bracketed"], mg_form, "1", s, residual_tol)
        row |= _crossing(p, iv["gamma_2"], iv["gamma_2_bracketed"], mg_form, "2", s, residual_tol)
        out.append(row | {"status": "ok"})
    return out


def attribution_table(
    case_params: list[tuple[dict, Parameters]], s: Attribution, xtol: float, residual_tol: float
) -> list[dict]:
    """:func:`attribution_case` for every (case, its parameters) of :func:`cases`."""
    return [row for case, p in case_params for row in attribution_case(p, case, s, xtol, residual_tol)]


def removing_changes(attribution: pd.DataFrame) -> list[str]:
    """The changes that remove the faithful window when applied alone (rows of
    ``results/attribution/attribution.csv`` with direction "applied" and no interval), in the order of
    :data:`hpu.model.consistent.CHANGES`."""
    rows = attribution[(attribution["direction"] == "applied") & (attribution["status"] == "ok")]
    gone = set(rows.loc[rows["n_intervals"] == 0, "change"])
    return [c.name for c in CHANGES if c.name in gone]


#: the spacings of the governor box's grid (config ``analysis.attribution.governor_box.spacing``)
SPACINGS = {"log": np.geomspace, "linear": np.linspace}
#: the governor values of the box and their parameter entries
BOX_KEYS = {"T_c": "parameters.governor.T_c", "sigma": "parameters.governor.sigma"}


def governor_box_values(box: dict, ranges: dict) -> dict[str, np.ndarray]:
    """The grid values of T_c and sigma: ``box["num"]`` points over each one's range (``ranges``: config
    ``analysis.codim2.uncertainty``), spaced as ``box["spacing"]`` (config ``analysis.attribution.governor_box``)."""
    space = SPACINGS[box["spacing"]]
    return {k: space(*(float(v) for v in ranges[k]["range"]), int(box["num"])) for k in BOX_KEYS}


def box_parameters(config: dict, changes, T_c: float, sigma: float) -> Parameters:
    """:func:`case_parameters` of ``config`` with the paper's (faithful) T_c and sigma set to the given values."""
    return case_parameters(apply_overrides(config, {BOX_KEYS["T_c"]: T_c, BOX_KEYS["sigma"]: sigma}), changes)


def box_window(p: Parameters, gammas: np.ndarray, xtol: float, hopf: dict, residual_tol: float) -> dict:
    """The Hopf points of the operating equilibrium of ``p`` on ``gammas`` (:func:`find_hopf_points`, Brent to
    ``xtol``; ``hopf``: config ``analysis.stability.hopf``, its difference steps): their number, the first and the
    last (the window's ends, NaN without one), and whether the equilibrium is stable at both ends of the grid."""
    pts = find_hopf_points(
        p, gammas, xtol, h_transversal=hopf["h_transversal"], h_forms=hopf["h_forms"], residual_tol=residual_tol
    )
    g = sorted(h.gamma for h in pts)
    ends = [operating_point(float(x), p, residual_tol=residual_tol) for x in (gammas[0], gammas[-1])]
    return {
        "n_hopf": len(g),
        "gamma_1": g[0] if g else float("nan"),
        "gamma_2": g[-1] if g else float("nan"),
        "stable_at_ends": all(e.status == "ok" and e.stable for e in ends),
    }


def governor_box(config: dict, names: list[str], s: Attribution, xtol: float, residual_tol: float) -> list[dict]:
    """One row per grid point of ``analysis.attribution.governor_box`` (T_c, sigma over their ranges of
    ``analysis.codim2.uncertainty``) and case: the faithful model, and each change of ``names`` (those that
    remove the window at the nominal governor, :func:`removing_changes`) applied alone; :func:`box_window` on the
    attribution's gamma grid. ``xtol``, ``residual_tol``: as :func:`attribution_case`."""
    values = governor_box_values(config["analysis"]["attribution"]["governor_box"],
                                 config["analysis"]["codim2"]["uncertainty"])  # fmt: skip
    hopf = config["analysis"]["stability"]["hopf"]
    rows = []
    for T_c in values["T_c"]:
        for sigma in values["sigma"]:
            for case, changes in [("faithful", [])] + [(n, [n]) for n in names]:
                p = box_parameters(config, changes, float(T_c), float(sigma))
                row = {"T_c": float(T_c), "sigma": float(sigma), "case": case}
                rows.append(row | box_window(p, s.gammas, xtol, hopf, residual_tol))
    return rows
