"""Figure codim2: the continued Hopf curves per reading and parameter. Thin: reads results, calls hpu."""

import warm_start  # noqa: F401 (first: runs this job in the pre-started interpreter)

from hpu.io import read_table
from hpu.report.codim2 import codim2_figure
from hpu.report.plots import save_figure
from hpu.workflow import script_config

config = script_config(snakemake)  # noqa: F821 (injected by Snakemake)
curves = read_table(snakemake.input.curves, ("reading", "parameter", "s", "gamma", "a", "l1"))  # noqa: F821
events = read_table(snakemake.input.events, ("reading", "parameter", "kind"))  # noqa: F821
save_figure(codim2_figure(curves, events, config["analysis"]["codim2"]), *snakemake.output)  # noqa: F821
