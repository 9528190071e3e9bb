"""Macros of the transients section (results/tex/macros_transients.tex). Thin: calls hpu.analysis.transient."""

from hpu.analysis.transient import transient_macros
from hpu.io import read_table, write_text
from hpu.report.tex import macros
from hpu.workflow import script_config

config = script_config(snakemake)  # noqa: F821
summary = read_table(snakemake.input.summary, required=("phase", "settled", "theta_end"))  # noqa: F821
summary_op = read_table(snakemake.input.summary_operating, required=("phase", "settled", "theta_end"))  # noqa: F821
stab = read_table(snakemake.input.stability, required=("deadband", "gamma", "grows_after_100s"))  # noqa: F821
radii = config["analysis"]["transients"]["stability_test"]["radius_factors"]
values = {
    **transient_macros(summary, summary_op, stab, config),
    "stab radius first": radii[0],
    "stab radius last": radii[-1],
}
write_text(macros(values), snakemake.output[0])  # noqa: F821
