"""The paper's inconsistencies with evidence from our computations (CSV, table, macros)."""

import warm_start  # noqa: F401 (first: runs this job in the pre-started interpreter)

from hpu.io import write_csv, write_text
from hpu.report.inconsistencies import evidence, evidence_macros, evidence_tex
from hpu.workflow import script_config

cfg = script_config(snakemake)  # noqa: F821 (injected by Snakemake)
df, numbers = evidence(cfg)
write_csv(df, snakemake.output.csv)  # noqa: F821
write_text(evidence_tex(df), snakemake.output.tex)  # noqa: F821
write_text(evidence_macros(numbers), snakemake.output.macros)  # noqa: F821
