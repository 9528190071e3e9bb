"""Figures auto07p_amplitude and auto07p_period from the cross-check tables. Thin: calls hpu.report.auto07p."""

import warm_start  # noqa: F401 (first: runs this job in the pre-started interpreter)

from hpu.report.auto07p import plot_crosscheck
from hpu.workflow import script_config

script_config(snakemake)  # noqa: F821 (injected by Snakemake)
plot_crosscheck(snakemake.input, snakemake.output)  # noqa: F821
