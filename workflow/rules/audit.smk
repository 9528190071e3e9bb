# The reproduction audit (paper/published.yaml against the results), the figure index,
# the inconsistencies with evidence, and the provenance block.
#
# This file is included after every analysis stage and before report.smk: the audit takes
# as inputs the manifest's results files that some rule of the workflow can produce (an
# input function, evaluated once all rules are known); claims whose inputs no rule makes
# are 'not computed' (with analysis.audit.require_all: true the audit fails instead).

from hpu.report.audit import load_manifest, manifest_inputs

MANIFEST = config["analysis"]["audit"]["manifest"]
_MANIFEST = load_manifest(MANIFEST)
AUDIT_OUT = f"{RESULTS}/audit"


rule audit:  # the reproduction audit, the figure index and the inconsistencies with evidence
    input:
        manifest=MANIFEST,
        # the numbers behind the inconsistencies (the balance stage computes them)
        numbers=rules.balance.output.numbers,
        # the manifest's results files that some rule of the workflow produces
        results=lambda wc: [p for p in manifest_inputs(_MANIFEST) if any(r.is_producer(p) for r in workflow.rules)],
    output:
        csv=f"{RESULTS}/reproduction.csv",
        tex=f"{TEX}/audit_table.tex",
        macros=f"{TEX}/macros_audit.tex",
        transcription=f"{TEX}/transcription_table.tex",
        claims=f"{TEX}/claims_table.tex",
        index_csv=f"{AUDIT_OUT}/figure_index.csv",
        index_tex=f"{TEX}/figure_index.tex",
        inconsistencies_csv=f"{AUDIT_OUT}/inconsistencies.csv",
        inconsistencies_tex=f"{TEX}/inconsistencies_table.tex",
        inconsistencies_macros=f"{TEX}/macros_inconsistencies.tex",
    log:
        f"{RESULTS}/logs/audit.log",
    benchmark:
        f"{RESULTS}/benchmarks/audit.tsv"
    params:
        # the parameters its checks read (transcribed inputs, omega_0, z, D, the penstock), the readings
        # the inconsistencies name; it builds no Parameters (the numbers come from the balance stage)
        config=view("parameters", "model", "analysis.audit"),
        # labels of the paper's figures this build's report includes (results/figures/<label>.pdf)
        available=lambda wc: sorted(
            f["label"] for f in _MANIFEST["figures"] if f"{FIG}/{f['label']}.pdf" in REPORT_INPUTS
        ),
    script:
        "../scripts/audit.py"


rule figure_index:  # target: the figure index (built with the audit)
    input:
        rules.audit.output.index_csv,
        rules.audit.output.index_tex,


rule inconsistencies:  # target: the inconsistencies with evidence (built with the audit)
    input:
        rules.audit.output.inconsistencies_csv,
        rules.audit.output.inconsistencies_tex,
        rules.audit.output.inconsistencies_macros,


REPORT_INPUTS.extend(
    f"{TEX}/{name}.tex"
    for name in (
        "audit_table",
        "macros_audit",
        "transcription_table",
        "claims_table",
        "figure_index",
        "inconsistencies_table",
        "macros_inconsistencies",
    )
)
REPORT_INPUTS.append("paper/references.bib")  # the bibliography (BibTeX, run by latexmk)
