"""Build the report PDF with latexmk. Thin: calls hpu.report."""

from hpu.report import build_pdf

build_pdf(snakemake.input.main, snakemake.output[0], snakemake.log[0])  # noqa: F821
