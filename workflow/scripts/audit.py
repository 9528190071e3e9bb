"""Evaluate the published-values manifest against the results; write the audit CSV, table and macros."""

from hpu.io import write_csv, write_text
from hpu.report.audit import audit_macros, audit_tex, findings_tex, load_manifest, run_audit
from hpu.workflow import script_config

cfg = script_config(snakemake)  # noqa: F821 (injected by Snakemake)
manifest = load_manifest(snakemake.input.manifest)  # noqa: F821
df = run_audit(manifest, cfg)
missing = df[df["status"] == "not computed"]
if cfg["analysis"]["audit"]["require_all"] and len(missing):
    raise SystemExit(f"analysis.audit.require_all: {len(missing)} claim(s) not computed: {', '.join(missing['id'])}")
write_csv(df, snakemake.output.csv)  # noqa: F821
write_text(audit_tex(df), snakemake.output.tex)  # noqa: F821
write_text(audit_macros(df, manifest), snakemake.output.macros)  # noqa: F821
write_text(findings_tex(df), snakemake.output.findings)  # noqa: F821
