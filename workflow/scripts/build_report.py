"""Build the report PDF with latexmk. Thin: calls hpu.report.latex."""

import warm_start  # noqa: F401 (first: runs this job in the pre-started interpreter)

from hpu.report.latex import build_pdf

build_pdf(snakemake.input.main, snakemake.output[0], snakemake.log[0])  # noqa: F821
