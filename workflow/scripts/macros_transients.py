"""Macros of the transients section (results/tex/macros_transients.tex). Thin: calls hpu.analysis.transient."""

from hpu.analysis.transient import StabilityTest, transient_macros
from hpu.io import read_table, write_text
from hpu.report.tex import macros
from hpu.workflow import script_config

config = script_config(snakemake)  # noqa: F821
summary = read_table(snakemake.input.summary, required=("phase", "settled", "theta_end"))  # noqa: F821
summary_op = read_table(snakemake.input.summary_operating, required=("phase", "settled", "theta_end"))  # noqa: F821
stab = read_table(snakemake.input.stability, required=("deadband", "gamma", "grows_after_100s"))  # noqa: F821
st = StabilityTest.from_config(config["analysis"]["transients"]["stability_test"])
write_text(macros(transient_macros(summary, summary_op, stab, st)), snakemake.output[0])  # noqa: F821
