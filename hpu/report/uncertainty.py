"""Report pieces of the uncertainty statement: functions of
``results/uncertainty/ends.csv`` and the governor box ``results/attribution/governor_box.csv``."""

from __future__ import annotations

import numpy as np
import pandas as pd

from hpu.report.tables import texify
from hpu.report.tex import fmt, num, tabular

#: how the table names each value (LaTeX)
VALUE_WORDS = {"T_c": r"$T_c$", "sigma": r"$\sigma$", "T_q_pp": r"$T_q''$", "S_b": r"$S_b$",
               "rate_limit": r"$\rho_c=-\rho_o$", "mu_max": r"$\mu_{\max}$", "mu_min": r"$\mu_{\min}$",
               "z": r"$z$"}  # fmt: skip


def _interval_cell(g1: float, g2: float) -> str:
    return "no window" if not (np.isfinite(g1) and np.isfinite(g2)) else f"$[{num(g1, 4)}, {num(g2, 4)}]$"


def uncertainty_table(ends: pd.DataFrame, sources: dict[str, str]) -> str:
    """One row per value: its range, the Hopf interval at each end, the largest shift, the range's source."""
    rows = []
    for name, g in ends.groupby("value", sort=False):
        lo, hi = g[g["end"] == "lo"].iloc[0], g[g["end"] == "hi"].iloc[0]
        shift = np.nanmax(np.abs(g[["d_gamma_1", "d_gamma_2"]].to_numpy())) if g["n_hopf"].min() >= 2 else np.nan
        rows.append({"value": VALUE_WORDS.get(name, name.replace("_", r"\_")),
                     "range": f"$[{fmt(lo['x'], 3)}, {fmt(hi['x'], 3)}]$" + ("" if lo["unit"] == "1" else f" {lo['unit']}"),
                     "at_lo": _interval_cell(lo["gamma_1"], lo["gamma_2"]), "at_hi": _interval_cell(hi["gamma_1"], hi["gamma_2"]),
                     "shift": "window closes" if np.isnan(shift) else f"${num(shift, 2)}$",
                     "source": texify(sources[name])})  # fmt: skip
    cols = {
        "value": "value",
        "range": "range",
        "at_lo": r"$[\gamma_1,\gamma_2]$ at low end",
        "at_hi": "at high end",
        "shift": r"max.\ $|\Delta\gamma|$",
        "source": "source of the range",
    }
    return tabular(pd.DataFrame(rows), cols, align=r"@{}lllll>{\raggedright\arraybackslash}p{0.22\linewidth}@{}",
                   raw_cols=("value", "range", "at_lo", "at_hi", "shift", "source"))  # fmt: skip


def uncertainty_end_macros(ends: pd.DataFrame, box: pd.DataFrame) -> dict[str, object]:
    """The nominal interval, the values that do not move it, and the interval's ranges with T_c and sigma
    varied together: the faithful rows of the attribution's governor box (``case == "faithful"``)."""
    m: dict[str, object] = {"unc nominal g1": float(ends["gamma_1_nominal"].iloc[0]),
                            "unc nominal g2": float(ends["gamma_2_nominal"].iloc[0])}  # fmt: skip
    fixed = []
    for name, g in ends.groupby("value", sort=False):
        d = np.abs(g[["d_gamma_1", "d_gamma_2"]].to_numpy())
        m[f"unc {name.replace('_', ' ')} max shift"] = float(np.nanmax(d)) if np.isfinite(d).any() else float("nan")
        if g["n_hopf"].min() >= 2 and float(np.max(d)) == 0.0:
            fixed.append(VALUE_WORDS.get(name, name))
    m["unc n fixed"] = len(fixed)
    m["unc fixed list"] = ", ".join(fixed[:-1]) + (" and " if len(fixed) > 1 else "") + (fixed[-1] if fixed else "")
    joint = box[box["case"] == "faithful"]
    w = joint[joint["n_hopf"] >= 2]
    a, b = "T_c", "sigma"
    m |= {"unc joint n": len(joint), "unc joint n closed": int(len(joint) - len(w)),
          "unc joint g1 min": float(w["gamma_1"].min()), "unc joint g1 max": float(w["gamma_1"].max()),
          "unc joint g2 min": float(w["gamma_2"].min()), "unc joint g2 max": float(w["gamma_2"].max()),
          "unc joint num": int(joint[a].nunique()),
          "unc joint a lo": float(joint[a].min()), "unc joint a hi": float(joint[a].max()),
          "unc joint b lo": float(joint[b].min()), "unc joint b hi": float(joint[b].max())}  # fmt: skip
    return m
