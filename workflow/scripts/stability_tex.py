"""Macros and tables of the stability sections. Thin: calls hpu.report.stability."""

import warm_start  # noqa: F401 (first: runs this job in the pre-started interpreter)

from hpu.io import write_text
from hpu.report.stability import stability_tex

texts = stability_tex(dict(snakemake.input.items()), snakemake.params.config)  # noqa: F821
for name, text in texts.items():
    write_text(text, snakemake.output[name])  # noqa: F821
