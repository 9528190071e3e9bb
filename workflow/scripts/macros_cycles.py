"""Macros and the hidden-search table of the cycles section. Thin: calls hpu.analysis.cycles."""

from hpu.analysis.cycle_branch import cycle_macros
from hpu.io import read_table, write_text
from hpu.report.tex import macros, tabular
from hpu.workflow import script_config

config = script_config(snakemake)  # noqa: F821
amp = read_table(snakemake.input.amplitude, required=("gamma", "amplitude_s", "method", "status", "deadband"))  # noqa: F821
conv = read_table(snakemake.input.convergence)  # noqa: F821
hidden = read_table(snakemake.input.hidden, required=("deadband", "gamma", "class"))  # noqa: F821
runs = read_table(snakemake.input.runs, required=("deadband", "gamma", "start", "settled"))  # noqa: F821
write_text(macros(cycle_macros(amp, conv, hidden, runs)), snakemake.output.macros)  # noqa: F821
cols = {
    "deadband": "deadband",
    "gamma": r"$\gamma$",
    "operating_locally_stable": "eq.\\ stable",
    "class": "oscillation found",
    "ptp_s": "p-p $s$",
    "n_starts": "starts",
}
write_text(tabular(hidden, cols, align="lrlp{0.42\\linewidth}rr"), snakemake.output.hidden_table)  # noqa: F821
