"""Figure attribution: unstable intervals per change, both directions. Thin: reads results, calls hpu."""

import warm_start  # noqa: F401 (first: runs this job in the pre-started interpreter)

from hpu.io import read_table
from hpu.report.attribution import attribution_figure
from hpu.report.plots import save_figure
from hpu.workflow import script_config

config = script_config(snakemake)  # noqa: F821 (injected by Snakemake)
g = config["analysis"]["attribution"]["gamma_grid"]
df = read_table(snakemake.input[0], ("direction", "change", "n_intervals", "gamma_1", "gamma_2", "mid_crit_freq_Hz"))  # noqa: F821
save_figure(attribution_figure(df, g["start"], g["stop"]), snakemake.output[0], snakemake.output[1])  # noqa: F821
