"""Basin map of phase A over the start's (theta_D, s) plane (optional target start_vector_basin). Thin."""

import warm_start  # noqa: F401 (first: runs this job in the pre-started interpreter)

from hpu.analysis.start_vector import phase_a_basin_map
from hpu.analysis.transient import ScenarioSettings
from hpu.io import write_csv
from hpu.model.params import build_parameters
from hpu.workflow import script_config

config = script_config(snakemake)  # noqa: F821 (injected by Snakemake)
settings = ScenarioSettings.from_config(config["analysis"]["transients"])
basin = phase_a_basin_map(build_parameters(config), config["analysis"]["solver"]["state_scale"], settings,
                  config["analysis"]["start_vector"]["basin"], threads=snakemake.threads)  # noqa: F821
write_csv(basin, snakemake.output[0])  # noqa: F821
