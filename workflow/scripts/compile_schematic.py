"""Compile one TikZ schematic standalone to PDF, and render it to PNG. Thin: calls hpu.report.latex."""

import warm_start  # noqa: F401 (first: runs this job in the pre-started interpreter)

from hpu.report.latex import compile_standalone, pdf_to_png
from hpu.workflow import script_config

script_config(snakemake)  # noqa: F821 (injected by Snakemake); sets up the log
compile_standalone(snakemake.input.tex, snakemake.output.pdf, snakemake.log[0])  # noqa: F821
pdf_to_png(snakemake.output.pdf, snakemake.output.png)  # noqa: F821
