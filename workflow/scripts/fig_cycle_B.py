"""Figure cycle_B: the limit cycle at point B, over a few periods and projected. Thin: calls hpu.report.transients_figures."""

from hpu.analysis.cycles import Solver
from hpu.io import read_table
from hpu.model.params import build_parameters
from hpu.report.plots import save_figure
from hpu.report.transients_figures import cycle_B_figure
from hpu.workflow import script_config

cfg = script_config(snakemake)  # noqa: F821 (injected by Snakemake)
orbits = read_table(snakemake.input.orbits)  # noqa: F821
fig = cycle_B_figure(orbits, build_parameters(cfg), Solver.from_config(cfg["analysis"]["solver"]), snakemake.params.gamma)  # noqa: F821
save_figure(fig, *snakemake.output)  # noqa: F821
