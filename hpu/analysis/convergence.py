"""Convergence of the headline numbers by factors of 10 and 100 (issue 28, item 4).

Each headline number is recomputed with one solver setting multiplied by each factor of
``analysis.convergence.factors`` (looser and tighter), the others at their configured
values; a setting is named by its dotted config key, so its base value is the one the
stage that reports the number uses. The numbers and the functions that compute them:

* the Hopf points of the operating equilibrium (:func:`hpu.analysis.hopf.find_hopf_points`
  on ``analysis.stability.hopf.gamma_grid``);
* the period and the peak-to-peak of s of the limit cycle at point B, solved at point B's
  gamma by :func:`hpu.analysis.cycle_branch.cycle_at` from the nearest computed orbit of the
  cycles stage;
* the classes of the hidden-oscillation search at one (deadband, gamma) task
  (:func:`hpu.analysis.hidden.hidden_chunk`, :func:`hpu.analysis.hidden.classify_hidden`);
* the two folds of the deadband family (:func:`hpu.analysis.deadband.refolded`: the points of the
  deadband stage's family nearest each fold shot again at the stepped setting, and the fold fitted
  through them as that stage fits it);
* the instability windows of the attribution's two base cases (faithful and consistent,
  :func:`hpu.analysis.attribution.case_parameters`,
  :func:`hpu.analysis.consistent.instability_interval_rows`), at the Brent tolerance the
  attribution stage uses (``analysis.stability.hopf.xtol``).

A stepped value below ``analysis.convergence.floor`` (what the setting's method can reach,
DOPRI5 about 1e-13) is not computed: its row has status ``below_floor``.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass

import numpy as np
import pandas as pd

from hpu.analysis.attribution import case_parameters
from hpu.analysis.consistent import equilibrium_scan, instability_interval_rows
from hpu.analysis.cycle_branch import cycle_at, nearest_cycle
from hpu.analysis.cycles import Solver
from hpu.analysis.deadband import DeadbandSettings, refolded
from hpu.analysis.hidden import classify_hidden, hidden_chunk
from hpu.analysis.hopf import find_hopf_points
from hpu.model.consistent import CHANGE_NAMES
from hpu.model.params import build_parameters


@dataclass(frozen=True)
class ConvergenceSettings:
    """Settings of the convergence stage (config ``analysis.convergence``)."""

    factors: tuple[float, ...]
    floor: dict
    hopf: tuple[str, ...]
    cycle: tuple[str, ...]
    hidden: tuple[str, ...]
    hidden_factors: tuple[float, ...]
    hidden_task: tuple[str, float]
    deadband: tuple[str, ...]
    attribution: tuple[str, ...]

    @classmethod
    def from_config(cls, conv: dict) -> "ConvergenceSettings":
        """From the block ``analysis.convergence``."""
        h = conv["hidden"]
        return cls(
            factors=tuple(float(f) for f in conv["factors"]),
            floor={str(k): float(v) for k, v in conv["floor"].items()},
            hopf=tuple(conv["hopf"]),
            cycle=tuple(conv["cycle"]),
            hidden=tuple(h["settings"]),
            hidden_factors=tuple(float(f) for f in h["factors"]),
            hidden_task=(str(h["deadband"]), float(h["gamma"])),
            deadband=tuple(conv["deadband"]),
            attribution=tuple(conv["attribution"]),
        )


def get_key(config: dict, key: str):
    """The value of a dotted config key."""
    node = config
    for part in key.split("."):
        node = node[part]
    return node


def with_key(config: dict, key: str, value) -> dict:
    """A deep copy of ``config`` with the dotted ``key`` set to ``value``."""
    cfg = copy.deepcopy(dict(config))
    *head, last = key.split(".")
    node = cfg
    for part in head:
        node = node[part]
    node[last] = value
    return cfg


def hopf_grid(config: dict) -> np.ndarray:
    """The gamma grid of the Hopf search (``analysis.stability.hopf.gamma_grid``)."""
    g = config["analysis"]["stability"]["hopf"]["gamma_grid"]
    return np.linspace(g["start"], g["stop"], g["num"])


def hopf_brackets(grid: np.ndarray, gammas) -> np.ndarray:
    """The grid points that bracket each Hopf point: a grid on which Brent sees the same brackets."""
    i = np.searchsorted(grid, np.asarray(gammas, float)) - 1
    return np.unique(np.concatenate([grid[i], grid[i + 1]]))


def hopf_numbers(config: dict, grid=None) -> dict[str, float]:
    """gamma and period of each Hopf point of the default reading (``hopf_gamma_<i>``, ``hopf_period_<i>``).

    ``grid`` replaces the configured grid (:func:`hopf_brackets`: only the brackets, the same roots).
    """
    h = config["analysis"]["stability"]["hopf"]
    pts = find_hopf_points(
        build_parameters(config),
        hopf_grid(config) if grid is None else grid,
        xtol=float(h["xtol"]),
        h_transversal=float(h["h_transversal"]),
        h_forms=float(h["h_forms"]),
        residual_tol=float(config["analysis"]["stability"]["residual_tol"]),
    )
    out = {}
    for i, hp in enumerate(pts, start=1):
        out[f"hopf_gamma_{i}"], out[f"hopf_period_{i}"] = hp.gamma, hp.period
    return out


def cycle_numbers(config: dict, orbits: pd.DataFrame, gamma_B: float) -> dict[str, float]:
    """Period and peak-to-peak of s of the cycle at ``gamma_B``, solved from the nearest orbit of ``orbits``."""
    o = cycle_at(orbits, gamma_B, build_parameters(config), Solver.from_config(config["analysis"]["solver"]))
    if o.status != "ok":
        return {"cycle_B_period": np.nan, "cycle_B_ptp_s": np.nan}
    return {"cycle_B_period": o.T, "cycle_B_ptp_s": o.amplitude_s}


def hidden_numbers(config: dict, orbits: pd.DataFrame, task: tuple[str, float], threads: int = 1) -> dict[str, object]:
    """The classes of the hidden search at one (deadband, gamma) task: their names and the largest peak-to-peak of s."""
    db, g = task
    one = {"start": g, "stop": g, "num": 1}  # the search's grid reduced to the task's gamma
    cfg = with_key(with_key(config, "analysis.cycles.hidden.gamma_grid", one), "analysis.cycles.hidden.deadbands", [db])
    cfg["analysis"]["cycles"]["hidden"]["chunks"] = 1
    points = {round(g, 6): nearest_cycle(orbits, g)} if len(orbits) else {}
    classes = classify_hidden(pd.DataFrame(hidden_chunk(cfg, 0, points, threads=threads)))
    return {
        "hidden_classes": "; ".join(classes["class"].astype(str)),
        "hidden_ptp_s": float(np.nanmax(classes["ptp_s"].to_numpy(float), initial=0.0)),
    }


def deadband_numbers(config: dict, family: pd.DataFrame) -> dict[str, float]:
    """gamma of the two folds of the deadband family (``deadband_fold_min``, ``deadband_fold_max``),
    recomputed from ``family`` (results/deadband/family.csv) by :func:`hpu.analysis.deadband.refolded`."""
    an = config["analysis"]
    ok = family[family["status"] == "ok"] if len(family) else family
    found = {}
    if len(ok) >= 6:
        rows = refolded(ok, build_parameters(config), Solver.from_config(an["solver"]),
                        DeadbandSettings.from_config(an["deadband"]))  # fmt: skip
        found = {r["side"]: r["gamma"] for r in rows}
    return {"deadband_fold_min": found.get("min", np.nan), "deadband_fold_max": found.get("max", np.nan)}


def attribution_numbers(config: dict, xtol: float, scans: dict) -> dict[str, float]:
    """Ends of the first instability window of the faithful and the consistent base case at Brent ``xtol``.

    ``scans`` caches (parameters, equilibrium scan) per case (the scan does not depend on xtol).
    """
    g, tol = config["analysis"]["attribution"]["gamma_grid"], config["analysis"]["stability"]["residual_tol"]
    out = {}
    for name, changes in (("faithful", []), ("consistent", list(CHANGE_NAMES))):
        if name not in scans:
            p = case_parameters(config, changes)
            scans[name] = (p, equilibrium_scan(p, np.linspace(g["start"], g["stop"], g["num"]), p.mg_form,
                                               residual_tol=tol))  # fmt: skip
        p, rows = scans[name]
        iv = instability_interval_rows(p, rows, xtol, p.mg_form, residual_tol=tol)
        out[f"window_{name}_gamma_1"] = iv[0]["gamma_1"] if iv else np.nan
        out[f"window_{name}_gamma_2"] = iv[0]["gamma_2"] if iv else np.nan
    return out


def _row(group, number, setting, base, factor, value, ref, result, status) -> dict:
    """One row: a number (or a text, for the hidden classes) against its base."""
    text = isinstance(ref, str)
    if status == "ok" and text:
        status = "ok" if result == ref else "changed"
    elif status == "ok" and not np.isfinite(result):
        status = "failed"
    change = np.nan if text or status != "ok" else float(result) - float(ref)
    return {
        "group": group, "number": number, "setting": setting, "base_setting": base, "factor": factor,
        "setting_value": value, "value": np.nan if text else float(result), "text": result if text else "",
        "change": change, "rel_change": change / float(ref) if not text and ref else np.nan, "status": status,
    }  # fmt: skip


def _rows(group: str, setting: str, base: float, factors, floor: float, compute) -> list[dict]:
    """Rows of one (group, setting): the base and each factor; ``compute(value)`` gives the numbers."""
    ref = compute(base)
    out = []
    for factor in (1.0, *factors):
        value = base * factor
        if value < floor:
            got, status = {k: (np.nan if not isinstance(r, str) else "") for k, r in ref.items()}, "below_floor"
        else:
            got, status = (ref if factor == 1.0 else compute(value)), "ok"
        for number, r in ref.items():
            out.append(_row(group, number, setting, base, factor, value, r, got.get(number, np.nan), status))
    return out


def convergence_table(
    config: dict, orbits: pd.DataFrame, gamma_B: float, family: pd.DataFrame, threads: int = 1
) -> pd.DataFrame:
    """All rows of results/convergence/convergence.csv: headline number x setting x factor.

    Parameters
    ----------
    config : dict
        The whole config (the keys of ``analysis.convergence`` and of the settings it steps).
    orbits : DataFrame
        The computed orbits of the cycles stage (results/cycles/orbits.parquet).
    gamma_B : float
        Point B's gamma (the published gamma of the cycle claim).
    family : DataFrame
        The deadband cycle family (results/deadband/family.csv).
    threads : int
        Cores of the hidden search's ensemble.

    The Hopf points at the stepped tolerances are searched on the brackets of the configured
    grid's scan only (:func:`hopf_brackets`): Brent's method sees the same brackets.
    """
    s = ConvergenceSettings.from_config(config["analysis"]["convergence"])
    rows = []

    def floor(key):
        return s.floor.get(key, 0.0)

    base = hopf_numbers(config)
    brackets = hopf_brackets(hopf_grid(config), [v for k, v in base.items() if k.startswith("hopf_gamma_")])
    for key in s.hopf:
        rows += _rows("hopf", key, float(get_key(config, key)), s.factors, floor(key),
                      lambda v, key=key: hopf_numbers(with_key(config, key, v), brackets))  # fmt: skip
    for key in s.cycle:
        rows += _rows("cycle", key, float(get_key(config, key)), s.factors, floor(key),
                      lambda v, key=key: cycle_numbers(with_key(config, key, v), orbits, gamma_B))  # fmt: skip
    for key in s.hidden:
        rows += _rows("hidden", key, float(get_key(config, key)), s.hidden_factors, floor(key),
                      lambda v, key=key: hidden_numbers(with_key(config, key, v), orbits, s.hidden_task, threads))  # fmt: skip
    for key in s.deadband:
        rows += _rows("deadband", key, float(get_key(config, key)), s.factors, floor(key),
                      lambda v, key=key: deadband_numbers(with_key(config, key, v), family))  # fmt: skip
    scans: dict = {}
    for key in s.attribution:
        rows += _rows("attribution", key, float(get_key(config, key)), s.factors, floor(key),
                      lambda v: attribution_numbers(config, v, scans))  # fmt: skip
    return pd.DataFrame(rows)
