"""Scenario A -> B -> C (Sec. "Analysis of transient processes"), from the paper's initial data and
from the operating equilibrium. Thin: calls hpu.analysis.transient."""

import pandas as pd

from hpu.analysis.cycle_branch import nearest_cycle
from hpu.analysis.cycles import Solver
from hpu.analysis.transient import ScenarioSettings, run_scenario
from hpu.io import read_table, write_csv, write_parquet
from hpu.model.params import build_parameters
from hpu.model.readings import default_reading
from hpu.model.states import STATE_NAMES
from hpu.workflow import script_config

config = script_config(snakemake)
orbits = read_table(snakemake.input.orbits, required=("gamma", "period", *STATE_NAMES))
p, solver = build_parameters(config), Solver.from_config(config["analysis"]["solver"])
an = config["analysis"]
settings = ScenarioSettings.from_config(
    an["transients"], an["stability"]["residual_tol"], default_reading(config)["mu_0_phase"]
)
out = snakemake.output
for start, series_out, summary_out in (
    ("paper", out.series, out.summary),
    ("operating", out.series_operating, out.summary_operating),
):
    series, summary = run_scenario(p, solver, settings, start, lambda g: nearest_cycle(orbits, g))
    write_parquet(series, series_out)
    write_csv(pd.DataFrame(summary), summary_out)
