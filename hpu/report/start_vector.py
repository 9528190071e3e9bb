"""Report pieces of the start-vector readings (functions of ``results/start_vector/outcomes.csv``)."""

from __future__ import annotations

import math

import pandas as pd


def start_macros(df: pd.DataFrame) -> dict[str, object]:
    """Per reading and phase: what the phase settles to, the final angle [deg] and whether it is theta_0."""
    m: dict[str, object] = {}
    for r in df.itertuples():
        tag = f"sv_{r.reading}_{r.phase}"
        m[f"{tag}_settled"] = str(r.settled)
        m[f"{tag}_theta_deg"] = math.degrees(float(r.theta_end)) if pd.notna(r.theta_end) else float("nan")
        m[f"{tag}_operating"] = "yes" if str(r.operating) == "True" else "no"
    return m
