"""The provenance block of the report: commit, versions, solvers and tolerances, config hash, date."""

import warm_start  # noqa: F401 (first: runs this job in the pre-started interpreter)

import json

from hpu.io import write_text
from hpu.report.provenance import collect, provenance_tex
from hpu.workflow import script_config

cfg = script_config(snakemake)  # noqa: F821 (injected by Snakemake)
facts = collect(cfg, dict(snakemake.params.git))  # noqa: F821
write_text(provenance_tex(facts), snakemake.output.tex)  # noqa: F821
write_text(json.dumps(facts, indent=2, sort_keys=True) + "\n", snakemake.output.json)  # noqa: F821
