"""Macros of the start-vector section. Thin: calls hpu."""

from hpu.io import read_table, write_text
from hpu.report.start_vector import start_macros
from hpu.report.tex import macros
from hpu.workflow import script_config

script_config(snakemake)  # noqa: F821 (injected by Snakemake)
df = read_table(snakemake.input[0], ("reading", "phase", "gamma", "settled", "theta_end", "operating"))  # noqa: F821
write_text(macros(start_macros(df)), snakemake.output[0])  # noqa: F821
