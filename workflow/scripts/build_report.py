"""The provenance block, the figures' captions for Snakemake's HTML report, then the report PDF with latexmk
once every generated input matches its sidecar. Thin: calls hpu.report.provenance, .html_captions and .latex."""

import json

from hpu.io import write_text
from hpu.report.html_captions import write_captions
from hpu.report.latex import build_report
from hpu.report.provenance import collect, provenance_tex
from hpu.workflow import script_config

generated, out = snakemake.input.generated, snakemake.output  # (injected by Snakemake)
facts = collect(script_config(snakemake), dict(snakemake.params.git))
write_text(provenance_tex(facts), out.provenance_tex)
write_text(json.dumps(facts, indent=2, sort_keys=True) + "\n", out.provenance_json)
captions = {label: path for label, path in out.items() if label not in ("pdf", "provenance_tex", "provenance_json")}
write_captions(snakemake.input.sections, [p for p in generated if p.rsplit("/", 1)[-1].startswith("macros_")], captions)
build_report(snakemake.input.main, out.pdf, snakemake.log[0], generated)
