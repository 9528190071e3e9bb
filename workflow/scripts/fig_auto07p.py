"""Figures auto07p_amplitude and auto07p_period from the cross-check tables. Thin: calls hpu.crosscheck.auto07p."""

from hpu.crosscheck import auto07p
from hpu.workflow import script_config

script_config(snakemake)  # noqa: F821 (injected by Snakemake)
auto07p.plot_crosscheck(snakemake.input, snakemake.output)  # noqa: F821
