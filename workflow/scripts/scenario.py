"""Scenario A -> B -> C (Sec. "Analysis of transient processes"), from the paper's initial data and
from the operating equilibrium. Thin: calls hpu.analysis.transient."""

import numpy as np
import pandas as pd

from hpu.analysis.cycles import Solver
from hpu.analysis.transient import ScenarioSettings, run_scenario
from hpu.io import read_table, write_csv, write_parquet
from hpu.model.equations import STATE_NAMES
from hpu.model.params import build_parameters
from hpu.workflow import script_config

config = script_config(snakemake)  # noqa: F821
p, solver = build_parameters(config), Solver.from_config(config["analysis"]["solver"])
settings = ScenarioSettings.from_config(config["analysis"]["transients"])
orbits = read_table(snakemake.input.orbits, required=("gamma", "period", *STATE_NAMES))  # noqa: F821


def cycle_points(gamma):
    """States on the computed cycle nearest in gamma (starts for the shooting check)."""
    if not len(orbits):
        return []
    k = int(np.argmin(np.abs(orbits["gamma"].to_numpy() - gamma)))
    return [
        (
            float(orbits.loc[k, "gamma"]),
            float(orbits.loc[k, "period"]),
            orbits.loc[k, list(STATE_NAMES)].to_numpy(float),
        )
    ]


for start, series_out, summary_out in (
    ("paper", snakemake.output.series, snakemake.output.summary),  # noqa: F821
    ("operating", snakemake.output.series_operating, snakemake.output.summary_operating),  # noqa: F821
):
    series, summary = run_scenario(p, solver, settings, start, cycle_points)
    write_parquet(series, series_out)
    write_csv(pd.DataFrame(summary), summary_out)
