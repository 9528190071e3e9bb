"""The audit appendix: the reproduction audit, the figure index and the inconsistencies with evidence."""

from __future__ import annotations

from collections.abc import Iterable

from hpu.io import write_csv, write_text
from hpu.report.audit import load_manifest, require_all, run_audit
from hpu.report.audit_tex import audit_macros, audit_tex, claims_tex, figure_index, figure_index_tex, transcription_tex
from hpu.report.inconsistencies import evidence, evidence_macros, evidence_tex, read_numbers


def write_section(cfg: dict, manifest_path: str, numbers_path: str, available: Iterable[str], out) -> None:
    """Write the audit (``out.csv``, ``tex``, ``transcription``, ``claims``, ``macros``), the figure index
    (``index_csv``, ``index_tex``; ``available``: the labels of the figures the report includes) and the
    inconsistencies (``inconsistencies_csv``, ``_tex``, ``_macros``; their numbers from ``numbers_path``,
    the balance stage's ``inconsistency_numbers.csv``)."""
    manifest = load_manifest(manifest_path)
    df = require_all(run_audit(manifest, cfg), cfg["analysis"]["audit"]["require_all"])
    write_csv(df, out.csv)
    write_text(audit_tex(df), out.tex)
    write_text(transcription_tex(df), out.transcription)
    write_text(claims_tex(df, manifest), out.claims)
    write_text(audit_macros(df, manifest), out.macros)
    index = figure_index(manifest, set(available))
    write_csv(index, out.index_csv)
    write_text(figure_index_tex(index), out.index_tex)
    evid, numbers = evidence(read_numbers(numbers_path), cfg)
    write_csv(evid, out.inconsistencies_csv)
    write_text(evidence_tex(evid), out.inconsistencies_tex)
    write_text(evidence_macros(numbers | {"n_rows": len(evid)}), out.inconsistencies_macros)
