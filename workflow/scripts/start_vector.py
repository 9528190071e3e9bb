"""Scenario A -> B -> C from each reading of the start vector and of mu_0 between the phases, its macros. Thin."""

import pandas as pd

from hpu.analysis.cycles import Solver
from hpu.analysis.start_vector import start_outcomes
from hpu.analysis.transient import ScenarioSettings
from hpu.io import write_csv
from hpu.model.params import build_parameters
from hpu.report.sections.start_vector import write_outcomes_tex
from hpu.workflow import script_config

config, out = script_config(snakemake), snakemake.output  # (injected by Snakemake)
p, solver = build_parameters(config), Solver.from_config(config["analysis"]["solver"])
settings = ScenarioSettings.from_config(
    config["analysis"]["transients"], config["analysis"]["stability"]["residual_tol"]
)
write_csv(pd.DataFrame(start_outcomes(p, solver, settings, config["analysis"]["start_vector"])), out.outcomes)
write_outcomes_tex(out.outcomes, snakemake.input.manifest, out)
