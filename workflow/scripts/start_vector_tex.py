"""Macros and the per-reading audit table of the start-vector section. Thin: calls hpu."""

import warm_start  # noqa: F401 (first: runs this job in the pre-started interpreter)

from hpu.io import read_table, write_text
from hpu.report.audit import load_manifest
from hpu.report.start_vector import start_audit, start_audit_table, start_macros
from hpu.report.tex import macros
from hpu.workflow import script_config

script_config(snakemake)  # noqa: F821 (injected by Snakemake)
inp, out = snakemake.input, snakemake.output  # noqa: F821
df = read_table(inp.outcomes, ("reading", "mu_0_phase", "phase", "settled", "theta_end", "operating", "mu_0", "n_equilibria"))
manifest = load_manifest(inp.manifest)
audit = start_audit(df, manifest)
write_text(macros(start_macros(df, audit)), out.macros)
write_text(start_audit_table(audit, manifest), out.table)
