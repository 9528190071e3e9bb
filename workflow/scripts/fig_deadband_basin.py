"""Figure deadband_basin: the attractor reached over (theta_D0, s_0), with the unstable manifolds. Thin: calls hpu.report.deadband."""

import warm_start  # noqa: F401 (first: runs this job in the pre-started interpreter)

from hpu.io import read_table
from hpu.report.deadband import deadband_basin_figure
from hpu.report.plots import save_figure
from hpu.workflow import script_config

cfg = script_config(snakemake)  # noqa: F821
i = snakemake.input  # noqa: F821
fig = deadband_basin_figure(read_table(i.basin), read_table(i.manifolds), float(cfg["analysis"]["deadband"]["basin"]["gamma"]))
save_figure(fig, snakemake.output[0], snakemake.output[1])  # noqa: F821
