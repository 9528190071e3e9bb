"""Basin map of phase A over the start's (theta_D, s) plane, its figure and macros. Thin."""

from hpu.analysis.start_vector import phase_a_basin_map
from hpu.analysis.transient import ScenarioSettings
from hpu.io import write_csv
from hpu.model.params import build_parameters
from hpu.report.sections.start_vector import write_basin
from hpu.workflow import script_config

config, out = script_config(snakemake), snakemake.output  # (injected by Snakemake)
settings = ScenarioSettings.from_config(
    config["analysis"]["transients"], config["analysis"]["stability"]["residual_tol"]
)
sv = config["analysis"]["start_vector"]["basin"]
basin = phase_a_basin_map(build_parameters(config), config["analysis"]["solver"]["state_scale"], settings, sv,
                          threads=snakemake.threads)  # fmt: skip
write_csv(basin, out.basin)
write_basin(out.basin, snakemake.input.outcomes, out)
