from hpu.report.provenance import git_state

# Final stage: the LaTeX report, built with latexmk from paper/ and the
# generated tables, macros and figures.


# The report job also writes the figures' captions for Snakemake's HTML report (snakemake --report
# results/report/hpu-report.html), in reStructuredText, from the captions of the PDF report
# (paper/sections) with the numbers of the macros, and the provenance block of the PDF (git state,
# the whole configuration, versions): both change whenever the report must be rebuilt anyway.
rule report:
    input:
        main="paper/hpu-report.tex",
        sections=sorted(glob.glob("paper/sections/*.tex")),
        generated=lambda wc: REPORT_INPUTS,  # complete once every rule file is included
    output:
        **{label: f"{HTML_CAPTIONS}/{label}.rst" for label in report_figures()},
        provenance_tex=f"{TEX}/provenance.tex",
        provenance_json=report(
            f"{RESULTS}/audit/provenance.json", caption="../report/provenance.rst", category="Provenance"
        ),
        pdf=report(REPORT_PDF, caption="../report/pdf.rst", category="The report"),
    log:
        f"{RESULTS}/logs/report.log",
    benchmark:
        f"{RESULTS}/benchmarks/report.tsv"
    params:
        config=view("parameters", "model", "analysis", notes=True),
        git=git_state(),
    script:
        "../scripts/build_report.py"
